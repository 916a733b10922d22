#pragma once
// Private helper of the JSON readers (JSONL recordings, OpenPose and COCO-17 keypoint files): the
// one JSON parser. nlohmann's own parser keeps one value of a key given twice ({"t":99,"t":0}) and
// reports no position when it runs without exceptions; this one refuses a duplicate key and gives
// every error the 1-based line and column (in bytes) within the text it parsed.

#include <cstddef>
#include <string>
#include <string_view>

#include <nlohmann/json.hpp>

namespace sweepwatch::detail {

/// Why a text is not one valid JSON value.
struct JsonError {
  std::size_t line = 0;    ///< 1-based line within the text
  std::size_t column = 0;  ///< 1-based byte column within that line
  std::string key;         ///< the key given twice; empty for a syntax error
  std::string message;     ///< "not valid JSON: REASON" or "duplicate key"
};

/// `text` as one JSON value (white space around it allowed) into `out`; false with `error` when it
/// is not valid JSON (a number that overflows a double included) or an object has a key twice (the
/// error is at the second one).
[[nodiscard]] bool parse_json(std::string_view text, nlohmann::json& out, JsonError& error);

}  // namespace sweepwatch::detail
