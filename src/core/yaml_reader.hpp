#pragma once
// Private helper of the YAML readers (body profile, scenario, suite): the one typed YAML reader.
// Every error is an InputError naming the file, the 1-based line and the field, a dotted path
// such as "monitor.grid" or "robot.tasks[0].clip" that the caller gives.

#include <cstddef>
#include <filesystem>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <yaml-cpp/yaml.h>

#include "sweepwatch/core/input_error.hpp"
#include "sweepwatch/core/value_range.hpp"

namespace sweepwatch::detail {

class YamlReader {
 public:
  explicit YamlReader(std::string file) : file_(std::move(file)) {}

  [[nodiscard]] const std::string& file() const noexcept { return file_; }

  /// The file's root mapping; "cannot open", parse errors (with their line), a root that is not
  /// a mapping and a key given twice in any mapping ("duplicate key (first at line N)", at the
  /// second one, its dotted path as the field) throw.
  [[nodiscard]] YAML::Node load() const;

  /// 1-based line of a node, 0 when unknown (or the node is absent).
  [[nodiscard]] static std::size_t line(const YAML::Node& n) noexcept;

  /// `n` when its keys can be looked up: a scalar (yaml-cpp would throw BadSubscript) or a list
  /// (every key would read absent) throws "expected a mapping"; absent, null and mapping nodes pass.
  [[nodiscard]] YAML::Node section(const YAML::Node& n, const std::string& path) const;

  /// `n` when it is a list (a sequence) or absent; anything else throws "expected a list".
  [[nodiscard]] YAML::Node list(const YAML::Node& n, const std::string& path) const;

  /// parent[key], which must be there ("missing" at the parent's line).
  [[nodiscard]] YAML::Node require(const YAML::Node& parent, const std::string& key, const std::string& path) const;

  /// `n` as T, or "expected WHAT" (WHAT: "a string", "true or false", ...).
  template <typename T>
  [[nodiscard]] T as(const YAML::Node& n, const std::string& path, const char* what) const {
    try {
      return n.as<T>();
    } catch (const YAML::Exception&) {
      throw InputError(file_, line(n), path, std::string("expected ") + what);
    }
  }

  /// A finite number ("expected a number", "not finite").
  [[nodiscard]] double number(const YAML::Node& n, const std::string& path) const;
  /// parent[key] as a finite number; the key must be there.
  [[nodiscard]] double number(const YAML::Node& parent, const std::string& key, const std::string& path) const;
  /// parent[key] as a finite number, `fallback` when the key is absent.
  [[nodiscard]] double number_or(const YAML::Node& parent, const std::string& key, const std::string& path, double fallback) const;
  /// parent[key] as a finite number > 0 ("must be > 0"); the key must be there.
  [[nodiscard]] double positive(const YAML::Node& parent, const std::string& key, const std::string& path) const;
  /// parent[key] as a finite number > 0, `fallback` when the key is absent.
  [[nodiscard]] double positive_or(const YAML::Node& parent, const std::string& key, const std::string& path, double fallback) const;
  /// parent[key] as a finite number inside `range` (the range's words when outside: "must lie in
  /// [0, 0.3] m"), `fallback` when the key is absent (not checked: the caller's default).
  [[nodiscard]] double number_in(const YAML::Node& parent, const std::string& key, const std::string& path, double fallback,
                                 const ValueRange& range) const;
  /// number_in, and a whole number ("expected a whole number").
  [[nodiscard]] double whole_number_in(const YAML::Node& parent, const std::string& key, const std::string& path, double fallback,
                                       const ValueRange& range) const;
  /// A list of exactly `count` finite numbers ("expected a list of N numbers"; an element's field
  /// is "PATH[i]").
  [[nodiscard]] std::vector<double> numbers(const YAML::Node& n, const std::string& path, std::size_t count) const;
  /// [x, y, z]: a list of 3 finite numbers.
  [[nodiscard]] Eigen::Vector3d vec3(const YAML::Node& n, const std::string& path) const;
  /// A path string; a relative one is taken relative to the folder of this file.
  [[nodiscard]] std::filesystem::path relative_path(const YAML::Node& n, const std::string& path) const;

 private:
  [[nodiscard]] double positive(const YAML::Node& n, const std::string& path) const;
  /// parent[key] (absent or not) after section(parent, the parent's path taken from PATH); absent
  /// when the parent is.
  [[nodiscard]] YAML::Node child(const YAML::Node& parent, const std::string& key, const std::string& path) const;

  std::string file_;
};

}  // namespace sweepwatch::detail
