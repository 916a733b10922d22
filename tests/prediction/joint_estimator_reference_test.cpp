#include <algorithm>
#include <array>
#include <cmath>
#include <random>
#include <string>
#include <utility>
#include <vector>

#include <Eigen/Dense>
#include <gtest/gtest.h>

#include "sweepwatch/prediction/joint_estimator.hpp"
#include "sweepwatch/sim/tracker_simulator.hpp"
#include "sanitized_scale.hpp"
#include "test_support.hpp"
#include "sequenced_draws.hpp"
#include "arrival_order.hpp"

// The joint estimator against an independent formulation of the same filter: per joint, the
// textbook Kalman filter over the full state of the three axes together (6 numbers for constant
// velocity, 9 for constant acceleration) with full matrices — F = F₁(τ) ⊗ I₃, Q = Q₁(τ) ⊗ I₃,
// H = [I₃ 0], R = r I₃, S = H P Hᵀ + R inverted, K = P Hᵀ S⁻¹, the Joseph form, the gate
// νᵀ S⁻¹ ν — assuming nothing about the axes sharing one covariance or the model's order. The
// start, gate, restart, coasting and manoeuvre rules are DESIGN.md 6.9's, written again here. It is
// fed every frame that has arrived so far sorted by capture time (the estimator's out-of-sequence
// update equals that, bit for bit: FramesInOrderOfArrivalGiveTheEstimateOfFramesInTimeOrder), and
// both must give the same estimate and prediction within 1e-9 relative.
namespace sweepwatch {
namespace {

using Eigen::MatrixXd;
using Eigen::Vector3d;
using Eigen::VectorXd;

double sq(double v) { return v * v; }

// One axis's transition and process noise (Bar-Shalom, Li, Kirubarajan 2001, §6.2.2, §6.2.3).
MatrixXd axis_transition(int n, double tau) {
  MatrixXd F = MatrixXd::Identity(n, n);
  F(0, 1) = tau;
  if (n == 3) {
    F(0, 2) = tau * tau / 2.0;
    F(1, 2) = tau;
  }
  return F;
}

MatrixXd axis_noise(int n, double q, double tau) {
  const double t = std::abs(tau);
  MatrixXd Q(n, n);
  if (n == 2) {
    Q << std::pow(t, 3) / 3.0, t * t / 2.0, t * t / 2.0, t;
  } else {
    Q << std::pow(t, 5) / 20.0, std::pow(t, 4) / 8.0, std::pow(t, 3) / 6.0,  //
        std::pow(t, 4) / 8.0, std::pow(t, 3) / 3.0, t * t / 2.0,              //
        std::pow(t, 3) / 6.0, t * t / 2.0, t;
  }
  return q * Q;
}

// A ⊗ I₃: the state is [p_x p_y p_z v_x v_y v_z (a_x a_y a_z)].
MatrixXd for_three_axes(const MatrixXd& A) {
  MatrixXd K = MatrixXd::Zero(3 * A.rows(), 3 * A.cols());
  for (Eigen::Index i = 0; i < A.rows(); ++i)
    for (Eigen::Index j = 0; j < A.cols(); ++j) K.block(3 * i, 3 * j, 3, 3) = A(i, j) * Eigen::Matrix3d::Identity();
  return K;
}

struct Gaussian {
  VectorXd x;
  MatrixXd P;
};

// One joint's tracking and prediction filters in full matrices.
class FullMatrixJoint {
 public:
  FullMatrixJoint(const EstimatorSettings& s, Joint j)
      : s_(s), n_(s.model == MotionModel::ConstantAcceleration ? 3 : 2), q_(s.process_noise.of(j)), q_slow_(s.prediction_process_noise.of(j)) {}

  void measure(const Vector3d& z, double r, double t) {
    if (track_ == Track::Empty) return start(z, r, t);
    if (track_ == Track::Tentative) return confirm(z, r, t);
    const Gaussian predicted = predict(fast_, q_, t - time_);
    if (lost(predicted, t)) return start(z, r, t);
    if (nis(predicted, z, r) > s_.gate_chi2) {
      if (++rejected_in_a_row_ >= s_.restart_after_rejections) start(z, r, t);
      return;
    }
    fast_ = update(predicted, z, r);
    const Gaussian slow = predict(slow_, q_slow_, t - time_);
    slow_nis_ = s_.manoeuvre_memory * slow_nis_ + (1.0 - s_.manoeuvre_memory) * nis(slow, z, r);
    slow_ = update(slow, z, r);
    time_ = t;
    if (slow_nis_ > s_.manoeuvre_nis) {
      slow_ = fast_;
      slow_nis_ = 3.0;
    }
    rejected_in_a_row_ = 0;
  }

