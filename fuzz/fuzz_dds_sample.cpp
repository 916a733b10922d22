/// \file
/// libFuzzer harness: the bytes as one DDS sample's serialized payload (CDR with its
/// encapsulation header) that `watch` or `listen` takes from a reader — the first byte picks the
/// type (skeleton frame, joint state, verdict), the rest is the payload. The guarded type support
/// (dds/guarded_type.hpp) decodes it or refuses and counts it, never throws; a message from_dds
/// accepts comes back the same after to_dds and from_dds again (a sample that survives is one the
/// sender could have meant), and an accepted verdict's speed scale lies in [0, 1]. ROBUSTNESS.md.

#include <atomic>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <cstring>

#include <sensor_msgs/msg/JointState_PubSubTypes.h>
#include <sweepwatch_msgs/msg/SkeletonFrame_PubSubTypes.h>
#include <sweepwatch_msgs/msg/Verdict_PubSubTypes.h>

#include "sweepwatch/dds/dds_messages.hpp"
#include "sweepwatch/dds/guarded_type.hpp"

namespace {

using namespace sweepwatch;

// Decodes `payload` as a Type sample into `sample`; aborts when the refusal count disagrees.
template <class Type, class Sample>
bool decode(eprosima::fastrtps::rtps::SerializedPayload_t& payload, Sample& sample) {
  std::atomic<std::uint64_t> refused{0};
  GuardedType<Type> type(refused);
  const bool ok = type.deserialize(&payload, &sample);
  if (ok != (refused.load() == 0)) std::abort();
  return ok;
}

void skeleton_frame(eprosima::fastrtps::rtps::SerializedPayload_t& payload) {
  dds_msgs::SkeletonFrame sample;
  InboundMessage m;
  if (!decode<sweepwatch_msgs::msg::dds_::SkeletonFrame_PubSubType>(payload, sample) || from_dds(sample, m)) return;
  dds_msgs::SkeletonFrame again;
  to_dds(m.frame, m.sequence, again);
  InboundMessage back;
  if (from_dds(again, back) || back.kind != InboundKind::Skeleton || back.sequence != m.sequence) std::abort();
  // Whole nanoseconds on the wire: the stamp comes back to within one of them (and a double's step).
  if (!(std::abs(back.frame.timestamp - m.frame.timestamp) <= 1e-9 + 4e-16 * std::abs(m.frame.timestamp))) std::abort();
  for (std::size_t j = 0; j < kJointCount; ++j) {
    if (back.frame.joints[j].status != m.frame.joints[j].status) std::abort();
    if (!m.frame.joints[j].missing() && back.frame.joints[j].position != m.frame.joints[j].position) std::abort();
  }
}

void joint_state(eprosima::fastrtps::rtps::SerializedPayload_t& payload) {
  dds_msgs::JointState sample;
  InboundMessage m;
  if (!decode<sensor_msgs::msg::dds_::JointState_PubSubType>(payload, sample) || from_dds(sample, 9, m)) return;
  dds_msgs::JointState again;
  to_dds(m.joints, again);
  InboundMessage back;
  if (from_dds(again, 9, back) || back.kind != InboundKind::JointState || back.joints.q != m.joints.q ||
      back.joints.qdot != m.joints.qdot || back.joints.named != m.joints.named)
    std::abort();
  if (m.joints.named)
    for (std::size_t i = 0; i < m.joints.names.size(); ++i)
      if (back.joints.names[i].view() != m.joints.names[i].view()) std::abort();
}

void verdict(eprosima::fastrtps::rtps::SerializedPayload_t& payload) {
  dds_msgs::Verdict sample;
  VerdictMessage v;
  if (!decode<sweepwatch_msgs::msg::dds_::Verdict_PubSubType>(payload, sample) || from_dds(sample, v)) return;
  if (!(v.speed_scale >= 0.0 && v.speed_scale <= 1.0)) std::abort();
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size == 0) return 0;
  eprosima::fastrtps::rtps::SerializedPayload_t payload(static_cast<std::uint32_t>(size - 1));
  if (size > 1) std::memcpy(payload.data, data + 1, size - 1);
  payload.length = static_cast<std::uint32_t>(size - 1);
  switch (data[0] % 3) {
    case 0: skeleton_frame(payload); break;
    case 1: joint_state(payload); break;
    default: verdict(payload); break;
  }
  return 0;
}
