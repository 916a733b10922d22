#pragma once
/// \file
/// The type support fastddsgen generates, with a deserialize that never throws. Fast DDS 2.9 calls
/// it inside DataReader::take_next_sample with no handler around it, and the generated code lets
/// fastcdr's BadParamException through for a payload whose encapsulation header is not CDR (only
/// NotEnoughMemoryException is caught there): one such sample from the network would leave the
/// reader's noexcept poll and end the watchdog. A sample that does not decode is refused instead
/// (deserialize false: Fast DDS then drops it from the reader's history) and counted.

#include <atomic>
#include <cstdint>

#include <fastdds/rtps/common/SerializedPayload.h>

namespace sweepwatch {

template <class Generated>
class GuardedType final : public Generated {
 public:
  /// `refused` counts the samples that did not decode; it must outlive the type (and so the
  /// participant it is registered with).
  explicit GuardedType(std::atomic<std::uint64_t>& refused) : refused_(refused) {}

  bool deserialize(eprosima::fastrtps::rtps::SerializedPayload_t* payload, void* data) override {
    try {
      if (Generated::deserialize(payload, data)) return true;
    } catch (...) {  // fastcdr's exceptions (a bad encapsulation, a bad string) and std::bad_alloc
    }
    refused_.fetch_add(1, std::memory_order_relaxed);
    return false;
  }

 private:
  std::atomic<std::uint64_t>& refused_;
};

}  // namespace sweepwatch
