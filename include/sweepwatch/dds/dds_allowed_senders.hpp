#pragma once
/// \file
/// The sender allow-list of `watch`'s DDS input (the cell's `allow`, issue 14: "an optional
/// allow-list of sender addresses", as over UDP). A participant listener: as Fast DDS discovers
/// each remote participant it keeps the participant's GUID prefix when one of the unicast locators
/// the participant announces (metatraffic or default) holds an allowed IPv4 address, and forgets
/// it when the participant is removed, is dropped or announces none any more; a sample is admitted
/// when its writer belongs to a kept participant (admits(): allocation-free, per sample). A
/// sample of a participant not (yet) discovered is refused.
///
/// What is checked is what a participant announces, not the IP source address of the datagrams
/// that carry its samples (Fast DDS 2.9 gives a reader neither that nor a way to ignore a
/// participant: DomainParticipant::ignore_participant returns RETCODE_UNSUPPORTED). A sender can
/// announce any address, as a UDP sender can forge its source address: the allow-list keeps out
/// the misconfigured and the stray, not the malicious (DDS Security would authenticate
/// participants; it is not used). docs/DESIGN.md, "The live path".

#include <cstdint>
#include <mutex>
#include <vector>

#include <fastdds/dds/domain/DomainParticipantListener.hpp>
#include <fastdds/rtps/builtin/data/ParticipantProxyData.h>
#include <fastdds/rtps/common/GuidPrefix_t.hpp>

namespace sweepwatch {

class DdsAllowedSenders final : public eprosima::fastdds::dds::DomainParticipantListener {
 public:
  /// `allowed`: IPv4 addresses in host order (UdpEndpoint's); empty: every sender is admitted.
  explicit DdsAllowedSenders(std::vector<std::uint32_t> allowed);

  /// Fast DDS's discovery thread: keeps or forgets the participant.
  void on_participant_discovery(eprosima::fastdds::dds::DomainParticipant* participant,
                                eprosima::fastrtps::rtps::ParticipantDiscoveryInfo&& info) override;

  /// Whether samples written by the participant with this GUID prefix are admitted.
  [[nodiscard]] bool admits(const eprosima::fastrtps::rtps::GuidPrefix_t& participant) noexcept;
  /// Whether one of the unicast locators `p` announces holds an allowed address.
  [[nodiscard]] bool announces_allowed(const eprosima::fastrtps::rtps::ParticipantProxyData& p) const noexcept;

 private:
  [[nodiscard]] bool allowed(const eprosima::fastrtps::rtps::Locator_t& l) const noexcept;

  const std::vector<std::uint32_t> allowed_;
  std::mutex mutex_;
  std::vector<eprosima::fastrtps::rtps::GuidPrefix_t> kept_;  // discovered, announcing an allowed address
};

}  // namespace sweepwatch
