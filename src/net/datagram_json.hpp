#pragma once
// The JSON of one datagram, parsed by the project's reader (io/json_reader.hpp) within the bounds
// every datagram decoder keeps: the inbound one (skeleton frames, joint states) and the verdict's;
// and written, allocation-free, by the datagram writers (the verdict's, the skeleton frame's).

#include <optional>
#include <string>
#include <string_view>

#include <nlohmann/json.hpp>

#include "sweepwatch/net/datagram_rejection.hpp"

namespace sweepwatch::detail {

/// `bytes` into `doc`, or why not: longer than kMaxDatagramBytes (Oversize), nested deeper than
/// kMaxDatagramNesting (TooDeep: checked on the bytes, before any parse), a NaN, Infinity or a
/// number beyond a double (NotFinite), not one valid JSON value or a key given twice (BadJson).
/// Throws std::bad_alloc only.
[[nodiscard]] std::optional<DatagramRejection> parse_datagram(std::string_view bytes, nlohmann::json& doc);

/// nlohmann's serializer bound once to a buffer it keeps (json::dump() makes a new string and a
/// new output adapter on every call): a document written with it allocates nothing once the
/// buffer is as long as the longest datagram (reserved: kMaxDatagramBytes). Non-finite numbers
/// come out `null` and invalid UTF-8 is replaced, as dump() with error_handler_t::replace writes them.
/// The serializer is nlohmann's `detail` class (stable in Debian 12's nlohmann-json 3.11.2).
class DatagramSerializer {
 public:
  DatagramSerializer();
  DatagramSerializer(const DatagramSerializer&) = delete;
  DatagramSerializer& operator=(const DatagramSerializer&) = delete;
  /// `doc` as compact JSON, the bytes json::dump() gives; valid until the next call.
  [[nodiscard]] std::string_view write(const nlohmann::ordered_json& doc);

 private:
  std::string bytes_;
  nlohmann::detail::serializer<nlohmann::ordered_json> serializer_;
};

}  // namespace sweepwatch::detail
