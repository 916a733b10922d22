#include "sweepwatch/prediction/uncertainty_margin.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace sweepwatch {

PartMargins uncertainty_margins(const SkeletonFrame& present, const SkeletonFrame& to, const PoseEstimate& predicted,
                                const PredictionSettings& s) noexcept {
  const double reach = s.max_speed_mps * s.shift_s;
  const auto margin = [&](Joint j) {
    const double spread = predicted.pose[j].observed() ? s.uncertainty_sigmas * std::sqrt(std::max(0.0, predicted.position_variance[index(j)]))
                                                       : std::numeric_limits<double>::infinity();
    const double moved = (to[j].position - present[j].position).norm();
    const double within_reach = std::isfinite(moved) ? std::max(0.0, reach - moved) : 0.0;
    return std::min({spread, s.max_uncertainty_margin_m, within_reach});
  };
  const auto largest = [&](std::initializer_list<Joint> joints) {
    double m = 0.0;
    for (Joint j : joints) m = std::max(m, margin(j));
    return m;
  };
  PartMargins out;
  out.r_arm = largest({Joint::RShoulder, Joint::RElbow});
  out.l_arm = largest({Joint::LShoulder, Joint::LElbow});
  out.r_hand = largest({Joint::RWrist});
  out.l_hand = largest({Joint::LWrist});
  out.r_leg = largest({Joint::RHip, Joint::RKnee});
  out.l_leg = largest({Joint::LHip, Joint::LKnee});
  out.r_foot = largest({Joint::RAnkle});
  out.l_foot = largest({Joint::LAnkle});
  out.torso = largest({Joint::Neck, Joint::RHip, Joint::LHip});
  out.head = largest({Joint::Nose, Joint::REye, Joint::LEye, Joint::REar, Joint::LEar});
  return out;
}

double largest_covered_sigma(const PredictionSettings& s) noexcept {
  if (!(s.max_uncertainty_margin_m > 0.0) || !(s.uncertainty_sigmas > 0.0)) return std::numeric_limits<double>::infinity();
  return s.max_uncertainty_margin_m / s.uncertainty_sigmas;
}

BodyDimensions grown_dimensions(const BodyDimensions& base, const PartMargins& m) noexcept {
  BodyDimensions d = base;
  d.torso_half_depth_m += m.torso;
  d.neck_right_torso.y() -= m.torso;  // torso frame: y to the person's left
  d.neck_left_torso.y() += m.torso;
  d.head_half_depth_m += m.head;
  d.head_right_head += Eigen::Vector3d(-m.head, m.head, 0.0);  // head frame: x right to left, y up
  d.head_left_head += Eigen::Vector3d(m.head, m.head, 0.0);
  return d;
}

JointWidening limb_widening(const PartMargins& m) noexcept {
  JointWidening w{};
  w[index(Joint::RShoulder)] = w[index(Joint::RElbow)] = m.r_arm;
  w[index(Joint::LShoulder)] = w[index(Joint::LElbow)] = m.l_arm;
  w[index(Joint::RWrist)] = m.r_hand;
  w[index(Joint::LWrist)] = m.l_hand;
  w[index(Joint::RHip)] = w[index(Joint::RKnee)] = m.r_leg;
  w[index(Joint::LHip)] = w[index(Joint::LKnee)] = m.l_leg;
  w[index(Joint::RAnkle)] = m.r_foot;
  w[index(Joint::LAnkle)] = m.l_foot;
  return w;
}

}  // namespace sweepwatch
