#pragma once
// The options of every command that reads a skeleton source (inspect, convert, calibrate).

#include <optional>
#include <string>

#include <CLI/CLI.hpp>

#include "sweepwatch/io/recording.hpp"

namespace sweepwatch::app {

struct SourceArgs {
  std::string path;
  std::optional<double> rate_hz;
  double unit_m = 1.0;
  std::optional<double> bvh_scale;
  bool bvh_keep_first = false;
  bool bvh_drop_first = false;

  /// Registers the source as positional `name` and its reading options on `command`.
  void add_to(CLI::App& command, const std::string& name, const std::string& what);
  /// Reads the source (`read_source`).
  [[nodiscard]] Recording read() const;
};

}  // namespace sweepwatch::app
