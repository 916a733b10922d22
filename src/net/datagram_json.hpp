#pragma once
// The JSON of one datagram, parsed by the project's reader (io/json_reader.hpp) within the bounds
// every datagram decoder keeps: the inbound one (skeleton frames, joint states) and the verdict's.

#include <optional>
#include <string_view>

#include <nlohmann/json.hpp>

#include "sweepwatch/net/datagram_rejection.hpp"

namespace sweepwatch::detail {

/// `bytes` into `doc`, or why not: longer than kMaxDatagramBytes (Oversize), nested deeper than
/// kMaxDatagramNesting (TooDeep: checked on the bytes, before any parse), a NaN, Infinity or a
/// number beyond a double (NotFinite), not one valid JSON value or a key given twice (BadJson).
/// Throws std::bad_alloc only.
[[nodiscard]] std::optional<DatagramRejection> parse_datagram(std::string_view bytes, nlohmann::json& doc);

}  // namespace sweepwatch::detail
