#include "sweepwatch/dds/dds_messages.hpp"

#include <cmath>
#include <string>


namespace sweepwatch {

void to_dds_time(double seconds, dds_msgs::Time& out) noexcept {
  double whole = std::floor(seconds);
  auto nanosec = static_cast<std::int64_t>(std::llround((seconds - whole) * 1e9));
  if (nanosec >= 1'000'000'000) {  // rounded up to the next second
    whole += 1.0;
    nanosec -= 1'000'000'000;
  }
  out.sec_(static_cast<std::int32_t>(whole));
  out.nanosec_(static_cast<std::uint32_t>(nanosec));
}

std::optional<double> from_dds_time(const dds_msgs::Time& t) noexcept {
  if (t.nanosec_() >= 1'000'000'000U) return std::nullopt;
  return static_cast<double>(t.sec_()) + 1e-9 * static_cast<double>(t.nanosec_());
}

void to_dds(const SkeletonFrame& frame, std::uint64_t sequence, dds_msgs::SkeletonFrame& out) {
  to_dds_time(frame.timestamp, out.header_().stamp_());
  out.header_().frame_id_("camera_" + std::to_string(frame.camera_id));
  out.camera_(frame.camera_id);
  out.person_(frame.person_id);
  out.sequence_(sequence);
  for (std::size_t i = 0; i < kJointCount; ++i) {
    const JointState& j = frame.joints[i];
    sweepwatch_msgs::msg::dds_::Joint_& d = out.joints_()[i];
    const bool missing = j.missing();
    d.x_(missing ? 0.0 : j.position.x());
    d.y_(missing ? 0.0 : j.position.y());
    d.z_(missing ? 0.0 : j.position.z());
    d.confidence_(missing ? 0.0F : j.confidence);
    d.missing_(missing);
  }
}

std::optional<DatagramRejection> from_dds(const dds_msgs::SkeletonFrame& in, InboundMessage& out) noexcept {
  const std::optional<double> stamp = from_dds_time(in.header_().stamp_());
  if (!stamp) return DatagramRejection::BadField;
  SkeletonFrame& f = out.frame;
  f.timestamp = *stamp;
  f.camera_id = in.camera_();
  f.person_id = in.person_();
  for (std::size_t i = 0; i < kJointCount; ++i) {
    const sweepwatch_msgs::msg::dds_::Joint_& d = in.joints_()[i];
    const auto joint = static_cast<Joint>(i);
    if (d.missing_()) {
      f.clear(joint);
      continue;
    }
    if (!std::isfinite(d.x_()) || !std::isfinite(d.y_()) || !std::isfinite(d.z_()) || !std::isfinite(d.confidence_()))
      return DatagramRejection::NotFinite;
    if (!(d.confidence_() >= 0.0F && d.confidence_() <= 1.0F)) return DatagramRejection::BadField;
    f.observe(joint, Eigen::Vector3d(d.x_(), d.y_(), d.z_()), d.confidence_());
  }
  out.kind = InboundKind::Skeleton;
  out.sequence = in.sequence_();
  return std::nullopt;
}

void to_dds(const JointStateMessage& state, dds_msgs::JointState& out) {
  to_dds_time(state.stamp_s, out.header_().stamp_());
  out.header_().frame_id_("");
  out.name_().clear();
  if (state.named)
    for (const JointName& n : state.names) out.name_().emplace_back(n.view());
  out.position_().assign(state.q.data(), state.q.data() + kRobotDof);
  out.velocity_().assign(state.qdot.data(), state.qdot.data() + kRobotDof);
  out.effort_().clear();
}

std::optional<DatagramRejection> from_dds(const dds_msgs::JointState& in, std::uint64_t sequence, InboundMessage& out) noexcept {
  const std::optional<double> stamp = from_dds_time(in.header_().stamp_());
  if (!stamp) return DatagramRejection::BadField;
  if (in.position_().size() != kRobotDof || in.velocity_().size() != kRobotDof) return DatagramRejection::WrongCount;
  for (std::size_t i = 0; i < kRobotDof; ++i)
    if (!std::isfinite(in.position_()[i]) || !std::isfinite(in.velocity_()[i])) return DatagramRejection::NotFinite;
  // name: empty (the robot's order) or one per position.
  if (!in.name_().empty() && in.name_().size() != kRobotDof) return DatagramRejection::WrongCount;
  out.joints.named = !in.name_().empty();
  for (std::size_t i = 0; out.joints.named && i < kRobotDof; ++i)
    if (!out.joints.names[i].assign(in.name_()[i])) return DatagramRejection::BadField;
  out.joints.stamp_s = *stamp;
  for (std::size_t i = 0; i < kRobotDof; ++i) {
    out.joints.q[static_cast<Eigen::Index>(i)] = in.position_()[i];
    out.joints.qdot[static_cast<Eigen::Index>(i)] = in.velocity_()[i];
  }
  out.kind = InboundKind::JointState;
  out.sequence = sequence;
  return std::nullopt;
}

void to_dds(const MonitorEvent& event, dds_msgs::Verdict& out) {
  VerdictMessage m;
  verdict_message_of(event, m);  // the same fields as the UDP verdict datagram
  out.sequence_(m.sequence);
  out.time_(m.time_s);
  out.verdict_(static_cast<std::uint8_t>(m.verdict));
  out.reason_(to_string(m.reason));
  out.speed_scale_(m.speed_scale);
  out.time_to_contact_(m.time_to_contact_s);
  out.body_part_(std::move(m.body_part));
  out.link_(static_cast<std::int32_t>(m.link));
}

std::optional<DatagramRejection> from_dds(const dds_msgs::Verdict& in, VerdictMessage& out) noexcept {
  if (in.verdict_() >= kVerdictCount) return DatagramRejection::BadField;
  VerdictReason reason = VerdictReason::NoData;
  if (!reason_named(in.reason_(), reason)) return DatagramRejection::BadField;
  try {  // std::bad_alloc only, for a body part's name
    out.body_part = in.body_part_();
  } catch (...) {
    return DatagramRejection::BadField;
  }
  out.sequence = in.sequence_();
  out.time_s = in.time_();
  out.verdict = static_cast<Verdict>(in.verdict_());
  out.reason = reason;
  out.speed_scale = in.speed_scale_();
  out.time_to_contact_s = in.time_to_contact_();
  out.link = in.link_();
  return check_verdict_message(out);  // the UDP datagram's rules
}

}  // namespace sweepwatch
