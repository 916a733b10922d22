#include "source_options.hpp"

#include <spdlog/spdlog.h>

#include "sweepwatch/io/source.hpp"

namespace sweepwatch::app {

void SourceArgs::add_to(CLI::App& cmd, const std::string& name, const std::string& what) {
  cmd.add_option(name, path, what)->required();
  cmd.add_option("--rate", rate_hz, "frame rate in Hz, for formats without timestamps (OpenPose, COCO-17, upper-body text)")
      ->check(CLI::PositiveNumber);
  cmd.add_option("--unit", unit_m, "metres per file unit for OpenPose / COCO-17 (0.001 for millimetres)")->check(CLI::PositiveNumber);
  cmd.add_option("--bvh-scale", bvh_scale, "metres per BVH unit (default: CMU 0.056444, bvh11 1.0)")->check(CLI::PositiveNumber);
  auto* keep = cmd.add_flag("--bvh-keep-first", bvh_keep_first, "keep the first BVH frame (default for bvh11)");
  cmd.add_flag("--bvh-drop-first", bvh_drop_first, "drop the first BVH frame, an added T-pose (default for CMU)")->excludes(keep);
}

Recording SourceArgs::read() const {
  SourceOptions o;
  o.rate_hz = rate_hz;
  o.unit_m = unit_m;
  o.bvh_scale = bvh_scale;
  if (bvh_keep_first) o.bvh_drop_first_frame = false;
  if (bvh_drop_first) o.bvh_drop_first_frame = true;
  Recording r = read_source(path, o);
  spdlog::info("read {} frames from {} ({})", r.frames.size(), r.source, r.format);
  return r;
}

}  // namespace sweepwatch::app
