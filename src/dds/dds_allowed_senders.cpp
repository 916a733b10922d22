#include "sweepwatch/dds/dds_allowed_senders.hpp"

#include <algorithm>
#include <utility>

namespace sweepwatch {

using eprosima::fastrtps::rtps::GuidPrefix_t;
using eprosima::fastrtps::rtps::Locator_t;
using eprosima::fastrtps::rtps::ParticipantDiscoveryInfo;
using eprosima::fastrtps::rtps::ParticipantProxyData;

DdsAllowedSenders::DdsAllowedSenders(std::vector<std::uint32_t> allowed) : allowed_(std::move(allowed)) {}

bool DdsAllowedSenders::allowed(const Locator_t& l) const noexcept {
  if (l.kind != LOCATOR_KIND_UDPv4) return false;
  // An IPv4 locator's address is the last 4 of its 16 bytes, in network order.
  const std::uint32_t address = (std::uint32_t{l.address[12]} << 24) | (std::uint32_t{l.address[13]} << 16) |
                                (std::uint32_t{l.address[14]} << 8) | std::uint32_t{l.address[15]};
  return std::find(allowed_.begin(), allowed_.end(), address) != allowed_.end();
}

bool DdsAllowedSenders::announces_allowed(const ParticipantProxyData& p) const noexcept {
  const auto any_allowed = [&](const auto& locators) {
    return std::any_of(locators.begin(), locators.end(), [&](const Locator_t& l) { return allowed(l); });
  };
  return any_allowed(p.metatraffic_locators.unicast) || any_allowed(p.default_locators.unicast);
}

void DdsAllowedSenders::on_participant_discovery(eprosima::fastdds::dds::DomainParticipant*, ParticipantDiscoveryInfo&& info) {
  const GuidPrefix_t& prefix = info.info.m_guid.guidPrefix;
  const bool present = info.status == ParticipantDiscoveryInfo::DISCOVERED_PARTICIPANT ||
                       info.status == ParticipantDiscoveryInfo::CHANGED_QOS_PARTICIPANT;
  const bool keep = present && announces_allowed(info.info);
  const std::lock_guard lock(mutex_);
  const auto it = std::find(kept_.begin(), kept_.end(), prefix);
  if (!keep) {
    if (it != kept_.end()) kept_.erase(it);
  } else if (it == kept_.end()) {
    try {
      kept_.push_back(prefix);
    } catch (...) {  // std::bad_alloc only: the participant stays refused
    }
  }
}

bool DdsAllowedSenders::admits(const GuidPrefix_t& participant) noexcept {
  if (allowed_.empty()) return true;
  const std::lock_guard lock(mutex_);
  return std::find(kept_.begin(), kept_.end(), participant) != kept_.end();
}

}  // namespace sweepwatch
