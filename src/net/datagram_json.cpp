#include "net/datagram_json.hpp"

#include <memory>
#include <string>

#include "io/json_reader.hpp"
#include "sweepwatch/net/inbound_datagram.hpp"

namespace sweepwatch::detail {
namespace {

// Deeper than kMaxDatagramNesting, counting brackets outside strings: checked on the bytes, so
// that no parse of a deep document is begun.
bool nested_too_deep(std::string_view bytes) noexcept {
  int depth = 0;
  bool in_string = false;
  bool escaped = false;
  for (const char c : bytes) {
    if (in_string) {
      if (escaped) {
        escaped = false;
      } else if (c == '\\') {
        escaped = true;
      } else if (c == '"') {
        in_string = false;
      }
      continue;
    }
    if (c == '"') {
      in_string = true;
    } else if (c == '[' || c == '{') {
      if (++depth > kMaxDatagramNesting) return true;
    } else if (c == ']' || c == '}') {
      --depth;
    }
  }
  return false;
}

// A syntax error where a non-finite number was written (NaN, Infinity: not JSON) or a number too
// large for a double.
bool error_at_non_finite(std::string_view bytes, const JsonError& e) noexcept {
  if (e.message.find("overflow") != std::string::npos) return true;
  std::size_t at = 0;  // the error's byte offset (a datagram may hold newlines)
  for (std::size_t line = 1; line < e.line && at < bytes.size(); ++at)
    if (bytes[at] == '\n') ++line;
  at += e.column > 0 ? e.column - 1 : 0;
  if (at >= bytes.size()) return false;
  std::string_view rest = bytes.substr(at);
  if (!rest.empty() && (rest.front() == '-' || rest.front() == '+')) rest.remove_prefix(1);
  for (const std::string_view word : {"NaN", "nan", "Infinity", "inf", "Inf"})
    if (rest.substr(0, word.size()) == word) return true;
  return false;
}

}  // namespace

std::optional<DatagramRejection> parse_datagram(std::string_view bytes, nlohmann::json& doc) {
  if (bytes.size() > kMaxDatagramBytes) return DatagramRejection::Oversize;
  if (nested_too_deep(bytes)) return DatagramRejection::TooDeep;
  JsonError error;
  if (!parse_json(bytes, doc, error)) return error_at_non_finite(bytes, error) ? DatagramRejection::NotFinite : DatagramRejection::BadJson;
  return std::nullopt;
}

DatagramSerializer::DatagramSerializer()
    : serializer_(std::make_shared<nlohmann::detail::output_string_adapter<char, std::string>>(bytes_), ' ',
                  nlohmann::detail::error_handler_t::replace) {
  bytes_.reserve(kMaxDatagramBytes);
}

std::string_view DatagramSerializer::write(const nlohmann::ordered_json& doc) {
  bytes_.clear();
  serializer_.dump(doc, false, false, 0);
  return bytes_;
}

}  // namespace sweepwatch::detail
