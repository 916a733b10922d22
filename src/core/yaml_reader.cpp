#include "core/yaml_reader.hpp"

#include <cmath>
#include <map>
#include <set>
#include <utility>
#include <vector>

namespace sweepwatch::detail {
namespace {

// Throws at the second of two equal keys in any mapping of the document (yaml-cpp keeps both in
// a map's iteration and answers a lookup with one of them). Iterative, and each node is visited
// once however often aliases repeat it (a node is known by where it is written).
void refuse_duplicate_keys(const std::string& file, const YAML::Node& root) {
  std::vector<std::pair<YAML::Node, std::string>> todo{{root, std::string()}};
  std::set<std::pair<int, int>> visited;  // (Mark().pos, type) of the mappings and lists walked
  while (!todo.empty()) {
    auto [node, path] = std::move(todo.back());
    todo.pop_back();
    if (!node.IsMap() && !node.IsSequence()) continue;
    const int pos = node.Mark().pos;
    if (pos >= 0 && !visited.emplace(pos, static_cast<int>(node.Type())).second) continue;  // an alias of one walked
    if (node.IsMap()) {
      std::map<std::string, std::size_t> seen;  // key → its line
      for (auto it = node.begin(); it != node.end(); ++it) {
        if (!it->first.IsScalar()) continue;  // a complex key: nothing in sweepwatch reads one
        const std::string& key = it->first.Scalar();
        const std::string child = path.empty() ? key : path + "." + key;
        const std::size_t line = YamlReader::line(it->first);
        if (const auto [first, inserted] = seen.emplace(key, line); !inserted)
          throw InputError(file, line, child, "duplicate key (first at line " + std::to_string(first->second) + ")");
        todo.emplace_back(it->second, child);
      }
    } else if (node.IsSequence()) {
      for (std::size_t i = 0; i < node.size(); ++i) todo.emplace_back(node[i], path + "[" + std::to_string(i) + "]");
    }
  }
}

}  // namespace

YAML::Node YamlReader::load() const {
  YAML::Node root;
  try {
    root = YAML::LoadFile(file_);
  } catch (const YAML::BadFile&) {
    throw InputError(file_, 0, "", "cannot open");
  } catch (const YAML::ParserException& e) {
    throw InputError(file_, static_cast<std::size_t>(e.mark.line + 1), "", e.msg);
  }
  if (!root.IsMap()) throw InputError(file_, 0, "", "expected a YAML mapping");
  refuse_duplicate_keys(file_, root);
  return root;
}

std::size_t YamlReader::line(const YAML::Node& n) noexcept {
  if (!n) return 0;  // absent: yaml-cpp has no mark for it
  const YAML::Mark m = n.Mark();
  return m.line >= 0 ? static_cast<std::size_t>(m.line) + 1 : 0;
}

YAML::Node YamlReader::section(const YAML::Node& n, const std::string& path) const {
  // A list is refused too: looking keys up in it finds none, so `monitor: [1, 2]` read as all
  // defaults (issue 16).
  if (n && !n.IsMap() && !n.IsNull()) throw InputError(file_, line(n), path, "expected a mapping");
  return n;
}

YAML::Node YamlReader::list(const YAML::Node& n, const std::string& path) const {
  if (n && !n.IsSequence()) throw InputError(file_, line(n), path, "expected a list");
  return n;
}

YAML::Node YamlReader::require(const YAML::Node& parent, const std::string& key, const std::string& path) const {
  const YAML::Node n = child(parent, key, path);
  if (!n) throw InputError(file_, line(parent), path, "missing");
  return n;
}

double YamlReader::number(const YAML::Node& n, const std::string& path) const {
  const double v = as<double>(n, path, "a number");
  if (!std::isfinite(v)) throw InputError(file_, line(n), path, "not finite");
  return v;
}

double YamlReader::number(const YAML::Node& parent, const std::string& key, const std::string& path) const {
  return number(require(parent, key, path), path);
}

double YamlReader::number_or(const YAML::Node& parent, const std::string& key, const std::string& path, double fallback) const {
  const YAML::Node n = child(parent, key, path);
  return n ? number(n, path) : fallback;
}

double YamlReader::positive(const YAML::Node& parent, const std::string& key, const std::string& path) const {
  return positive(require(parent, key, path), path);
}

double YamlReader::positive_or(const YAML::Node& parent, const std::string& key, const std::string& path, double fallback) const {
  const YAML::Node n = child(parent, key, path);
  return n ? positive(n, path) : fallback;
}

double YamlReader::number_in(const YAML::Node& parent, const std::string& key, const std::string& path, double fallback,
                             const ValueRange& range) const {
  const YAML::Node n = child(parent, key, path);
  if (!n) return fallback;
  const double v = number(n, path);
  if (!range.contains(v)) throw InputError(file_, line(n), path, range.describe());
  return v;
}

double YamlReader::whole_number_in(const YAML::Node& parent, const std::string& key, const std::string& path, double fallback,
                                   const ValueRange& range) const {
  const double v = number_in(parent, key, path, fallback, range);
  if (v != std::floor(v)) throw InputError(file_, line(parent[key]), path, "expected a whole number");
  return v;
}

double YamlReader::positive(const YAML::Node& n, const std::string& path) const {
  const double v = number(n, path);
  if (!(v > 0.0)) throw InputError(file_, line(n), path, "must be > 0");
  return v;
}

std::vector<double> YamlReader::numbers(const YAML::Node& n, const std::string& path, std::size_t count) const {
  if (!n || !n.IsSequence() || n.size() != count)
    throw InputError(file_, line(n), path, "expected a list of " + std::to_string(count) + " numbers");
  std::vector<double> v;
  v.reserve(count);
  for (std::size_t i = 0; i < count; ++i) v.push_back(number(n[i], path + "[" + std::to_string(i) + "]"));
  return v;
}

Eigen::Vector3d YamlReader::vec3(const YAML::Node& n, const std::string& path) const {
  const std::vector<double> v = numbers(n, path, 3);
  return {v[0], v[1], v[2]};
}

std::filesystem::path YamlReader::relative_path(const YAML::Node& n, const std::string& path) const {
  const std::filesystem::path p = as<std::string>(n, path, "a path");
  return p.is_absolute() ? p : std::filesystem::path(file_).parent_path() / p;
}

YAML::Node YamlReader::child(const YAML::Node& parent, const std::string& key, const std::string& path) const {
  if (!parent) return parent;
  const auto dot = path.rfind('.');  // the parent's path: PATH is "PARENT.KEY", or KEY at the root
  const YAML::Node p = section(parent, dot == std::string::npos ? std::string() : path.substr(0, dot));
  return p[key];
}

}  // namespace sweepwatch::detail
