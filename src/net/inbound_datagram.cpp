#include "sweepwatch/net/inbound_datagram.hpp"

#include <cmath>

#include <nlohmann/json.hpp>

#include "io/recording_record.hpp"
#include "net/datagram_json.hpp"

namespace sweepwatch {
namespace {

using nlohmann::json;

bool read_sequence(const json& doc, std::uint64_t& sequence) noexcept {
  const auto it = doc.find("seq");
  if (it == doc.end() || !it->is_number_unsigned()) return false;
  sequence = it->get<std::uint64_t>();
  return true;
}

// Exactly kRobotDof finite numbers.
std::optional<DatagramRejection> read_joint_vector(const json& doc, const char* key, JointVector& out) noexcept {
  const auto it = doc.find(key);
  if (it == doc.end() || !it->is_array()) return DatagramRejection::BadField;
  if (it->size() != kRobotDof) return DatagramRejection::WrongCount;
  for (std::size_t k = 0; k < kRobotDof; ++k) {
    const json& v = (*it)[k];
    if (!v.is_number()) return DatagramRejection::BadField;
    const double x = v.get<double>();
    if (!std::isfinite(x)) return DatagramRejection::NotFinite;
    out[static_cast<Eigen::Index>(k)] = x;
  }
  return std::nullopt;
}

// Optional: exactly kRobotDof strings of at most JointName::kMaxBytes.
std::optional<DatagramRejection> read_joint_names(const json& doc, JointStateMessage& m) noexcept {
  const auto it = doc.find("names");
  if (it == doc.end()) return std::nullopt;
  if (!it->is_array()) return DatagramRejection::BadField;
  if (it->size() != kRobotDof) return DatagramRejection::WrongCount;
  for (std::size_t k = 0; k < kRobotDof; ++k) {
    const json& v = (*it)[k];
    if (!v.is_string() || !m.names[k].assign(v.get_ref<const std::string&>())) return DatagramRejection::BadField;
  }
  m.named = true;
  return std::nullopt;
}

std::optional<DatagramRejection> decode_joint_state(const json& doc, InboundMessage& out) noexcept {
  const auto t = doc.find("t");
  if (t == doc.end() || !t->is_number()) return DatagramRejection::BadField;
  JointStateMessage m;
  m.stamp_s = t->get<double>();
  if (!std::isfinite(m.stamp_s)) return DatagramRejection::NotFinite;
  if (!read_sequence(doc, out.sequence)) return DatagramRejection::BadField;
  if (const auto r = read_joint_vector(doc, "positions", m.q)) return r;
  if (const auto r = read_joint_vector(doc, "velocities", m.qdot)) return r;
  if (const auto r = read_joint_names(doc, m)) return r;
  out.kind = InboundKind::JointState;
  out.joints = m;
  return std::nullopt;
}

std::optional<DatagramRejection> decode_skeleton(const json& doc, InboundMessage& out) {
  LineError error;
  detail::RecordProblem problem = detail::RecordProblem::Field;
  if (!detail::read_recording_record(doc, out.frame, error, &problem)) {
    switch (problem) {
      case detail::RecordProblem::JointCount: return DatagramRejection::WrongCount;
      case detail::RecordProblem::NotFinite: return DatagramRejection::NotFinite;
      case detail::RecordProblem::Field: return DatagramRejection::BadField;
    }
  }
  if (!read_sequence(doc, out.sequence)) return DatagramRejection::BadField;
  out.kind = InboundKind::Skeleton;
  return std::nullopt;
}

}  // namespace

std::optional<DatagramRejection> decode_inbound_datagram(std::string_view bytes, InboundMessage& out) noexcept {
  try {  // nothing below throws but std::bad_alloc, bounded by the size parse_datagram() checks
    json doc;
    if (const auto r = detail::parse_datagram(bytes, doc)) return r;
    if (!doc.is_object()) return DatagramRejection::BadField;
    if (doc.contains("joints")) return decode_skeleton(doc, out);
    if (doc.contains("positions")) return decode_joint_state(doc, out);
    return DatagramRejection::UnknownKind;
  } catch (...) {
    return DatagramRejection::BadJson;
  }
}

}  // namespace sweepwatch
