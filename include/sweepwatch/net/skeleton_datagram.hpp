#pragma once
/// \file
/// A skeleton frame's UDP datagram: the recording's JSON record (io/recording_jsonl.hpp) with the
/// sender's sequence number added,
///   {"t": 1766570000.125, "camera": 0, "person": 0, "joints": [[x, y, z, c], null, ...], "seq": 7}
/// `t` the tracker's stamp (s, on the cell's shared clock), positions in the camera's frame (m).

#include <cstdint>
#include <memory>
#include <string>
#include <string_view>

#include "sweepwatch/skeleton/skeleton_frame.hpp"

namespace sweepwatch {

/// Writes frames as the datagram above into a document and a buffer it keeps (the record's
/// values overwritten in place, a joint's four numbers held while it is missing, nlohmann's
/// serializer bound once): allocation-free in steady state, once every joint has been seen.
class SkeletonDatagramWriter {
 public:
  SkeletonDatagramWriter();
  ~SkeletonDatagramWriter();
  SkeletonDatagramWriter(const SkeletonDatagramWriter&) = delete;
  SkeletonDatagramWriter& operator=(const SkeletonDatagramWriter&) = delete;
  /// The datagram's bytes (numbers that read back exactly), valid until the next call. Throws
  /// std::bad_alloc only.
  [[nodiscard]] std::string_view write(const SkeletonFrame& frame, std::uint64_t sequence);

 private:
  struct Document;
  std::unique_ptr<Document> document_;
};

/// The datagram's bytes, as a writer of its own writes them.
std::string encode_skeleton_datagram(const SkeletonFrame& frame, std::uint64_t sequence);

}  // namespace sweepwatch
