// The joint estimator's interacting multiple model (MotionModel::InteractingMultipleModel) against
// an independent formulation: the textbook two-model IMM (Blom, Bar-Shalom, IEEE TAC 33(8), 1988;
// Bar-Shalom, Li, Kirubarajan 2001, §11.6.6) written here with general matrices — both models over
// the same state [p v] of one axis, the constant position model as F = [1 0; 0 0], Q = [q|τ| 0; 0 0]
// (its velocity held at zero), the mixing, the mode-matched Kalman filters, the mode probabilities
// from the Gaussian likelihoods N(ν; 0, S) and the combination as the paper writes them, with the
// Markov matrix Π(τ) of DESIGN.md's two-state chain. Fed random sequences of still and moving
// stretches, both must agree within 1e-9 relative after every measurement and in the prediction.
// And the IMM's purpose against the truth: a still joint's mode probability goes to the constant
// position model and its predicted motion vanishes; a joint moving at constant velocity goes to the
// constant velocity model and keeps its velocity.
#include <array>
#include <cmath>
#include <random>
#include <vector>

#include <Eigen/Dense>
#include <gtest/gtest.h>

#include "sweepwatch/prediction/joint_estimator.hpp"
#include "sequenced_draws.hpp"

namespace sweepwatch {
namespace {

using Eigen::Matrix2d;
using Eigen::Vector2d;
using Eigen::Vector3d;

constexpr double kPi = 3.14159265358979323846;

// One axis's textbook IMM; model 0 constant velocity, model 1 constant position.
class TextbookImm {
 public:
  TextbookImm(double q_moving, double q_still, double sojourn) : q_{q_moving, q_still}, sojourn_(sojourn) {}

  // Started by two-point differencing (DESIGN.md 6.9): x = [z₂, (z₂ − z₁)/Δ], P = [r₂ r₂/Δ; r₂/Δ (r₁+r₂)/Δ²];
  // the constant position model [z₂ 0] with P = [r₂ 0; 0 0].
  void start(double z1, double r1, double z2, double r2, double dt, double still_probability) {
    x_[0] = Vector2d(z2, (z2 - z1) / dt);
    P_[0] << r2, r2 / dt, r2 / dt, (r1 + r2) / (dt * dt);
    x_[1] = Vector2d(z2, 0.0);
    P_[1] << r2, 0.0, 0.0, 0.0;
    mu_ = Vector2d(1.0 - still_probability, still_probability);
  }

  // One IMM cycle: interaction, mode-matched filtering, mode probability update.
  void measure(double z, double r, double tau) {
    const Eigen::Matrix2d Pi = markov(tau);
    const Vector2d c_bar = Pi.transpose() * mu_;
    std::array<Vector2d, 2> x0;
    std::array<Matrix2d, 2> P0;
    mix(Pi, c_bar, x0, P0);
    Vector2d likelihood;
    const Eigen::RowVector2d H(1.0, 0.0);
    for (int j = 0; j < 2; ++j) {
      const Matrix2d F = transition(j, tau);
      x_[j] = F * x0[j];
      P_[j] = F * P0[j] * F.transpose() + noise(j, tau);
      const double S = (H * P_[j] * H.transpose())(0, 0) + r;
      const Vector2d K = P_[j] * H.transpose() / S;
      const double nu = z - (H * x_[j])(0, 0);
      x_[j] += K * nu;
      const Matrix2d I_KH = Matrix2d::Identity() - K * H;
      P_[j] = I_KH * P_[j] * I_KH.transpose() + K * r * K.transpose();
      likelihood(j) = std::exp(-0.5 * nu * nu / S) / std::sqrt(2.0 * kPi * S);
    }
    const Vector2d weighted = likelihood.cwiseProduct(c_bar);
    mu_ = weighted / weighted.sum();
  }

