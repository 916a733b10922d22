#pragma once
/// \file
/// The verdict a live cell publishes, as a robot-side adapter reads it. The datagram is the
/// monitor's event line (README "Events", written by format_event(): one writer for the events
/// file and the wire); this reads the fields an adapter acts on.

#include <cstdint>
#include <limits>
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

/// The verdict and the reason named as to_string() names them (the events file, README
/// "Events"); false for another name.
[[nodiscard]] bool verdict_named(std::string_view name, Verdict& out) noexcept;
[[nodiscard]] bool reason_named(std::string_view name, VerdictReason& out) noexcept;

/// `bytes` into `out`, or why not (a speed scale outside [0, 1], an unknown verdict or reason:
/// BadField). Bounded as the inbound decoder is.
[[nodiscard]] std::optional<DatagramRejection> decode_verdict_datagram(std::string_view bytes, VerdictMessage& out) noexcept;

}  // namespace sweepwatch
