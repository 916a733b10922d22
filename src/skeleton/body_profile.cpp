#include "sweepwatch/skeleton/body_profile.hpp"

#include <cmath>
#include <fstream>

#include "core/yaml_reader.hpp"

#include "sweepwatch/core/input_error.hpp"

namespace sweepwatch {
namespace {

constexpr int kFormatVersion = 1;

}  // namespace

BodyProfile default_adult_profile() {
  BodyProfile p;
  auto set = [&p](Segment s, double nominal) {
    p[s].nominal_m = nominal;
    p[s].tolerance_m = is_extremity(s) ? 0.15 : 0.10;
  };
  set(Segment::Neck, 0.20);
  set(Segment::RUpperArm, 0.29);
  set(Segment::LUpperArm, 0.29);
  set(Segment::RForearm, 0.25);
  set(Segment::LForearm, 0.25);
  set(Segment::RTorso, 0.46);
  set(Segment::LTorso, 0.46);
  set(Segment::RThigh, 0.42);
  set(Segment::LThigh, 0.42);
  set(Segment::RShin, 0.41);
  set(Segment::LShin, 0.41);
  return p;
}

BodyProfile load_body_profile(const std::filesystem::path& path) {
  const std::string file = path.string();
  const detail::YamlReader y(file);
  const YAML::Node root = y.load();
  if (y.number(root, "sweepwatch_body_profile", "sweepwatch_body_profile") != kFormatVersion)
    throw InputError(file, y.line(root["sweepwatch_body_profile"]), "sweepwatch_body_profile",
                     "unsupported version (this build reads version " + std::to_string(kFormatVersion) + ")");
  BodyProfile p;
  if (root["name"]) p.name = y.as<std::string>(root["name"], "name", "a string");
  const YAML::Node segments = y.section(y.require(root, "segments", "segments"), "segments");
  for (Segment s : kAllSegments) {
    const std::string key{segment_name(s)};
    const std::string base = "segments." + key;
    const YAML::Node n = y.section(y.require(segments, key, base), base);
    p[s].nominal_m = y.positive(n, "nominal", base + ".nominal");
    p[s].tolerance_m = y.positive(n, "tolerance", base + ".tolerance");
    if (n["stddev"]) p[s].stddev_m = y.number(n["stddev"], base + ".stddev");
    // An integer, not a number cast to one: 1e30 or -1 cast to size_t is undefined (found by UBSan).
    if (n["samples"]) p[s].samples = y.as<std::size_t>(n["samples"], base + ".samples", "a non-negative integer");
  }
  for (auto it = segments.begin(); it != segments.end(); ++it) {
    const auto key = y.as<std::string>(it->first, "segments", "a segment name");
    if (!segment_from_name(key)) throw InputError(file, y.line(it->first), "segments." + key, "unknown segment");
  }
  if (const YAML::Node d = y.section(root["dimensions"], "dimensions")) {
    BodyDimensions& dim = p.dimensions;
    dim.neck_right_torso = y.vec3(y.require(d, "neck_right_torso", "dimensions.neck_right_torso"), "dimensions.neck_right_torso");
    dim.neck_left_torso = y.vec3(y.require(d, "neck_left_torso", "dimensions.neck_left_torso"), "dimensions.neck_left_torso");
    dim.crotch_torso = y.vec3(y.require(d, "crotch_torso", "dimensions.crotch_torso"), "dimensions.crotch_torso");
    dim.head_right_head = y.vec3(y.require(d, "head_right_head", "dimensions.head_right_head"), "dimensions.head_right_head");
    dim.head_left_head = y.vec3(y.require(d, "head_left_head", "dimensions.head_left_head"), "dimensions.head_left_head");
    dim.arm_half_width_m = y.positive(d, "arm_half_width", "dimensions.arm_half_width");
    dim.hand_half_width_m = y.positive(d, "hand_half_width", "dimensions.hand_half_width");
    dim.hand_length_m = y.number_or(d, "hand_length", "dimensions.hand_length", dim.hand_length_m);
    if (dim.hand_length_m < 0.0) throw InputError(file, y.line(d["hand_length"]), "dimensions.hand_length", "must be >= 0");
    dim.leg_half_width_m = y.positive(d, "leg_half_width", "dimensions.leg_half_width");
    dim.foot_half_width_m = y.positive(d, "foot_half_width", "dimensions.foot_half_width");
    dim.torso_half_depth_m = y.positive(d, "torso_half_depth", "dimensions.torso_half_depth");
    dim.head_half_depth_m = y.positive(d, "head_half_depth", "dimensions.head_half_depth");
    dim.nose_ahead_of_ears_m = y.number(d, "nose_ahead_of_ears", "dimensions.nose_ahead_of_ears");
    dim.nose_above_neck_m = y.number(d, "nose_above_neck", "dimensions.nose_above_neck");
    dim.nose_ahead_of_neck_m = y.number(d, "nose_ahead_of_neck", "dimensions.nose_ahead_of_neck");
  }
  return p;
}

void save_body_profile(const BodyProfile& p, const std::filesystem::path& path) {
  YAML::Emitter out;
  out.SetDoublePrecision(6);
  out << YAML::BeginMap;
  out << YAML::Key << "sweepwatch_body_profile" << YAML::Value << kFormatVersion;
  out << YAML::Key << "name" << YAML::Value << p.name;
  out << YAML::Key << "segments" << YAML::Value << YAML::BeginMap;
  for (Segment s : kAllSegments) {
    const SegmentLimits& l = p[s];
    out << YAML::Key << std::string(segment_name(s)) << YAML::Value << YAML::Flow << YAML::BeginMap;
    out << YAML::Key << "nominal" << YAML::Value << l.nominal_m;
    out << YAML::Key << "tolerance" << YAML::Value << l.tolerance_m;
    out << YAML::Key << "stddev" << YAML::Value << l.stddev_m;
    out << YAML::Key << "samples" << YAML::Value << l.samples;
    out << YAML::EndMap;
  }
  out << YAML::EndMap;
  const BodyDimensions& d = p.dimensions;
  auto vec = [&out](const char* key, const Eigen::Vector3d& v) {
    out << YAML::Key << key << YAML::Value << YAML::Flow << YAML::BeginSeq << v.x() << v.y() << v.z() << YAML::EndSeq;
  };
  out << YAML::Key << "dimensions" << YAML::Value << YAML::BeginMap;
  vec("neck_right_torso", d.neck_right_torso);
  vec("neck_left_torso", d.neck_left_torso);
  vec("crotch_torso", d.crotch_torso);
  vec("head_right_head", d.head_right_head);
  vec("head_left_head", d.head_left_head);
  out << YAML::Key << "arm_half_width" << YAML::Value << d.arm_half_width_m;
  out << YAML::Key << "hand_half_width" << YAML::Value << d.hand_half_width_m;
  out << YAML::Key << "hand_length" << YAML::Value << d.hand_length_m;
  out << YAML::Key << "leg_half_width" << YAML::Value << d.leg_half_width_m;
  out << YAML::Key << "foot_half_width" << YAML::Value << d.foot_half_width_m;
  out << YAML::Key << "torso_half_depth" << YAML::Value << d.torso_half_depth_m;
  out << YAML::Key << "head_half_depth" << YAML::Value << d.head_half_depth_m;
  out << YAML::Key << "nose_ahead_of_ears" << YAML::Value << d.nose_ahead_of_ears_m;
  out << YAML::Key << "nose_above_neck" << YAML::Value << d.nose_above_neck_m;
  out << YAML::Key << "nose_ahead_of_neck" << YAML::Value << d.nose_ahead_of_neck_m;
  out << YAML::EndMap << YAML::EndMap;
  std::ofstream f(path);
  if (!f) throw InputError(path.string(), 0, "", "cannot open for writing");
  f << "# sweepwatch body profile: segment lengths and tolerances in metres (README.md, \"Body profile\")\n";
  f << out.c_str() << "\n";
  if (!f) throw InputError(path.string(), 0, "", "write failed");
}

}  // namespace sweepwatch
