#include "sweepwatch/net/verdict_datagram.hpp"

#include <cmath>

#include <nlohmann/json.hpp>

#include "io/json_reader.hpp"
#include "sweepwatch/net/inbound_datagram.hpp"

namespace sweepwatch {
namespace {

using nlohmann::json;

}  // namespace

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

std::optional<DatagramRejection> decode_verdict_datagram(std::string_view bytes, VerdictMessage& out) noexcept {
  if (bytes.size() > kMaxDatagramBytes) return DatagramRejection::Oversize;
  try {  // nothing below throws but std::bad_alloc, bounded by the size checked above
    json doc;
    detail::JsonError error;
    if (!detail::parse_json(bytes, doc, error)) return DatagramRejection::BadJson;
    if (!doc.is_object()) return DatagramRejection::BadField;
    VerdictMessage m;
    const auto seq = doc.find("seq");
    const auto t = doc.find("t");
    const auto verdict = doc.find("verdict");
    const auto reason = doc.find("reason");
    const auto scale = doc.find("speed_scale");
    if (seq == doc.end() || !seq->is_number_unsigned() || t == doc.end() || !t->is_number() || verdict == doc.end() ||
        !verdict->is_string() || reason == doc.end() || !reason->is_string() || scale == doc.end() || !scale->is_number())
      return DatagramRejection::BadField;
    m.sequence = seq->get<std::uint64_t>();
    m.time_s = t->get<double>();
    m.speed_scale = scale->get<double>();
    if (!std::isfinite(m.time_s)) return DatagramRejection::NotFinite;
    if (!(m.speed_scale >= 0.0 && m.speed_scale <= 1.0)) return DatagramRejection::BadField;
    if (!verdict_named(verdict->get<std::string>(), m.verdict) || !reason_named(reason->get<std::string>(), m.reason))
      return DatagramRejection::BadField;
    if (const auto c = doc.find("collision"); c != doc.end() && c->is_object()) {
      if (const auto ttc = c->find("time_to_contact"); ttc != c->end() && ttc->is_number()) m.time_to_contact_s = ttc->get<double>();
      if (const auto part = c->find("body_part"); part != c->end() && part->is_string()) m.body_part = part->get<std::string>();
      if (const auto link = c->find("link"); link != c->end() && link->is_number_integer()) m.link = link->get<int>();
    }
    out = std::move(m);
    return std::nullopt;
  } catch (...) {
    return DatagramRejection::BadJson;
  }
}

}  // namespace sweepwatch
