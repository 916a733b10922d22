#include "sweepwatch/net/sequence_gate.hpp"

namespace sweepwatch {

std::optional<DatagramRejection> SequenceGate::admit(std::uint64_t source, std::uint64_t sequence) noexcept {
  for (std::size_t i = 0; i < size_; ++i) {
    Entry& e = entries_[i];
    if (e.source != source) continue;
    if (sequence == e.last) return DatagramRejection::RepeatedSequence;
    if (sequence < e.last && e.last - sequence <= kRestartGap) return DatagramRejection::ReorderedSequence;
    if (sequence > e.last + 1 && sequence - e.last <= kRestartGap) skipped_ += sequence - e.last - 1;
    e.last = sequence;
    return std::nullopt;
  }
  if (size_ == kCapacity) return DatagramRejection::TooManySources;
  entries_[size_++] = Entry{source, sequence};
  return std::nullopt;
}

}  // namespace sweepwatch
