#include "core/yaml_reader.hpp"

#include <cmath>

namespace sweepwatch::detail {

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
  return root;
}

std::size_t YamlReader::line(const YAML::Node& n) noexcept {
  if (!n) return 0;  // absent: yaml-cpp has no mark for it
  const YAML::Mark m = n.Mark();
  return m.line >= 0 ? static_cast<std::size_t>(m.line) + 1 : 0;
}

YAML::Node YamlReader::section(const YAML::Node& n, const std::string& path) const {
  if (n && n.IsScalar()) throw InputError(file_, line(n), path, "expected a mapping");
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
