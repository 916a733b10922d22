#pragma once
/// \file
/// sweepwatch's own recording format, JSON Lines: one frame per line,
///   {"t": 12.345, "camera": 0, "person": 0, "joints": [[x, y, z, c], null, ...]}
/// with exactly 18 joints in COCO-18 order, metres, confidence in [0, 1], null for a missing
/// joint. Every other reader converts to it (`sweepwatch convert`); the monitor replays it.

#include <filesystem>
#include <iosfwd>
#include <string>
#include <string_view>

#include "sweepwatch/io/recording.hpp"

namespace sweepwatch {

/// Why one line could not be read. `field` names the part of the line ("t", "joints[4][2]").
struct LineError {
  std::string field;
  std::string message;
  std::size_t column = 0;  ///< 1-based byte column of a JSON syntax error or duplicate key; 0 if none
};

/// Parses one line into `out` (joints observed or missing; never Repaired). Returns false and
/// fills `error` when the line is not valid JSON (`column` says where), has a key twice (`field`
/// is the key), is truncated, has the wrong number of joints or values, a non-finite number or a
/// confidence outside [0, 1].
bool parse_recording_line(std::string_view line, SkeletonFrame& out, LineError& error);

/// Reading policy: strict for files (first bad line throws), lenient for streams.
enum class ReadPolicy { Strict, Lenient };

/// Reads a whole .jsonl file. Blank lines are skipped. Strict: throws InputError naming file,
/// line and field (and "column C: " before the message when the line has one) for the first bad
/// line, or a timestamp not increasing for a (camera, person). Lenient: drops such lines and
/// counts them in stats.rejected_by_reason (by field and message, without the column).
Recording read_recording_jsonl(const std::filesystem::path& path, ReadPolicy policy = ReadPolicy::Strict);

/// Writes one frame as a line (no trailing newline). Observed and repaired joints are written with
/// their positions; missing ones as null. Written through nlohmann-json, numbers in a form that
/// reads back exactly (a confidence in its float's shortest decimal form), so the same frame always
/// gives the same bytes.
std::string format_recording_line(const SkeletonFrame& frame);

/// Writes all frames, one line each.
void write_recording_jsonl(const Recording& recording, const std::filesystem::path& path);

}  // namespace sweepwatch