  // The tracking filter at t, or nothing when the joint is missing there.
  [[nodiscard]] bool at(double t, Gaussian& out) const {
    if (track_ != Track::Running) return false;
    out = predict(fast_, q_, t - time_);
    return !lost(out, t);
  }
  // The prediction filter at t and its position variance `shift` later.
  [[nodiscard]] Gaussian slow_at(double t) const { return predict(slow_, q_slow_, t - time_); }
  [[nodiscard]] double slow_variance_after(const Gaussian& slow, double shift) const { return predict(slow, q_slow_, shift).P(0, 0); }

 private:
  enum class Track { Empty, Tentative, Running };

  [[nodiscard]] Gaussian predict(const Gaussian& g, double q, double tau) const {
    const MatrixXd F = for_three_axes(axis_transition(n_, tau));
    return {F * g.x, F * g.P * F.transpose() + for_three_axes(axis_noise(n_, q, tau))};
  }
  [[nodiscard]] MatrixXd H() const { return MatrixXd::Identity(3, 3 * n_); }
  [[nodiscard]] double nis(const Gaussian& g, const Vector3d& z, double r) const {
    const MatrixXd S = H() * g.P * H().transpose() + r * MatrixXd::Identity(3, 3);
    const VectorXd nu = z - H() * g.x;
    return nu.dot(S.inverse() * nu);
  }
  [[nodiscard]] Gaussian update(const Gaussian& g, const Vector3d& z, double r) const {
    const MatrixXd R = r * MatrixXd::Identity(3, 3);
    const MatrixXd S = H() * g.P * H().transpose() + R;
    const MatrixXd K = g.P * H().transpose() * S.inverse();
    const MatrixXd A = MatrixXd::Identity(3 * n_, 3 * n_) - K * H();
    return {g.x + K * (z - H() * g.x), A * g.P * A.transpose() + K * R * K.transpose()};
  }
  [[nodiscard]] bool lost(const Gaussian& g, double t) const {
    return !(g.P(0, 0) <= sq(s_.missing_sigma_m)) || t - time_ > s_.max_coast_s;
  }
  void start(const Vector3d& z, double r, double t) {
    track_ = Track::Tentative;
    time_ = t;
    z0_ = z;
    r0_ = r;
    rejected_in_a_row_ = 0;
  }
  // Two-point differencing initialization (Bar-Shalom, Li, Kirubarajan 2001).
  void confirm(const Vector3d& z, double r, double t) {
    const double dt = t - time_;
    if (dt > s_.max_lag_s || (z - z0_).squaredNorm() / (r0_ + r + sq(s_.initial_velocity_sigma_mps * dt)) > s_.gate_chi2)
      return start(z, r, t);
    const int m = 3 * n_;
    fast_ = {VectorXd::Zero(m), MatrixXd::Zero(m, m)};
    const Eigen::Matrix3d I = Eigen::Matrix3d::Identity();
    const double v0 = sq(s_.initial_velocity_sigma_mps);
    if (dt * dt * v0 < r0_ + r) {
      const double p = 1.0 / (1.0 / r0_ + 1.0 / r);
      fast_.x.head<3>() = p * (z0_ / r0_ + z / r);
      fast_.P.block(0, 0, 3, 3) = p * I;
      fast_.P.block(3, 3, 3, 3) = v0 * I;
    } else {
      fast_.x.head<3>() = z;
      fast_.x.segment<3>(3) = (z - z0_) / dt;
      fast_.P.block(0, 0, 3, 3) = r * I;
      fast_.P.block(0, 3, 3, 3) = fast_.P.block(3, 0, 3, 3) = (r / dt) * I;
      fast_.P.block(3, 3, 3, 3) = ((r0_ + r) / (dt * dt)) * I;
    }
    if (n_ == 3) fast_.P.block(6, 6, 3, 3) = sq(s_.initial_acceleration_sigma_mps2) * I;
    time_ = t;
    slow_ = fast_;
    slow_nis_ = 3.0;
    track_ = Track::Running;
    rejected_in_a_row_ = 0;
  }

