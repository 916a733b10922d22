#pragma once
// Private helper of the YAML readers (body profile, scenario, suite): load a file, with parse
// errors as InputError naming the file and line, and the 1-based line of a node.

#include <cstddef>
#include <string>

#include <yaml-cpp/yaml.h>

#include "sweepwatch/core/input_error.hpp"

namespace sweepwatch::detail {

inline YAML::Node load_yaml_file(const std::string& file) {
  try {
    return YAML::LoadFile(file);
  } catch (const YAML::BadFile&) {
    throw InputError(file, 0, "", "cannot open");
  } catch (const YAML::ParserException& e) {
    throw InputError(file, static_cast<std::size_t>(e.mark.line + 1), "", e.msg);
  }
}

/// 1-based line of a node, 0 when unknown.
inline std::size_t yaml_line(const YAML::Node& n) { return n.Mark().line >= 0 ? static_cast<std::size_t>(n.Mark().line) + 1 : 0; }

}  // namespace sweepwatch::detail
