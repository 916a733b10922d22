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
  out.arm = largest({Joint::RShoulder, Joint::LShoulder, Joint::RElbow, Joint::LElbow});
  out.hand = largest({Joint::RWrist, Joint::LWrist});
  out.leg = largest({Joint::RHip, Joint::LHip, Joint::RKnee, Joint::LKnee});
  out.foot = largest({Joint::RAnkle, Joint::LAnkle});
  out.torso = largest({Joint::Neck, Joint::RHip, Joint::LHip});
  out.head = largest({Joint::Nose, Joint::REye, Joint::LEye, Joint::REar, Joint::LEar});
  return out;
}

BodyDimensions grown_dimensions(const BodyDimensions& base, const PartMargins& m) noexcept {
  BodyDimensions d = base;
  d.arm_half_width_m += m.arm;
  d.hand_half_width_m += m.hand;
  d.hand_length_m += m.hand;
  d.leg_half_width_m += m.leg;
  d.foot_half_width_m += m.foot;
  d.torso_half_depth_m += m.torso;
  d.neck_right_torso.y() -= m.torso;  // torso frame: y to the person's left
  d.neck_left_torso.y() += m.torso;
  d.head_half_depth_m += m.head;
  d.head_right_head += Eigen::Vector3d(-m.head, m.head, 0.0);  // head frame: x right to left, y up
  d.head_left_head += Eigen::Vector3d(m.head, m.head, 0.0);
  return d;
}

}  // namespace sweepwatch