  const EstimatorSettings& s_;
  int n_;
  double q_;
  double q_slow_;
  Track track_ = Track::Empty;
  double time_ = 0.0;
  Vector3d z0_ = Vector3d::Zero();
  double r0_ = 0.0;
  Gaussian fast_;
  Gaussian slow_;
  double slow_nis_ = 3.0;
  int rejected_in_a_row_ = 0;
};

// Every joint's full-matrix filters, fed frames in the order given.
class FullMatrixEstimator {
 public:
  explicit FullMatrixEstimator(const EstimatorSettings& s) : s_(s) {
    for (Joint j : kAllJoints) joints_.emplace_back(s_, j);
  }
  FullMatrixEstimator(const FullMatrixEstimator&) = delete;  // the joints refer to s_
  FullMatrixEstimator& operator=(const FullMatrixEstimator&) = delete;
  void update(const SkeletonFrame& f) {
    for (Joint j : kAllJoints) {
      const JointState& m = f[j];
      if (!m.observed() || !m.position.allFinite() || !std::isfinite(m.confidence)) continue;
      const double sigma = s_.cameras[f.camera_id].sigma_m.of(j);
      joints_[index(j)].measure(m.position, sq(sigma) / std::max(static_cast<double>(m.confidence), s_.min_confidence), f.timestamp);
    }
  }
  [[nodiscard]] const FullMatrixJoint& operator[](Joint j) const { return joints_[index(j)]; }

