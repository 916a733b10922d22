#include "io/json_reader.hpp"

#include <algorithm>
#include <iterator>
#include <utility>
#include <vector>

namespace sweepwatch::detail {
namespace {

using nlohmann::json;

// A pointer into the text that counts the characters the parser has taken, so that a SAX event
// knows where in the text it is (nlohmann passes a position only to parse errors).
class CountingIterator {
 public:
  using iterator_category = std::forward_iterator_tag;
  using value_type = char;
  using difference_type = std::ptrdiff_t;
  using pointer = const char*;
  using reference = const char&;

  CountingIterator() = default;
  CountingIterator(const char* p, std::size_t* taken) : p_(p), taken_(taken) {}
  reference operator*() const { return *p_; }
  CountingIterator& operator++() {
    ++p_;
    ++*taken_;
    return *this;
  }
  CountingIterator operator++(int) {
    CountingIterator old = *this;
    ++*this;
    return old;
  }
  bool operator==(const CountingIterator& o) const { return p_ == o.p_; }
  bool operator!=(const CountingIterator& o) const { return p_ != o.p_; }

 private:
  const char* p_ = nullptr;
  std::size_t* taken_ = nullptr;
};

// Builds the document, as nlohmann's DOM parser does, refusing a key its object already holds.
// Iterative (a stack of open containers), so nesting depth costs heap, not stack.
class Builder : public nlohmann::json_sax<json> {
 public:
  Builder(json& root, std::string_view text, const std::size_t& taken, JsonError& error)
      : root_(root), text_(text), taken_(taken), error_(error) {}

  bool null() override { return value(nullptr); }
  bool boolean(bool v) override { return value(v); }
  bool number_integer(number_integer_t v) override { return value(v); }
  bool number_unsigned(number_unsigned_t v) override { return value(v); }
  bool number_float(number_float_t v, const string_t&) override { return value(v); }
  bool string(string_t& v) override { return value(std::move(v)); }
  bool binary(binary_t& v) override { return value(json::binary(std::move(v))); }
  bool start_object(std::size_t) override { return open(json::object()); }
  bool end_object() override { return close(); }
  bool start_array(std::size_t) override { return open(json::array()); }
  bool end_array() override { return close(); }

  bool key(string_t& k) override {
    if (open_.back()->contains(k)) {
      // The lexer has just taken the key's closing quote; the key starts at the quote before it
      // that no backslash escapes.
      const std::size_t close_quote = taken_ == 0 ? 0 : std::min(taken_, text_.size()) - 1;
      std::size_t start = close_quote;
      while (start > 0) {
        --start;
        if (text_[start] != '"') continue;
        std::size_t slashes = 0;
        while (slashes < start && text_[start - 1 - slashes] == '\\') ++slashes;
        if (slashes % 2 == 0) break;
      }
      set_position(start);
      error_.key = k;
      error_.message = "duplicate key";
      return false;
    }
    key_ = std::move(k);
    return true;
  }

  bool parse_error(std::size_t position, const std::string&, const nlohmann::detail::exception& ex) override {
    // `position` counts the characters read, the offending one included (one past the end at
    // the end of the text).
    set_position(position == 0 ? 0 : std::min(position - 1, text_.size()));
    std::string reason = ex.what();
    if (const auto id_end = reason.find("] "); reason.rfind("[json.exception.", 0) == 0 && id_end != std::string::npos)
      reason.erase(0, id_end + 2);
    if (reason.rfind("parse error", 0) == 0) {
      if (const auto colon = reason.find(": "); colon != std::string::npos) reason.erase(0, colon + 2);
    }
    if (const auto last = reason.find("; last read: "); last != std::string::npos) reason.erase(last);
    error_.key.clear();
    error_.message = "not valid JSON: " + reason;
    return false;
  }

 private:
  json* place(json&& v) {
    if (open_.empty()) {
      root_ = std::move(v);
      return &root_;
    }
    json& parent = *open_.back();
    if (parent.is_array()) {
      parent.push_back(std::move(v));
      return &parent.back();
    }
    json& slot = parent[key_];
    slot = std::move(v);
    return &slot;
  }
  bool value(json&& v) {
    place(std::move(v));
    return true;
  }
  bool open(json&& container) {
    open_.push_back(place(std::move(container)));
    return true;
  }
  bool close() {
    open_.pop_back();
    return true;
  }
  void set_position(std::size_t index) {
    const std::string_view before = text_.substr(0, index);
    error_.line = 1 + static_cast<std::size_t>(std::count(before.begin(), before.end(), '\n'));
    const std::size_t nl = before.rfind('\n');
    error_.column = index - (nl == std::string_view::npos ? 0 : nl + 1) + 1;
  }

  json& root_;
  std::string_view text_;
  const std::size_t& taken_;
  JsonError& error_;
  std::vector<json*> open_;  // the containers being filled, innermost last
  std::string key_;
};

}  // namespace

bool parse_json(std::string_view text, json& out, JsonError& error) {
  std::size_t taken = 0;
  json root;
  Builder builder(root, text, taken, error);
  const CountingIterator begin(text.data(), &taken);
  const CountingIterator end(text.data() + text.size(), &taken);
  if (!json::sax_parse(begin, end, &builder)) return false;
  out = std::move(root);
  return true;
}

}  // namespace sweepwatch::detail
