#pragma once
// Private helper of the recording readers and writers: one frame of sweepwatch's recording format
// (io/recording_jsonl.hpp) as a JSON object, read and written. A JSONL line is one such object;
// a live skeleton datagram (net/skeleton_datagram.hpp) is one with a sequence number added.

#include <array>

#include <nlohmann/json.hpp>

#include "sweepwatch/io/recording_jsonl.hpp"

namespace sweepwatch::detail {

/// What kind of problem a record has (for callers that count rejections by kind).
enum class RecordProblem {
  Field,       ///< a key missing or of the wrong type, a confidence outside [0, 1]
  JointCount,  ///< not exactly 18 joints, or a joint without exactly 4 values
  NotFinite,   ///< a number that is not finite
};

/// The parsed object `doc` as a frame into `out` (joints observed or missing; never Repaired); false
/// with `error` (and `problem`) naming the field otherwise. `out` is left as it was on failure.
bool read_recording_record(const nlohmann::json& doc, SkeletonFrame& out, LineError& error, RecordProblem* problem = nullptr);

/// The frame as the record's object, keys in the order t, camera, person, joints; numbers in a
/// form that reads back exactly (format_recording_line()).
nlohmann::ordered_json recording_record(const SkeletonFrame& frame);

/// The four numbers of each joint a record written in place does not show (held for when the
/// joint is seen again, so that it need not be allocated anew).
using HeldJoints = std::array<nlohmann::ordered_json, kJointCount>;

/// The same object written into `record` (null, or a record written before with the same `held`:
/// its values are overwritten in place, keys it holds after these kept). Allocation-free once
/// every joint has been seen once. Throws std::bad_alloc only.
void write_recording_record(const SkeletonFrame& frame, nlohmann::ordered_json& record, HeldJoints& held);

}  // namespace sweepwatch::detail