  // The combined estimate tau after the last measurement, without one: interaction, the models'
  // predictions, combination with the predicted mode probabilities c̄.
  void predict(double tau, Vector2d& x, Matrix2d& P) const {
    const Eigen::Matrix2d Pi = markov(tau);
    const Vector2d c_bar = Pi.transpose() * mu_;
    std::array<Vector2d, 2> x0;
    std::array<Matrix2d, 2> P0;
    mix(Pi, c_bar, x0, P0);
    std::array<Vector2d, 2> xj;
    std::array<Matrix2d, 2> Pj;
    for (int j = 0; j < 2; ++j) {
      const Matrix2d F = transition(j, tau);
      xj[j] = F * x0[j];
      Pj[j] = F * P0[j] * F.transpose() + noise(j, tau);
    }
    x = c_bar(0) * xj[0] + c_bar(1) * xj[1];
    P.setZero();
    for (int j = 0; j < 2; ++j) P += c_bar(j) * (Pj[j] + (xj[j] - x) * (xj[j] - x).transpose());
  }

  [[nodiscard]] double still_probability() const { return mu_(1); }
  [[nodiscard]] const Vector2d& x(int j) const { return x_[j]; }
  [[nodiscard]] const Matrix2d& P(int j) const { return P_[j]; }

 private:
  Matrix2d markov(double tau) const {
    const double p = 0.5 * (1.0 - std::exp(-2.0 * std::abs(tau) / sojourn_));
    Matrix2d Pi;
    Pi << 1.0 - p, p, p, 1.0 - p;
    return Pi;
  }
  static Matrix2d transition(int j, double tau) {
    Matrix2d F;
    if (j == 0) {
      F << 1.0, tau, 0.0, 1.0;
    } else {
      F << 1.0, 0.0, 0.0, 0.0;
    }
    return F;
  }
  Matrix2d noise(int j, double tau) const {
    const double t = std::abs(tau);
    Matrix2d Q;
    if (j == 0) {
      Q << t * t * t / 3.0, t * t / 2.0, t * t / 2.0, t;
    } else {
      Q << t, 0.0, 0.0, 0.0;
    }
    return q_[static_cast<std::size_t>(j)] * Q;
  }
  // x0ⱼ = Σᵢ μ_i|j xᵢ, P0ⱼ = Σᵢ μ_i|j (Pᵢ + (xᵢ − x0ⱼ)(xᵢ − x0ⱼ)ᵀ), μ_i|j = Π_ij μᵢ / c̄ⱼ.
  void mix(const Matrix2d& Pi, const Vector2d& c_bar, std::array<Vector2d, 2>& x0, std::array<Matrix2d, 2>& P0) const {
    for (int j = 0; j < 2; ++j) {
      x0[j].setZero();
      for (int i = 0; i < 2; ++i) x0[j] += Pi(i, j) * mu_(i) / c_bar(j) * x_[i];
      P0[j].setZero();
      for (int i = 0; i < 2; ++i) P0[j] += Pi(i, j) * mu_(i) / c_bar(j) * (P_[i] + (x_[i] - x0[j]) * (x_[i] - x0[j]).transpose());
    }
  }

