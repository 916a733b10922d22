#pragma once
/// \file
/// The verdict a live cell publishes over UDP, as a robot-side adapter reads it: one JSON object
/// of exactly the fields an adapter acts on (README "Datagrams"), in this order:
///   {"seq":34,"t":1.2666616,"verdict":"slow","speed_scale":0.3154,"reason":"collision predicted",
///    "time_to_contact":0.467,"body_part":"head","link":5}
/// with "time_to_contact", "body_part" and "link" null when no contact is predicted (a non-finite
/// number is written null, as in the events file). The events file keeps the whole event line
/// (format_event(), README "Events").

#include <cstdint>
#include <limits>
#include <memory>
#include <optional>
#include <string>
#include <string_view>

#include "sweepwatch/monitor/monitor.hpp"
#include "sweepwatch/net/datagram_rejection.hpp"

namespace sweepwatch {

struct VerdictMessage {
  std::uint64_t sequence = 0;
  double time_s = 0.0;  ///< the event's time, on the cell's schedule clock
  Verdict verdict = Verdict::Stop;
  VerdictReason reason = VerdictReason::NoData;
  double speed_scale = 0.0;
  double time_to_contact_s = std::numeric_limits<double>::infinity();  ///< inf: no contact predicted
  std::string body_part;  ///< empty: no contact predicted
  int link = 0;           ///< 1–6; 0: no contact predicted
};

/// The verdict an event publishes: its contact (time to contact, body part, link) when the
/// reason is a predicted collision, as the events file's "collision" reports it. Allocation-free
/// into an `out` reused between calls (a body part's name fits a string's own buffer).
void verdict_message_of(const MonitorEvent& event, VerdictMessage& out);

/// The verdict and the reason named as to_string() names them (the events file, README
/// "Events"); false for another name.
[[nodiscard]] bool verdict_named(std::string_view name, Verdict& out) noexcept;
[[nodiscard]] bool reason_named(std::string_view name, VerdictReason& out) noexcept;

/// Whether `m` is a verdict an adapter may act on, or why not — the one rule for every transport
/// (the UDP datagram and the DDS Verdict message): a finite time (else NotFinite), a speed scale in
/// [0, 1], and a contact (time to contact, body part, link) only with the reason `collision
/// predicted`, named whole — a known body part and a link in 1–6 together, a time to contact only
/// with them (BadField; a time to contact that is NaN or −inf: NotFinite).
[[nodiscard]] std::optional<DatagramRejection> check_verdict_message(const VerdictMessage& m) noexcept;

/// Writes verdicts as the datagram above, with nlohmann's serializer into a buffer it keeps:
/// allocation-free in steady state (once every name has been written once).
class VerdictDatagramWriter {
 public:
  VerdictDatagramWriter();
  ~VerdictDatagramWriter();
  VerdictDatagramWriter(const VerdictDatagramWriter&) = delete;
  VerdictDatagramWriter& operator=(const VerdictDatagramWriter&) = delete;
  /// The datagram of `m`, valid until the next call. Throws std::bad_alloc only.
  [[nodiscard]] std::string_view write(const VerdictMessage& m);

 private:
  struct Documents;
  std::unique_ptr<Documents> documents_;
};

/// `bytes` into `out`, or why not: not one JSON object (BadJson; bounded as the inbound decoder
/// is: Oversize, TooDeep), a field missing, unknown or of the wrong type, a speed scale outside
/// [0, 1], an unknown verdict, reason or body part, a link outside 1–6, a contact given in part or
/// with a reason other than `collision predicted` (BadField), a time or time to contact beyond a
/// double (NotFinite): check_verdict_message() on what it read.
[[nodiscard]] std::optional<DatagramRejection> decode_verdict_datagram(std::string_view bytes, VerdictMessage& out) noexcept;

}  // namespace sweepwatch
