#include "sweepwatch/net/verdict_datagram.hpp"

#include <algorithm>
#include <array>
#include <cmath>

#include <nlohmann/json.hpp>

#include "net/datagram_json.hpp"
#include "sweepwatch/human/body_part.hpp"
#include "sweepwatch/net/inbound_datagram.hpp"
#include "sweepwatch/robot/robot_model.hpp"

namespace sweepwatch {
namespace {

using nlohmann::json;
using nlohmann::ordered_json;

// The datagram's keys, in the order written (README "Datagrams").
constexpr std::array<const char*, 8> kKeys = {"seq", "t", "verdict", "speed_scale", "reason", "time_to_contact", "body_part", "link"};
enum Field : std::size_t { Seq, Time, VerdictName, SpeedScale, ReasonName, TimeToContact, BodyPartName, Link };

bool body_part_named(std::string_view name) noexcept {
  for (std::size_t p = 0; p < kBodyPartCount; ++p)
    if (name == body_part_name(static_cast<BodyPart>(p))) return true;
  return false;
}

}  // namespace

void verdict_message_of(const MonitorEvent& event, VerdictMessage& out) {
  out.sequence = event.sequence;
  out.time_s = event.time;
  out.verdict = event.verdict;
  out.reason = event.reason;
  out.speed_scale = event.speed_scale;
  const bool contact = event.reason == VerdictReason::CollisionPredicted && event.collision.collision;
  out.time_to_contact_s = contact ? event.time_to_contact_s : std::numeric_limits<double>::infinity();
  if (contact)
    out.body_part.assign(body_part_name(label_body_part(event.collision.human_label)));
  else
    out.body_part.clear();
  out.link = contact ? static_cast<int>(event.collision.robot_label + 1) : 0;
}

std::optional<DatagramRejection> check_verdict_message(const VerdictMessage& m) noexcept {
  if (!std::isfinite(m.time_s)) return DatagramRejection::NotFinite;
  if (!(m.speed_scale >= 0.0 && m.speed_scale <= 1.0)) return DatagramRejection::BadField;
  if (std::isnan(m.time_to_contact_s) || m.time_to_contact_s == -std::numeric_limits<double>::infinity())
    return DatagramRejection::NotFinite;
  const bool named = !m.body_part.empty() || m.link != 0;
  if (!named) return std::isfinite(m.time_to_contact_s) ? std::optional(DatagramRejection::BadField) : std::nullopt;  // a time without a contact
  if (m.reason != VerdictReason::CollisionPredicted) return DatagramRejection::BadField;  // a contact the reason does not report
  if (!body_part_named(m.body_part) || m.link < 1 || m.link > static_cast<int>(kRobotDof)) return DatagramRejection::BadField;
  return std::nullopt;
}

bool verdict_named(std::string_view name, Verdict& out) noexcept {
  for (int v = 0; v < kVerdictCount; ++v)
    if (name == to_string(static_cast<Verdict>(v))) {
      out = static_cast<Verdict>(v);
      return true;
    }
  return false;
}

bool reason_named(std::string_view name, VerdictReason& out) noexcept {
  for (int r = 0; r < kVerdictReasonCount; ++r)
    if (name == to_string(static_cast<VerdictReason>(r))) {
      out = static_cast<VerdictReason>(r);
      return true;
    }
  return false;
}

// Two documents built once, a verdict with a contact and one without (a value that changed
// between a string and null would be allocated anew), whose values are overwritten in place, and
// written through one DatagramSerializer. Non-finite numbers are written null, as format_event()
// writes them.
struct VerdictDatagramWriter::Documents {
  struct Document {
    explicit Document(bool contact) {
      for (const char* key : kKeys) doc[key] = nullptr;
      for (Field f : {VerdictName, ReasonName}) doc[kKeys[f]] = std::string();
      if (contact) doc[kKeys[BodyPartName]] = std::string();
      for (std::size_t f = 0; f < kKeys.size(); ++f) value[f] = &doc[kKeys[f]];  // stable: no key is added after
      std::size_t longest = 0;  // every name fits without growing
      for (int r = 0; r < kVerdictReasonCount; ++r) longest = std::max(longest, std::string_view(to_string(static_cast<VerdictReason>(r))).size());
      for (Field f : {VerdictName, ReasonName}) value[f]->get_ref<std::string&>().reserve(longest);
    }
    ordered_json doc;
    std::array<ordered_json*, kKeys.size()> value{};
  };
  Documents() : with_contact(true), without_contact(false) {}
  Document with_contact, without_contact;
  detail::DatagramSerializer serializer;
};

VerdictDatagramWriter::VerdictDatagramWriter() : documents_(std::make_unique<Documents>()) {}
VerdictDatagramWriter::~VerdictDatagramWriter() = default;

std::string_view VerdictDatagramWriter::write(const VerdictMessage& m) {
  const bool contact = m.link > 0;
  Documents::Document& d = contact ? documents_->with_contact : documents_->without_contact;
  *d.value[Seq] = m.sequence;
  *d.value[Time] = m.time_s;
  d.value[VerdictName]->get_ref<std::string&>().assign(to_string(m.verdict));
  *d.value[SpeedScale] = m.speed_scale;
  d.value[ReasonName]->get_ref<std::string&>().assign(to_string(m.reason));
  if (contact) {
    *d.value[TimeToContact] = m.time_to_contact_s;
    d.value[BodyPartName]->get_ref<std::string&>().assign(m.body_part);
    *d.value[Link] = m.link;
  }
  return documents_->serializer.write(d.doc);
}

std::optional<DatagramRejection> decode_verdict_datagram(std::string_view bytes, VerdictMessage& out) noexcept {
  try {  // nothing below throws but std::bad_alloc, bounded by the size parse_datagram() checks
    json doc;
    if (const auto r = detail::parse_datagram(bytes, doc)) return r;
    if (!doc.is_object() || doc.size() != kKeys.size()) return DatagramRejection::BadField;
    std::array<const json*, kKeys.size()> value{};
    for (std::size_t f = 0; f < kKeys.size(); ++f) {
      const auto it = doc.find(kKeys[f]);
      if (it == doc.end()) return DatagramRejection::BadField;  // missing, or (the count is right) another in its place
      value[f] = &*it;
    }
    const auto is_string = [](const json* v) { return v->is_string(); };
    if (!value[Seq]->is_number_unsigned() || !value[Time]->is_number() || !is_string(value[VerdictName]) ||
        !value[SpeedScale]->is_number() || !is_string(value[ReasonName]))
      return DatagramRejection::BadField;
    VerdictMessage m;
    m.sequence = value[Seq]->get<std::uint64_t>();
    m.time_s = value[Time]->get<double>();
    m.speed_scale = value[SpeedScale]->get<double>();
    if (!verdict_named(value[VerdictName]->get_ref<const std::string&>(), m.verdict) ||
        !reason_named(value[ReasonName]->get_ref<const std::string&>(), m.reason))
      return DatagramRejection::BadField;
    const json& ttc = *value[TimeToContact];
    const json& part = *value[BodyPartName];
    const json& link = *value[Link];
    if (!ttc.is_null() && !ttc.is_number()) return DatagramRejection::BadField;
    if (ttc.is_number()) {
      m.time_to_contact_s = ttc.get<double>();
      if (!std::isfinite(m.time_to_contact_s)) return DatagramRejection::NotFinite;
    }
    if (part.is_null() != link.is_null()) return DatagramRejection::BadField;  // a contact names both or neither
    if (!part.is_null()) {
      if (!part.is_string() || !link.is_number_integer() || link.get<std::int64_t>() < 1 ||
          link.get<std::int64_t>() > static_cast<std::int64_t>(kRobotDof))
        return DatagramRejection::BadField;
      m.body_part = part.get<std::string>();
      m.link = static_cast<int>(link.get<std::int64_t>());
    }
    if (const auto r = check_verdict_message(m)) return r;
    out = std::move(m);
    return std::nullopt;
  } catch (...) {
    return DatagramRejection::BadJson;
  }
}

}  // namespace sweepwatch