  std::array<double, 2> q_;
  double sojourn_;
  std::array<Vector2d, 2> x_{};
  std::array<Matrix2d, 2> P_{};
  Vector2d mu_ = Vector2d::Zero();
};

void expect_near_relative(double actual, double expected, const char* what) {
  EXPECT_NEAR(actual, expected, 1e-9 * std::max(1.0, std::abs(expected))) << what;
}

SkeletonFrame neck_at(double t, const Vector3d& p, float confidence) {
  SkeletonFrame f;
  f.timestamp = t;
  f.observe(Joint::Neck, p, confidence);
  return f;
}

EstimatorSettings imm_settings() {
  EstimatorSettings s;
  s.model = MotionModel::InteractingMultipleModel;
  return s;
}

TEST(JointEstimatorImm, RandomSequencesGiveTheTextbookImm) {
  for (unsigned seed = 1; seed <= 6; ++seed) {
    SCOPED_TRACE(seed);
    std::mt19937_64 rng(seed);
    std::uniform_real_distribution<double> unit(0.0, 1.0);
    std::normal_distribution<double> normal(0.0, 1.0);
    EstimatorSettings s = imm_settings();
    s.gate_chi2 = 1e12;       // no measurement is a wild point here: the oracle has no gate
    s.manoeuvre_nis = 1e300;  // nor a manoeuvre restart (beyond the textbook)
    s.stationary_process_noise.torso = std::pow(10.0, -5.0 + 3.0 * unit(rng));
    s.moving_process_noise.torso = std::pow(10.0, -4.0 + 3.0 * unit(rng));
    s.mode_sojourn_s = 0.3 + 2.0 * unit(rng);
    s.initial_stationary_probability = 0.2 + 0.6 * unit(rng);
    const double sigma = s.cameras[0].sigma_m.torso;
    JointEstimator estimator(s);
    std::array<TextbookImm, 3> axes = {TextbookImm(s.moving_process_noise.torso, s.stationary_process_noise.torso, s.mode_sojourn_s),
                                       TextbookImm(s.moving_process_noise.torso, s.stationary_process_noise.torso, s.mode_sojourn_s),
                                       TextbookImm(s.moving_process_noise.torso, s.stationary_process_noise.torso, s.mode_sojourn_s)};
    Vector3d truth(0.3, -0.2, 1.4);
    Vector3d velocity = Vector3d::Zero();
    double t = 0.0;
    double last_t = 0.0;
    Vector3d first_z = Vector3d::Zero();
    double first_r = 0.0;
    PredictionSettings p;
    p.shift_s = 0.25;
    p.max_speed_mps = 100.0;  // no cap: the oracle has none
    PoseEstimate predicted;
    for (int k = 0; k < 90; ++k) {
      if (k % 15 == 0) {  // stretches of standing still and of moving
        velocity = unit(rng) < 0.5 ? Vector3d(Vector3d::Zero()) : Vector3d(test::draw3(normal, rng) * 0.4);
      }
      const double dt = k == 0 ? 0.0 : (0.7 + 0.6 * unit(rng)) / 30.0;
      t += dt;
      truth += velocity * dt;
      const Vector3d z = truth + sigma * test::draw3(normal, rng);
      const float confidence = static_cast<float>(0.3 + 0.7 * unit(rng));
      const double r = sigma * sigma / std::max(static_cast<double>(confidence), s.min_confidence);
      const FrameUpdate u = estimator.update(neck_at(t, z, confidence));
      ASSERT_EQ(u.gated + u.rejected, 0);
      if (k == 0) {
        first_z = z;
        first_r = r;
        ASSERT_EQ(u.started, 1);
      } else if (k == 1) {
        ASSERT_EQ(u.started, 1);
        ASSERT_GE(dt * dt * s.initial_velocity_sigma_mps * s.initial_velocity_sigma_mps, first_r + r);  // the two-point start
        for (int a = 0; a < 3; ++a) axes[a].start(first_z(a), first_r, z(a), r, dt, s.initial_stationary_probability);
      } else {
        ASSERT_EQ(u.accepted, 1);
        for (int a = 0; a < 3; ++a) axes[a].measure(z(a), r, t - last_t);
      }
      last_t = t;
      if (k == 0) continue;
      const std::array<JointEstimator::AxisModes, 3>& modes = estimator.modes(Joint::Neck);
      for (int a = 0; a < 3; ++a) {
        const JointEstimator::AxisModes& m = modes[static_cast<std::size_t>(a)];
        expect_near_relative(m.still_probability, axes[a].still_probability(), "mode probability");
        for (int i = 0; i < 2; ++i) {
          expect_near_relative(m.moving_x(i), axes[a].x(0)(i), "moving model's state");
          for (int c = 0; c < 2; ++c) expect_near_relative(m.moving_P(i, c), axes[a].P(0)(i, c), "moving model's covariance");
        }
        expect_near_relative(m.still_x, axes[a].x(1)(0), "still model's position");
        EXPECT_EQ(axes[a].x(1)(1), 0.0);  // the oracle's still velocity stays zero, as the estimator assumes
        expect_near_relative(m.still_P, axes[a].P(1)(0, 0), "still model's variance");
      }
      // The prediction 10 ms after the measurement: the combined position and velocity there moved
      // by the shift (a lone neck is the body), the variance the combined one a shift later (the
      // largest axis).
      const double cycle = t + 0.01;
      estimator.predict(cycle, p, predicted);
      ASSERT_TRUE(predicted.pose[Joint::Neck].present());
      double largest_variance = 0.0;
      for (int a = 0; a < 3; ++a) {
        Vector2d x;
        Matrix2d P;
        axes[a].predict(cycle - t, x, P);
        expect_near_relative(predicted.velocity[index(Joint::Neck)](a), x(1), "predicted velocity");
        expect_near_relative(predicted.pose[Joint::Neck].position(a), x(0) + x(1) * p.shift_s, "predicted position");
        axes[a].predict(cycle + p.shift_s - t, x, P);
        largest_variance = std::max(largest_variance, P(0, 0));
      }
      expect_near_relative(predicted.position_variance[index(Joint::Neck)], largest_variance, "predicted variance");
    }
  }
}

// The neck seen at 30 Hz with the default tracker's trunk noise for 3 s, standing still or moving
// at `velocity`; the estimator's mode probabilities and prediction at the end.
struct Outcome {
  std::array<double, 3> still_probability{};
  Vector3d predicted_velocity = Vector3d::Zero();
};
Outcome seen_for_three_seconds(const Vector3d& velocity, unsigned seed) {
  const EstimatorSettings s = imm_settings();
  JointEstimator estimator(s);
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> noise(0.0, s.cameras[0].sigma_m.torso);
  double t = 0.0;
  for (int k = 0; k <= 90; ++k) {
    t = k / 30.0;
    const Vector3d truth = Vector3d(0.2, 0.1, 1.45) + velocity * t;
    const FrameUpdate u = estimator.update(neck_at(t, truth + test::draw3(noise, rng), 1.0F));
    EXPECT_EQ(u.gated, 0);
  }
  Outcome out;
  for (std::size_t a = 0; a < 3; ++a) out.still_probability[a] = estimator.modes(Joint::Neck)[a].still_probability;
  PoseEstimate predicted;
  estimator.predict(t, PredictionSettings{}, predicted);
  out.predicted_velocity = predicted.velocity[index(Joint::Neck)];
  return out;
}

TEST(JointEstimatorImm, AStillJointsModeProbabilityGoesToTheConstantPositionModel) {
  for (unsigned seed = 1; seed <= 5; ++seed) {
    const Outcome o = seen_for_three_seconds(Vector3d::Zero(), seed);
    // The constant velocity model holds the still one (v = 0), so on a still joint the likelihoods
    // differ only by its wider prediction: the probability rises from ½ and settles well below 1
    // (about 0.6-0.7 here), where a moving joint's falls under 0.1 (the next test).
    for (std::size_t a = 0; a < 3; ++a) EXPECT_GT(o.still_probability[a], 0.55) << "seed " << seed << " axis " << a;
    // The truth stands still: over a quarter of a second the prediction moves it by under 5 mm.
    EXPECT_LT(o.predicted_velocity.norm() * 0.25, 0.005) << "seed " << seed;
  }
}

TEST(JointEstimatorImm, AConstantVelocityJointsModeProbabilityGoesToTheConstantVelocityModel) {
  const Vector3d velocity(0.4, -0.3, 0.2);
  for (unsigned seed = 1; seed <= 5; ++seed) {
    const Outcome o = seen_for_three_seconds(velocity, seed);
    for (std::size_t a = 0; a < 3; ++a) EXPECT_LT(o.still_probability[a], 0.1) << "seed " << seed << " axis " << a;
    // It keeps its velocity: within 5 cm/s of the truth's.
    EXPECT_LT((o.predicted_velocity - velocity).norm(), 0.05) << "seed " << seed;
  }
}

TEST(JointEstimatorImm, SettingsOutOfTheirDomainAreRefused) {
  EstimatorSettings s = imm_settings();
  s.stationary_process_noise.limb = 0.0;
  EXPECT_THROW(JointEstimator{s}, std::invalid_argument);
  s = imm_settings();
  s.mode_sojourn_s = 0.0;
  EXPECT_THROW(JointEstimator{s}, std::invalid_argument);
  s = imm_settings();
  s.initial_stationary_probability = 1.0;
  EXPECT_THROW(JointEstimator{s}, std::invalid_argument);
}

TEST(JointEstimatorImm, ModelNamesReadBack) {
  for (MotionModel m : {MotionModel::ConstantVelocity, MotionModel::ConstantAcceleration, MotionModel::InteractingMultipleModel}) {
    MotionModel read = MotionModel::ConstantVelocity;
    ASSERT_TRUE(motion_model_from_name(to_string(m), read)) << to_string(m);
    EXPECT_EQ(read, m);
  }
  MotionModel unchanged = MotionModel::ConstantAcceleration;
  EXPECT_FALSE(motion_model_from_name("kalman", unchanged));
  EXPECT_EQ(unchanged, MotionModel::ConstantAcceleration);
}

}  // namespace
}  // namespace sweepwatch
