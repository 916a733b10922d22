#include <algorithm>
#include <memory>
#include <string>
#include <vector>

#include <urdf_parser/urdf_parser.h>

#include "core/text_reader.hpp"
#include "sweepwatch/core/input_error.hpp"
#include "sweepwatch/robot/robot_model.hpp"

namespace sweepwatch {
namespace {

Eigen::Isometry3d to_isometry(const urdf::Pose& p) {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear() = Eigen::Quaterniond(p.rotation.w, p.rotation.x, p.rotation.y, p.rotation.z).normalized().toRotationMatrix();
  T.translation() = Eigen::Vector3d(p.position.x, p.position.y, p.position.z);
  return T;
}

// Radius of the first collision cylinder or sphere of a link, or 0.
double collision_radius(const urdf::Link& link) {
  for (const auto& c : link.collision_array) {
    if (!c || !c->geometry) continue;
    if (c->geometry->type == urdf::Geometry::CYLINDER) return std::static_pointer_cast<urdf::Cylinder>(c->geometry)->radius;
    if (c->geometry->type == urdf::Geometry::SPHERE) return std::static_pointer_cast<urdf::Sphere>(c->geometry)->radius;
  }
  return 0.0;
}

}  // namespace

RobotModel load_urdf_robot(const std::filesystem::path& path, const std::string& base_link, const std::string& tip_link,
                           double default_radius_m) {
  const std::string file = path.string();
  if (!std::filesystem::exists(path)) throw InputError(file, 0, "", "cannot open");
  // urdfdom 3.0 (Debian 12) passes some attribute texts to printf as the format of its error
  // messages: a '%n' in a malformed `xyz` crashes it (fuzz_urdf, fuzz/regressions/urdf/). No URDF
  // value needs a '%', so a file with one is refused before urdfdom reads it.
  std::string text;
  detail::LineReader lines(path, detail::LineReader::Blank::Keep, detail::LineReader::LastLine::Accept);
  while (lines.next()) {
    if (lines.text().find('%') != std::string_view::npos)
      throw InputError(file, lines.number(), "", "a '%' (urdfdom would read it as a printf format): not accepted in a URDF file");
    text.append(lines.text()).push_back('\n');
  }
  const urdf::ModelInterfaceSharedPtr model = urdf::parseURDF(text);
  if (!model) throw InputError(file, 0, "", "not a valid URDF (the parser's message is above)");
  if (!model->getLink(base_link)) throw InputError(file, 0, "link " + base_link, "no such link (base)");
  urdf::LinkConstSharedPtr link = model->getLink(tip_link);
  if (!link) throw InputError(file, 0, "link " + tip_link, "no such link (tip)");

  // Walk from the tip to the base, collecting the joints in between.
  // urdfdom accepts a loop of links beside the root (each with a parent joint): a walk longer than
  // the file's joints went round it (found by fuzz/fuzz_urdf; ROBUSTNESS.md).
  std::vector<urdf::JointConstSharedPtr> chain;
  while (link->name != base_link) {
    const urdf::JointConstSharedPtr j = link->parent_joint;
    if (!j) throw InputError(file, 0, "link " + tip_link, "is not below link " + base_link);
    if (chain.size() == model->joints_.size())
      throw InputError(file, 0, "joint " + j->name, "the links above link " + tip_link + " form a loop");
    chain.push_back(j);
    link = model->getLink(j->parent_link_name);
  }
  std::reverse(chain.begin(), chain.end());

  RobotModel m;
  m.name = model->getName().empty() ? path.stem().string() : model->getName();
  Eigen::Isometry3d pending = Eigen::Isometry3d::Identity();  // fixed transforms since the last revolute joint
  std::size_t n = 0;
  std::array<double, kRobotDof> radius{};
  for (const auto& j : chain) {
    const Eigen::Isometry3d origin = pending * to_isometry(j->parent_to_joint_origin_transform);
    if (j->type == urdf::Joint::FIXED) {
      pending = origin;
    } else if (j->type == urdf::Joint::REVOLUTE || j->type == urdf::Joint::CONTINUOUS) {
      if (n == kRobotDof) throw InputError(file, 0, "joint " + j->name, "more than six revolute joints between base and tip");
      ChainJoint& cj = m.joints[n];
      cj.name = j->name;
      cj.origin = origin;
      cj.axis = Eigen::Vector3d(j->axis.x, j->axis.y, j->axis.z);
      if (cj.axis.norm() < 1e-9) throw InputError(file, 0, "joint " + j->name + ".axis", "zero axis");
      cj.axis.normalize();
      if (j->type == urdf::Joint::REVOLUTE) {
        if (!j->limits) throw InputError(file, 0, "joint " + j->name + ".limit", "revolute joint without limits");
        cj.lower_rad = j->limits->lower;
        cj.upper_rad = j->limits->upper;
      }
      if (n > 0) m.link_paths[n - 1] = {Eigen::Vector3d::Zero(), origin.translation()};
      pending = Eigen::Isometry3d::Identity();
      ++n;
    } else {
      throw InputError(file, 0, "joint " + j->name, "only revolute, continuous and fixed joints are supported");
    }
    if (n > 0 && radius[n - 1] == 0.0) radius[n - 1] = collision_radius(*model->getLink(j->child_link_name));
  }
  if (n != kRobotDof)
    throw InputError(file, 0, "", std::to_string(n) + " revolute joints between " + base_link + " and " + tip_link + ", expected 6");
  m.tip = pending;
  m.link_paths[kRobotDof - 1] = {Eigen::Vector3d::Zero(), pending.translation()};
  for (std::size_t i = 0; i < kRobotDof; ++i) {
    m.link_radius_m[i] = radius[i] > 0.0 ? radius[i] : default_radius_m;
    auto& path_i = m.link_paths[i];
    if (path_i.size() == 2 && path_i[1].norm() < 1e-12) path_i.pop_back();
  }
  return m;
}

}  // namespace sweepwatch
