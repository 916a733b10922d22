#include "sweepwatch/prediction/constant_velocity_predictor.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace sweepwatch {
namespace {

constexpr bool is_trunk(Joint j) noexcept { return j == Joint::Neck || j == Joint::RHip || j == Joint::LHip; }

}  // namespace

ConstantVelocityPredictor::ConstantVelocityPredictor(const PredictionSettings& settings) : settings_(settings) {
  if (!(settings.shift_s > 0.0) || !std::isfinite(settings.shift_s)) throw std::invalid_argument("prediction shift must be > 0 s");
  if (!(settings.max_speed_mps > 0.0) || !std::isfinite(settings.max_speed_mps))
    throw std::invalid_argument("maximum prediction speed must be > 0 m/s");
  if (!(settings.limb_horizon_s > 0.0) || !std::isfinite(settings.limb_horizon_s)) throw std::invalid_argument("limb horizon must be > 0 s");
  if (!(settings.velocity_time_constant_s > 0.0) || !std::isfinite(settings.velocity_time_constant_s))
    throw std::invalid_argument("velocity time constant must be > 0 s");
  reset();
}

void ConstantVelocityPredictor::reset() noexcept {
  have_previous_ = false;
  have_velocity_ = false;
  previous_time_ = 0.0;
  velocity_.fill(Eigen::Vector3d::Zero());
}

void ConstantVelocityPredictor::predict(const SkeletonFrame& now, double t, SkeletonFrame& predicted) noexcept {
  predicted = now;
  const bool can_differentiate = have_previous_ && t > previous_time_;
  const double dt = t - previous_time_;
  if (can_differentiate) {
    const double alpha = 1.0 - std::exp(-dt / settings_.velocity_time_constant_s);
    const auto smooth = [&](Joint j) {
      const Eigen::Vector3d raw = (now[j].position - previous_[j].position) / dt;
      velocity_[index(j)] = have_velocity_ ? Eigen::Vector3d(alpha * raw + (1.0 - alpha) * velocity_[index(j)]) : raw;
    };
    // The trunk is present in every accepted frame (repair requires it; the carry may have
    // filled it in): it always has a velocity of its own.
    for (Joint j : {Joint::Neck, Joint::RHip, Joint::LHip}) smooth(j);
    const Eigen::Vector3d trunk_velocity =
        (velocity_[index(Joint::Neck)] + velocity_[index(Joint::RHip)] + velocity_[index(Joint::LHip)]) / 3.0;
    for (Joint j : kAllJoints) {
      if (is_trunk(j)) continue;
      // A joint repaired in either frame, or just reappearing, jumps between its ancestor and its
      // true place: that jump is no velocity. It moves with the body until seen twice again.
      if (now[j].observed() && previous_[j].observed()) {
        smooth(j);
      } else {
        velocity_[index(j)] = trunk_velocity;
      }
    }
    have_velocity_ = true;
    const double shift = settings_.shift_s;
    const double reach = settings_.max_speed_mps * shift;
    const auto capped = [reach](Eigen::Vector3d d) {
      const double n = d.norm();
      return n > reach ? Eigen::Vector3d(d * (reach / n)) : d;
    };
    const Eigen::Vector3d body_shift = capped(trunk_velocity * shift);
    const double limb_time = std::min(shift, settings_.limb_horizon_s);
    for (Joint j : kAllJoints)
      predicted[j].position += is_trunk(j) ? body_shift : capped(body_shift + (velocity_[index(j)] - trunk_velocity) * limb_time);
  }
  previous_ = now;
  previous_time_ = t;
  have_previous_ = true;
}

}  // namespace sweepwatch