 private:
  EstimatorSettings s_;
  std::vector<FullMatrixJoint> joints_;
};

// |a − b| within 1e-9 of |b|, or of `unit` where |b| is smaller (a velocity near zero).
void expect_close(const Vector3d& a, const Vector3d& b, double unit, const std::string& what) {
  EXPECT_LE((a - b).norm(), 1e-9 * std::max(b.norm(), unit)) << what << ": " << a.transpose() << " against " << b.transpose();
}
void expect_close(double a, double b, const std::string& what) {
  EXPECT_LE(std::abs(a - b), 1e-9 * std::abs(b)) << what << ": " << a << " against " << b;
}

Vector3d displacement(const Gaussian& g, int n, double s) {
  Vector3d d = g.x.segment<3>(3) * s;
  if (n == 3) d += g.x.segment<3>(6) * (0.5 * s * s);
  return d;
}

// estimate(t) and predict(t, ·) at two shifts against the full-matrix filters. The prediction
// rule (DESIGN.md 6.9, "Prediction": the body's mean motion, the limbs relative to it for at most
// the limb horizon, capped) is written again here on the reference's states.
void expect_same(const JointEstimator& est, const FullMatrixEstimator& ref, const EstimatorSettings& s, double t, const std::string& where) {
  const int n = s.model == MotionModel::ConstantAcceleration ? 3 : 2;
  PoseEstimate e;
  est.estimate(t, e);
  std::array<bool, kJointCount> running{};
  for (Joint j : kAllJoints) {
    const std::string what = where + ", t " + std::to_string(t) + ", " + std::string(joint_name(j));
    Gaussian g;
    running[index(j)] = ref[j].at(t, g);
    ASSERT_EQ(e.pose[j].missing(), !running[index(j)]) << what;
    if (!running[index(j)]) continue;
    expect_close(e.pose[j].position, g.x.head<3>(), 1.0, what + " position");
    expect_close(e.velocity[index(j)], g.x.segment<3>(3), 1.0, what + " velocity");
    expect_close(e.position_variance[index(j)], g.P(0, 0), what + " variance");
  }
  for (double shift : {0.5, 0.12}) {
    PredictionSettings p;
    p.shift_s = shift;
    est.predict(t, p, e);
    const double limb_time = std::min(shift, p.limb_horizon_s);
    const auto capped = [&](const Vector3d& d) { return d.norm() > p.max_speed_mps * shift ? Vector3d(d * (p.max_speed_mps * shift / d.norm())) : d; };
    Vector3d body = Vector3d::Zero();
    Vector3d body_limb = Vector3d::Zero();
    int trunk = 0;
    for (Joint j : {Joint::Neck, Joint::RHip, Joint::LHip}) {
      if (!running[index(j)]) continue;
      body += displacement(ref[j].slow_at(t), n, shift);
      body_limb += displacement(ref[j].slow_at(t), n, limb_time);
      ++trunk;
    }
    if (trunk > 0) {
      body /= trunk;
      body_limb /= trunk;
    }
    for (Joint j : kAllJoints) {
      const std::string what = where + ", t " + std::to_string(t) + ", shift " + std::to_string(shift) + ", " + std::string(joint_name(j));
      ASSERT_EQ(e.pose[j].missing(), !running[index(j)]) << what;
      if (!running[index(j)]) continue;
      const Gaussian slow = ref[j].slow_at(t);
      const bool is_trunk = j == Joint::Neck || j == Joint::RHip || j == Joint::LHip;
      const Vector3d d = is_trunk ? capped(body) : capped(body + displacement(slow, n, limb_time) - body_limb);
      expect_close(e.pose[j].position, Vector3d(slow.x.head<3>() + d), 1.0, what + " predicted position");
      expect_close(e.velocity[index(j)], slow.x.segment<3>(3), 1.0, what + " prediction filter's velocity");
      expect_close(e.position_variance[index(j)], ref[j].slow_variance_after(slow, shift), what + " predicted variance");
    }
  }
}

// Feeds `in` (in order of arrival) to the estimator and, every `every` arrivals, compares it with
// the full-matrix filters fed the frames so far in time order, at the newest capture time and
// 0.1 s later (coasting). Returns how many frames came after a newer one.
std::size_t compare_along(const std::vector<CameraDelivery>& in, const EstimatorSettings& s, std::size_t every, const std::string& name) {
  JointEstimator est(s);
  double newest = -1e9;
  std::size_t late = 0;
  for (std::size_t k = 0; k < in.size(); ++k) {
    late += in[k].frame.timestamp < newest ? 1U : 0U;
    newest = std::max(newest, in[k].frame.timestamp);
    const FrameUpdate u = est.update(in[k].frame);
    EXPECT_EQ(u.status, EstimatorStatus::Ok);
    EXPECT_EQ(u.rejected, 0) << "the sequences stay within max_lag_s: nothing is too old";
    if (k % every != every - 1 && k + 1 != in.size()) continue;
    FullMatrixEstimator ref(s);
    test::feed_in_time_order(in, k + 1, ref);
    for (double t : {newest, newest + 0.1}) expect_same(est, ref, s, t, name + " after arrival " + std::to_string(k));
    if (::testing::Test::HasFailure()) return late;
  }
  return late;
}

std::uint64_t total(const JointEstimator& est, std::uint64_t CameraCounts::*field) {
  std::uint64_t n = 0;
  for (std::uint32_t c = 0; c < est.camera_count(); ++c) n += est.counts(c).*field;
  return n;
}

// Random motion seen by random cameras: per joint a drift plus a sway, 2–3 cameras of random
// noise, rate, phase and latency (up to 0.15 s: late frames), random confidence, dropouts, wild
// points, a span where no camera sees a joint (coasting past max_coast_s, missing, restarted) and a
// joint that jumps (gated three times, restarted).
std::vector<CameraDelivery> random_deliveries(std::mt19937& rng, EstimatorSettings& s) {
  std::uniform_real_distribution<double> u(0.0, 1.0);
  const auto in = [&](double lo, double hi) { return lo + (hi - lo) * u(rng); };
  struct Motion {
    Vector3d p0, v, amplitude, omega, phase;
  };
  std::array<Motion, kJointCount> motion;
  for (Motion& m : motion) {
    // Each component a named draw, in order (sequenced_draws.hpp says why).
    const double p0x = in(-1, 1), p0y = in(-1, 1), p0z = in(0, 2);
    m.p0 = Vector3d(p0x, p0y, p0z);
    const double vx = in(-0.8, 0.8), vy = in(-0.8, 0.8), vz = in(-0.1, 0.1);
    m.v = Vector3d(vx, vy, vz);
    const double ax = in(0, 0.3), ay = in(0, 0.3), az = in(0, 0.2);
    m.amplitude = Vector3d(ax, ay, az);
    const double wx = in(1, 8), wy = in(1, 8), wz = in(1, 8);
    m.omega = Vector3d(wx, wy, wz);
    const double phx = in(0, 6.3), phy = in(0, 6.3), phz = in(0, 6.3);
    m.phase = Vector3d(phx, phy, phz);
  }
  const double duration = 4.0;
  const auto hidden_joint = static_cast<std::size_t>(rng() % kJointCount);
  const double hidden_from = in(1.0, 2.5);
  const double hidden_to = hidden_from + in(0.1, 0.6);
  const auto jumping_joint = static_cast<std::size_t>(rng() % kJointCount);
  const double jump_at = in(1.0, 3.0);
  const auto truth = [&](std::size_t j, double t) {
    const Motion& m = motion[j];
    Vector3d p = m.p0 + m.v * t;
    for (int a = 0; a < 3; ++a) p[a] += m.amplitude[a] * std::sin(m.omega[a] * t + m.phase[a]);
    if (j == jumping_joint && t >= jump_at) p.x() += 0.8;
    return p;
  };
  const auto cameras = static_cast<std::uint32_t>(2 + rng() % 2);
  s.cameras.clear();
  std::vector<CameraDelivery> out;
  for (std::uint32_t c = 0; c < cameras; ++c) {
    const double scale = in(0.5, 2.0);
    s.cameras.push_back(CameraNoise{{0.008 * scale, 0.012 * scale, 0.020 * scale}});
    const double period = 1.0 / in(20.0, 60.0);
    const double latency = c == 0 ? 0.0 : in(0.0, 0.15);
    for (double t = in(0.0, period); t < duration; t += period) {
      CameraDelivery d;
      d.frame.timestamp = t;
      d.frame.camera_id = c;
      d.arrival_s = t + latency + in(0.0, 0.004);
      for (std::size_t j = 0; j < kJointCount; ++j) {
        if (u(rng) < 0.1 || (j == hidden_joint && t >= hidden_from && t < hidden_to)) continue;
        std::normal_distribution<double> noise(0.0, s.cameras[c].sigma_m.of(kAllJoints[j]));
        Vector3d p = truth(j, t) + test::draw3(noise, rng);
        if (u(rng) < 0.03) {  // a wild point
          const double wild_x = in(-1, 1), wild_y = in(-1, 1), wild_z = in(-1, 1);
          const double wild_distance = in(0.3, 1.0);
          p += Vector3d(wild_x, wild_y, wild_z).normalized() * wild_distance;
        }
        d.frame.observe(kAllJoints[j], p, static_cast<float>(in(0.1, 1.0)));
      }
      out.push_back(d);
    }
  }
  std::stable_sort(out.begin(), out.end(), [](const CameraDelivery& a, const CameraDelivery& b) { return a.arrival_s < b.arrival_s; });
  return out;
}

TEST(JointEstimatorReference, RandomSequencesGiveTheFullMatrixFiltersEstimate) {
  std::mt19937 rng(13);
  std::size_t late = 0;
  std::size_t frames = 0;
  std::uint64_t gated = 0;
  std::uint64_t started = 0;
  const int runs = test::scaled(3, 1);  // per motion model
  for (MotionModel model : {MotionModel::ConstantVelocity, MotionModel::ConstantAcceleration}) {
    for (int run = 0; run < runs; ++run) {
      EstimatorSettings s;
      s.model = model;
      const std::vector<CameraDelivery> in = random_deliveries(rng, s);
      const std::string name = std::string(model == MotionModel::ConstantVelocity ? "constant velocity" : "constant acceleration") +
                               ", run " + std::to_string(run);
      late += compare_along(in, s, 23, name);
      frames += in.size();
      ASSERT_FALSE(HasFailure()) << name;
      JointEstimator est(s);
      for (const CameraDelivery& d : in) static_cast<void>(est.update(d.frame));
      gated += total(est, &CameraCounts::gated);
      started += total(est, &CameraCounts::started);
    }
  }
  // The cases are there: late frames, wild points gated, joints (re)started after coasting or jumps.
  EXPECT_GT(late, frames / 10);
  EXPECT_GT(gated, 100U * static_cast<unsigned>(runs) / 3U);
  EXPECT_GT(started, 2U * 2U * kJointCount * static_cast<unsigned>(runs));
}

// |a − b| ≤ 1e-9 max(|b|, unit): relative, with a floor for values near zero.
void expect_near_relative(double a, double b, double unit, const std::string& what) {
  EXPECT_LE(std::abs(a - b), 1e-9 * std::max(std::abs(b), unit)) << what << ": " << a << " against " << b;
}

TEST(JointEstimatorReference, TheImmOfFramesInOrderOfArrivalIsTheImmOfFramesInTimeOrder) {
  // The IMM (DESIGN.md 6.9) has no full-matrix oracle above; its out-of-sequence update is checked
  // against itself in time order: random motion seen by 2–3 cameras, some late by up to 0.15 s
  // (random_deliveries), fed in order of arrival; every 23 arrivals a second estimator is fed
  // every frame so far sorted by capture time (equal times in order of arrival), from scratch.
  // Each joint's two models and mode probabilities (modes()) and the prediction at the newest
  // capture time and 0.1 s later must agree within 1e-9 relative.
  std::mt19937 rng(14);
  std::size_t late = 0, frames = 0, comparisons = 0, undecided = 0;
  const int runs = test::scaled(3, 1);
  for (int run = 0; run < runs; ++run) {
    EstimatorSettings s;
    s.model = MotionModel::InteractingMultipleModel;
    const std::vector<CameraDelivery> in = random_deliveries(rng, s);
    frames += in.size();
    JointEstimator arriving(s);
    double newest = -1e9;
    PredictionSettings p;
    p.shift_s = 0.25;
    PoseEstimate a, b;
    for (std::size_t k = 0; k < in.size(); ++k) {
      late += in[k].frame.timestamp < newest ? 1U : 0U;
      newest = std::max(newest, in[k].frame.timestamp);
      static_cast<void>(arriving.update(in[k].frame));
      if (k % 23 != 22 && k + 1 != in.size()) continue;
      JointEstimator in_time_order(s);
      test::feed_in_time_order(in, k + 1, in_time_order);
      ++comparisons;
      const std::string where = "run " + std::to_string(run) + ", after arrival " + std::to_string(k);
      for (Joint j : kAllJoints) {
        const std::string what = where + ", " + std::string(joint_name(j));
        for (std::size_t axis = 0; axis < 3; ++axis) {
          const JointEstimator::AxisModes& x = arriving.modes(j)[axis];
          const JointEstimator::AxisModes& y = in_time_order.modes(j)[axis];
          expect_near_relative(x.still_probability, y.still_probability, 1.0, what + " mode probability");
          undecided += y.still_probability > 0.01 && y.still_probability < 0.99 ? 1U : 0U;
          for (int i = 0; i < 2; ++i) {
            expect_near_relative(x.moving_x(i), y.moving_x(i), 1.0, what + " moving model's state");
            for (int c = 0; c < 2; ++c) expect_near_relative(x.moving_P(i, c), y.moving_P(i, c), 1e-12, what + " moving model's covariance");
          }
          expect_near_relative(x.still_x, y.still_x, 1.0, what + " still model's position");
          expect_near_relative(x.still_P, y.still_P, 1e-12, what + " still model's variance");
        }
      }
      for (double t : {newest, newest + 0.1}) {
        arriving.predict(t, p, a);
        in_time_order.predict(t, p, b);
        for (Joint j : kAllJoints) {
          const std::string what = where + ", t " + std::to_string(t) + ", " + std::string(joint_name(j));
          ASSERT_EQ(a.pose[j].missing(), b.pose[j].missing()) << what;
          if (b.pose[j].missing()) continue;
          expect_close(a.pose[j].position, b.pose[j].position, 1.0, what + " predicted position");
          expect_close(a.velocity[index(j)], b.velocity[index(j)], 1.0, what + " predicted velocity");
          expect_near_relative(a.position_variance[index(j)], b.position_variance[index(j)], 1e-12, what + " predicted variance");
        }
      }
      ASSERT_FALSE(HasFailure()) << where;
    }
  }
  // The cases are there: late frames, and joints whose modes are mixed (neither model certain).
  EXPECT_GT(late, frames / 20);  // one run alone (the sanitized part) had 15 of 230
  EXPECT_GT(comparisons, 10U * static_cast<unsigned>(runs));
  EXPECT_GT(undecided, 0U);
}

TEST(JointEstimatorReference, TheRecordedWalkSeenByThreeCamerasGivesTheFullMatrixFiltersEstimate) {
  // The CMU walk through the tracker simulator: its noise, dropouts, occlusion behind the person and
  // wild points at occlusion edges; cameras 1 and 2 late by 60 and 120 ms.
  std::vector<TrackerModel> cams(3);
  for (std::uint32_t c = 0; c < 3; ++c) {
    cams[c].camera_id = c;
    cams[c].seed = 40 + c;
  }
  cams[1].camera_position = Vector3d(-2.2, 1.5, 2.2);
  cams[1].latency_s = 0.060;
  cams[1].start_offset_s = 0.011;
  cams[2].camera_position = Vector3d(0.0, -2.5, 1.8);
  cams[2].latency_s = 0.120;
  cams[2].start_offset_s = 0.023;
  cams[2].noise_limb_m *= 2.0;
  const std::vector<CameraDelivery> in = simulate_cameras(test::cmu_walk(), ur5(), {}, cams);
  EstimatorSettings s;
  s.cameras.clear();
  for (const TrackerModel& m : cams) s.cameras.push_back(CameraNoise{{m.noise_torso_m, m.noise_limb_m, m.noise_extremity_m}});
  const std::size_t late = compare_along(in, s, 31, "walk");
  EXPECT_GT(late, in.size() / 3);
}

}  // namespace
}  // namespace sweepwatch
