#pragma once
/// \file
/// Per-source sequence numbers of a live input: a datagram whose number is not above its
/// source's last one is a repeat or arrived out of order, and is dropped (a frame's verdict must
/// never be computed from an older pose after a newer one); the numbers a source skipped are
/// counted (what was lost on the way, or in a DDS reader's history). A fixed table of sources: a
/// flood of made-up source ids cannot grow it.

#include <array>
#include <cstddef>
#include <cstdint>
#include <optional>

#include "sweepwatch/net/datagram_rejection.hpp"

namespace sweepwatch {

class SequenceGate {
 public:
  static constexpr std::size_t kCapacity = 64;
  /// A number more than this below the source's last is the sender starting again (its counter
  /// reset): accepted, and the order starts anew from it. Within it, it is a reordered datagram.
  static constexpr std::uint64_t kRestartGap = 1000;

  /// Admits `sequence` from `source` (e.g. camera << 32 | person) or says why not.
  [[nodiscard]] std::optional<DatagramRejection> admit(std::uint64_t source, std::uint64_t sequence) noexcept;
  [[nodiscard]] std::size_t sources() const noexcept { return size_; }
  /// Numbers skipped over by the admitted ones, summed over the sources: a jump from n to m
  /// (n + 1 < m ≤ n + kRestartGap) adds m − n − 1; a longer jump is counted as a sender
  /// starting anew, like one back.
  [[nodiscard]] std::uint64_t skipped() const noexcept { return skipped_; }

 private:
  struct Entry {
    std::uint64_t source = 0;
    std::uint64_t last = 0;
  };
  std::array<Entry, kCapacity> entries_{};
  std::size_t size_ = 0;
  std::uint64_t skipped_ = 0;
};

}  // namespace sweepwatch
