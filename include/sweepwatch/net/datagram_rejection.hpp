#pragma once
/// \file
/// Why a datagram that reached a live cell was dropped, and the counts by reason. A dropped
/// datagram never changes a verdict by itself: the monitor goes on without it (and says `no data`
/// once nothing valid has arrived for the stale timeout).

#include <array>
#include <cstdint>

namespace sweepwatch {

enum class DatagramRejection : std::uint8_t {
  Oversize = 0,       ///< longer than kMaxDatagramBytes
  TooDeep,            ///< arrays or objects nested deeper than kMaxDatagramNesting
  BadJson,            ///< not one valid JSON value (or a key given twice)
  NotFinite,          ///< NaN, Infinity or a number beyond a double
  WrongCount,         ///< not 18 joints of 4 values, or not 6 joint positions / velocities
  BadField,           ///< a key missing or of the wrong type, a confidence outside [0, 1]
  UnknownKind,        ///< neither a skeleton frame ("joints") nor a joint state ("positions")
  UnknownCamera,      ///< a camera id the cell file does not list
  RepeatedSequence,   ///< the same sequence number as the source's last
  ReorderedSequence,  ///< a sequence number below the source's last (arrived out of order)
  TooManySources,     ///< a new (camera, person) beyond the table's capacity
  SenderRefused,      ///< from an address not on the cell's allow-list
  Late,               ///< stamped longer ago than the stale timeout when it arrived
  BeforeClock,        ///< a frame before the schedule's clock is known (no robot state yet)
  BadCdr,             ///< a DDS sample whose CDR payload does not decode (dds/guarded_type.hpp)
  UnknownJointName,   ///< a joint state names a joint the robot does not have
  MissingJointName,   ///< a joint state's names leave out one of the robot's joints (one named twice)
  SocketError,        ///< the socket reported an error instead of a datagram
};
inline constexpr int kDatagramRejectionCount = static_cast<int>(DatagramRejection::SocketError) + 1;

/// A short name: "oversize", "bad json", ... (the keys of `watch`'s summary).
const char* to_string(DatagramRejection reason) noexcept;

/// Rejections counted by reason; fixed size, allocation-free.
class RejectionCounts {
 public:
  void count(DatagramRejection reason) noexcept { ++counts_[static_cast<std::size_t>(reason)]; }
  [[nodiscard]] std::uint64_t operator[](DatagramRejection reason) const noexcept { return counts_[static_cast<std::size_t>(reason)]; }
  [[nodiscard]] std::uint64_t total() const noexcept {
    std::uint64_t sum = 0;
    for (const std::uint64_t c : counts_) sum += c;
    return sum;
  }

 private:
  std::array<std::uint64_t, kDatagramRejectionCount> counts_{};
};

}  // namespace sweepwatch
