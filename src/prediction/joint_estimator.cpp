#include "sweepwatch/prediction/joint_estimator.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>
#include <utility>

namespace sweepwatch {
namespace {

using Row = Eigen::RowVector3d;  // a measurement or an innovation: one value per axis

constexpr bool is_trunk(Joint j) noexcept { return j == Joint::Neck || j == Joint::RHip || j == Joint::LHip; }

bool positive(double v) noexcept { return v > 0.0 && std::isfinite(v); }

// The model's order per axis: N = 2 derivatives (position, velocity) for constant velocity, 3 (and
// acceleration) for constant acceleration. State and Covariance always hold three; constant
// velocity's acceleration row (and P's row and column) is exactly zero and stays so, so its filter
// needs only the top two rows and the top-left 2×2 block, written out entry by entry in
// time_update<2> and measurement_update<2>: the same numbers as the 3×3 products (the terms left
// out are products with those zeros) at a fraction of their cost (docs/DESIGN.md 6.9, "Cost").
template <int N>
using Square = Eigen::Matrix<double, N, N>;
template <int N>
using Derivatives = Eigen::Matrix<double, N, 1>;  // a gain: over position, velocity (, acceleration)

constexpr int order(MotionModel m) noexcept { return m == MotionModel::ConstantAcceleration ? 3 : 2; }  // IMM: tracks as CV

// Transition F(τ) of the discretized model (Bar-Shalom, Li, Kirubarajan 2001, §6.2.2 eq. for the
// CWNA model, §6.2.3 for the Wiener process acceleration model).
template <int N>
Square<N> transition(double tau) noexcept {
  Square<N> F = Square<N>::Identity();
  F(0, 1) = tau;
  if constexpr (N == 3) {
    F(0, 2) = 0.5 * tau * tau;
    F(1, 2) = tau;
  }
  return F;
}

// Process noise Q(τ) of the same models, for spectral density q (ibid.):
//   CWNA:  q [τ³/3 τ²/2; τ²/2 τ]
//   CWPA:  q [τ⁵/20 τ⁴/8 τ³/6; τ⁴/8 τ³/3 τ²/2; τ³/6 τ²/2 τ]
template <int N>
Square<N> process_noise(double q, double tau) noexcept {
  const double t = std::abs(tau);
  const double t2 = t * t;
  const double t3 = t2 * t;
  Square<N> Q;
  if constexpr (N == 3) {
    Q << t3 * t2 / 20.0, t2 * t2 / 8.0, t3 / 6.0,  //
        t2 * t2 / 8.0, t3 / 3.0, t2 / 2.0,         //
        t3 / 6.0, t2 / 2.0, t;
  } else {
    Q << t3 / 3.0, t2 / 2.0,  //
        t2 / 2.0, t;
  }
  return q * Q;
}

// Prediction over τ (Thrun et al. 2005, Table 3.1, lines 2–3): x ← F x, P ← F P Fᵀ + Q. x may be
// x0 and P may be P0.
template <int N>
void time_update(const JointEstimator::State& x0, const JointEstimator::Covariance& P0, double q, double tau,
                 JointEstimator::State& x, JointEstimator::Covariance& P) noexcept {
  const Square<N> Q = process_noise<N>(q, tau);
  if constexpr (N == 2) {
    // F = [1 τ; 0 1] written out: each entry the sum of the same two products as the matrix
    // products give (their other terms are products with F's exact zeros and ones), so the same
    // numbers; P's third row and column (acceleration) zero.
    x.row(0) = x0.row(0) + tau * x0.row(1);
    x.row(1) = x0.row(1);
    x.row(2).setZero();
    const double FP00 = P0(0, 0) + tau * P0(1, 0);
    const double FP01 = P0(0, 1) + tau * P0(1, 1);
    const double FP10 = P0(1, 0);
    const double FP11 = P0(1, 1);
    P.setZero();
    P(0, 0) = (FP00 + FP01 * tau) + Q(0, 0);
    P(0, 1) = FP01 + Q(0, 1);
    P(1, 0) = (FP10 + FP11 * tau) + Q(1, 0);
    P(1, 1) = FP11 + Q(1, 1);
  } else {
    const Square<N> F = transition<N>(tau);
    x = F * x0;  // Eigen evaluates a product into a temporary before assigning it: x may be x0
    P = F * P0 * F.transpose() + Q;
  }
}

// Update by a position measurement z of variance r per axis (Thrun et al. 2005, Table 3.1, lines
// 4–6), the three axes at once since they share P: ν = z − H x (given), S = H P Hᵀ + r (given),
// K = P Hᵀ / S, x ← x + K ν, P ← (I − K H) P (I − K H)ᵀ + K r Kᵀ (Joseph form: stays symmetric
// positive semi-definite). H = [1 0 (0)]: the measurement sees the position.
template <int N>
void measurement_update(const Row& nu, double S, double r, JointEstimator::State& x, JointEstimator::Covariance& P) noexcept {
  if constexpr (N == 2) {
    // I − K H = [1 − K₀ 0; −K₁ 1] written out, as time_update<2>: the same numbers.
    const double K0 = P(0, 0) / S;
    const double K1 = P(1, 0) / S;
    x.row(0) += K0 * nu;
    x.row(1) += K1 * nu;
    const double A00 = 1.0 - K0;
    const double B00 = A00 * P(0, 0);
    const double B01 = A00 * P(0, 1);
    const double B10 = P(1, 0) - K1 * P(0, 0);
    const double B11 = P(1, 1) - K1 * P(0, 1);
    const double rK0 = K0 * r;
    const double rK1 = K1 * r;
    P(0, 0) = B00 * A00 + rK0 * K0;
    P(0, 1) = (B01 - B00 * K1) + rK0 * K1;
    P(1, 0) = B10 * A00 + rK1 * K0;
    P(1, 1) = (B11 - B10 * K1) + rK1 * K1;
  } else {
    const Derivatives<N> K = P.col(0) / S;
    x += K * nu;
    const Square<N> I_KH = Square<N>::Identity() - K * Derivatives<N>::Unit(0).transpose();
    P = I_KH * P * I_KH.transpose() + (K * r) * K.transpose();
  }
}

void time_update(MotionModel m, const JointEstimator::State& x0, const JointEstimator::Covariance& P0, double q, double tau,
                 JointEstimator::State& x, JointEstimator::Covariance& P) noexcept {
  if (order(m) == 2) {
    time_update<2>(x0, P0, q, tau, x, P);
  } else {
    time_update<3>(x0, P0, q, tau, x, P);
  }
}

void measurement_update(MotionModel m, const Row& nu, double S, double r, JointEstimator::State& x, JointEstimator::Covariance& P) noexcept {
  if (order(m) == 2) {
    measurement_update<2>(nu, S, r, x, P);
  } else {
    measurement_update<3>(nu, S, r, x, P);
  }
}

// Displacement of a state over s under its own model: v·s + a·s²/2 (a = 0 for constant velocity).
Eigen::Vector3d displacement(const JointEstimator::State& x, double s) noexcept {
  return (x.row(1) * s + x.row(2) * (0.5 * s * s)).transpose();
}

// The interacting multiple model of one joint's axis (Blom, Bar-Shalom 1988; Bar-Shalom, Li,
// Kirubarajan 2001, §11.6.6): model m = moving (constant velocity, state [p v], density q_m of
// white-noise acceleration) and s = still (constant position, state [p] and a velocity that is
// zero exactly, density q_s of white-noise velocity). Each measurement is one cycle of the four
// steps below; the axes are independent, as the filters' (R and Q are isotropic), each with its
// own mode probability (a hand moving sideways keeps its height: that axis is still).
using AxisModes = JointEstimator::AxisModes;

// Markov switching between the models over τ: a continuous-time chain whose mean stay in each model
// is the sojourn T, p_ms = p_sm = (1 − e^(−2|τ|/T)) / 2, p_mm = p_ss = 1 − p_ms (the textbook's
// transition matrix Π for a fixed sampling interval, here for the measurement's own interval).
double switch_probability(double tau, double sojourn) noexcept { return 0.5 * (1.0 - std::exp(-2.0 * std::abs(tau) / sojourn)); }

// Step 1, interaction (mixing): the predicted mode probabilities c̄_j = Σᵢ p_ij μᵢ, the mixing
// probabilities μ_i|j = p_ij μᵢ / c̄_j and each model's mixed initial condition
// x₀ⱼ = Σᵢ μ_i|j xᵢ, P₀ⱼ = Σᵢ μ_i|j (Pᵢ + (xᵢ − x₀ⱼ)(xᵢ − x₀ⱼ)ᵀ), the still model taken as
// [p 0] with covariance [P 0; 0 0] where the moving one mixes it, and the moving one's position
// part where the still one does. A model with c̄_j = 0 (τ = 0 and μ_j = 0) keeps its own state.
// The answer's still_probability is c̄_s (c̄_m = 1 − c̄_s). Here and below the 2×2 products are
// written out entry by entry on the symmetric P (P₁₀ = P₀₁; docs/DESIGN.md 6.9, "Cost").
AxisModes mix(const AxisModes& m, double p_switch) noexcept {
  const double mu_s = m.still_probability;
  const double mu_m = 1.0 - mu_s;
  const double c_s = (1.0 - p_switch) * mu_s + p_switch * mu_m;
  const double c_m = p_switch * mu_s + (1.0 - p_switch) * mu_m;
  AxisModes out = m;
  out.still_probability = c_s;
  if (c_m > 0.0) {
    const double w_m = (1.0 - p_switch) * mu_m / c_m;  // μ_m|m
    const double w_s = p_switch * mu_s / c_m;          // μ_s|m
    const double x0 = w_m * m.moving_x(0) + w_s * m.still_x;
    const double v0 = w_m * m.moving_x(1);  // the still model's velocity is 0
    const double dm0 = m.moving_x(0) - x0;
    const double dm1 = m.moving_x(1) - v0;
    const double ds0 = m.still_x - x0;
    const double ds1 = -v0;
    out.moving_x = Eigen::Vector2d(x0, v0);
    const double P00 = w_m * (m.moving_P(0, 0) + dm0 * dm0) + w_s * (m.still_P + ds0 * ds0);
    const double P01 = w_m * (m.moving_P(0, 1) + dm0 * dm1) + w_s * (ds0 * ds1);
    const double P11 = w_m * (m.moving_P(1, 1) + dm1 * dm1) + w_s * (ds1 * ds1);
    out.moving_P << P00, P01, P01, P11;
  }
  if (c_s > 0.0) {
    const double w_m = p_switch * mu_m / c_s;          // μ_m|s
    const double w_s = (1.0 - p_switch) * mu_s / c_s;  // μ_s|s
    const double x0 = w_m * m.moving_x(0) + w_s * m.still_x;
    out.still_x = x0;
    out.still_P = w_m * (m.moving_P(0, 0) + (m.moving_x(0) - x0) * (m.moving_x(0) - x0)) +
                  w_s * (m.still_P + (m.still_x - x0) * (m.still_x - x0));
  }
  return out;
}

// Step 2a, mode-matched prediction over τ: moving x ← F x, P ← F P Fᵀ + Q(q_m, τ) with
// F = [1 τ; 0 1] and Q = q_m [t³/3 t²/2; t²/2 t], t = |τ| (§6.2.2, as time_update); still
// P ← P + q_s t (its position a random walk).
void predict_modes(AxisModes& m, double q_moving, double q_still, double tau) noexcept {
  const double t = std::abs(tau);
  const double P00 = m.moving_P(0, 0);
  const double P01 = m.moving_P(0, 1);
  const double P11 = m.moving_P(1, 1);
  m.moving_x(0) += tau * m.moving_x(1);
  const double Q01 = q_moving * t * t / 2.0;
  const double N01 = P01 + tau * P11 + Q01;
  m.moving_P << P00 + tau * (2.0 * P01 + tau * P11) + q_moving * t * t * t / 3.0, N01, N01, P11 + q_moving * t;
  m.still_P += q_still * t;
}

// Step 2b, mode-matched update by the position z of variance r (Thrun et al. 2005, Table 3.1,
// lines 4–6, Joseph form: P ← (I − K H) P (I − K H)ᵀ + K r Kᵀ, H = [1 0]), and step 3, the mode
// probability update μⱼ = Λⱼ c̄ⱼ / Σᵢ Λᵢ c̄ᵢ with Λⱼ = N(νⱼ; 0, Sⱼ): written as
// μ_s = 1 / (1 + (c̄_m / c̄_s) Λ_m / Λ_s), the likelihood ratio
// Λ_m / Λ_s = √(S_s / S_m) exp(−(ν_m² / S_m − ν_s² / S_s) / 2) — one exponential per axis instead
// of two densities, and neither density's underflow (an overflow gives μ_s = 0, as it should).
// m.still_probability holds c̄_s on entry (from mix()), μ_s on return. Returns the moving model's
// normalized innovation squared (the manoeuvre detection's).
double update_modes(AxisModes& m, double z, double r) noexcept {
  const double P00 = m.moving_P(0, 0);
  const double P01 = m.moving_P(0, 1);
  const double P11 = m.moving_P(1, 1);
  const double nu_m = z - m.moving_x(0);
  const double S_m = P00 + r;
  const double K0 = P00 / S_m;
  const double K1 = P01 / S_m;
  m.moving_x(0) += K0 * nu_m;
  m.moving_x(1) += K1 * nu_m;
  // (I − K H) P with I − K H = [1 − K₀ 0; −K₁ 1], then times its transpose, plus K r Kᵀ.
  const double A00 = (1.0 - K0) * P00;
  const double A01 = (1.0 - K0) * P01;
  const double A10 = P01 - K1 * P00;
  const double A11 = P11 - K1 * P01;
  const double N01 = (A01 - A00 * K1) + r * K0 * K1;
  m.moving_P << A00 * (1.0 - K0) + r * K0 * K0, N01, N01, (A11 - A10 * K1) + r * K1 * K1;
  const double nu_s = z - m.still_x;
  const double S_s = m.still_P + r;
  const double K_s = m.still_P / S_s;
  m.still_x += K_s * nu_s;
  m.still_P = (1.0 - K_s) * (1.0 - K_s) * m.still_P + K_s * K_s * r;
  const double nis_m = nu_m * nu_m / S_m;
  const double c_s = m.still_probability;
  if (c_s > 0.0 && c_s < 1.0) {
    const double ratio = std::sqrt(S_s / S_m) * std::exp(-0.5 * (nis_m - nu_s * nu_s / S_s));
    m.still_probability = 1.0 / (1.0 + (1.0 - c_s) / c_s * ratio);
  }  // c̄_s = 0 or 1 (τ = 0 and μ_s = 0 or 1): μ_s stays
  return nis_m;
}

// Step 4, combination (output only, not fed back): x = Σⱼ μⱼ xⱼ, P = Σⱼ μⱼ (Pⱼ + (xⱼ − x)(xⱼ − x)ᵀ);
// the position and velocity (combine), and the position's variance about that position
// (combined_variance): all predict() needs.
void combine(const AxisModes& m, double& position, double& velocity) noexcept {
  const double mu_s = m.still_probability;
  position = (1.0 - mu_s) * m.moving_x(0) + mu_s * m.still_x;
  velocity = (1.0 - mu_s) * m.moving_x(1);
}
double combined_variance(const AxisModes& m, double position) noexcept {
  const double mu_s = m.still_probability;
  const double dm = m.moving_x(0) - position;
  const double ds = m.still_x - position;
  return (1.0 - mu_s) * (m.moving_P(0, 0) + dm * dm) + mu_s * (m.still_P + ds * ds);
}

// The IMM's two models started from a tracking filter that has just started (or restarted).
void start_modes(std::array<AxisModes, 3>& modes, const JointEstimator::State& x, const JointEstimator::Covariance& P,
                 double still_probability) noexcept {
  for (int a = 0; a < 3; ++a) {
    AxisModes& m = modes[static_cast<std::size_t>(a)];
    m.moving_x = Eigen::Vector2d(x(0, a), x(1, a));
    m.moving_P = P.topLeftCorner<2, 2>();
    m.still_x = x(0, a);
    m.still_P = P(0, 0);
    m.still_probability = still_probability;
  }
}

}  // namespace

JointNoiseClass noise_class(Joint j) noexcept {
  switch (j) {
    case Joint::Neck:
    case Joint::RHip:
    case Joint::LHip: return JointNoiseClass::Torso;
    case Joint::RShoulder:
    case Joint::LShoulder:
    case Joint::RElbow:
    case Joint::LElbow:
    case Joint::RKnee:
    case Joint::LKnee: return JointNoiseClass::Limb;
    default: return JointNoiseClass::Extremity;
  }
}

double PerJointClass::of(Joint j) const noexcept {
  switch (noise_class(j)) {
    case JointNoiseClass::Torso: return torso;
    case JointNoiseClass::Limb: return limb;
    case JointNoiseClass::Extremity: return extremity;
  }
  return extremity;
}

JointEstimator::JointEstimator(EstimatorSettings settings) : settings_(std::move(settings)) {
  const EstimatorSettings& s = settings_;
  if (s.cameras.empty()) throw std::invalid_argument("the joint estimator needs at least one camera");
  const auto all_positive = [](const PerJointClass& v) { return positive(v.torso) && positive(v.limb) && positive(v.extremity); };
  for (std::size_t c = 0; c < s.cameras.size(); ++c)
    if (!all_positive(s.cameras[c].sigma_m))
      throw std::invalid_argument("camera " + std::to_string(c) + ": measurement noise must be > 0 m for every joint class");
  if (!all_positive(s.process_noise) || !all_positive(s.prediction_process_noise) || !all_positive(s.moving_process_noise) ||
      !all_positive(s.stationary_process_noise))
    throw std::invalid_argument("process noise must be > 0 for every joint class");
  if (!positive(s.mode_sojourn_s)) throw std::invalid_argument("mode sojourn time must be > 0 s");
  if (!(s.initial_stationary_probability > 0.0 && s.initial_stationary_probability < 1.0))
    throw std::invalid_argument("initial stationary probability must be in (0, 1)");
  if (!positive(s.min_confidence) || s.min_confidence > 1.0) throw std::invalid_argument("minimum confidence must be in (0, 1]");
  if (!positive(s.gate_chi2)) throw std::invalid_argument("gate must be > 0");
  if (!positive(s.missing_sigma_m)) throw std::invalid_argument("missing bound must be > 0 m");
  if (!positive(s.max_coast_s)) throw std::invalid_argument("coasting time must be > 0 s");
  if (!(s.manoeuvre_memory >= 0.0 && s.manoeuvre_memory < 1.0)) throw std::invalid_argument("manoeuvre memory must be in [0, 1)");
  if (!positive(s.manoeuvre_nis)) throw std::invalid_argument("manoeuvre threshold must be > 0");
  if (!(s.max_lag_s >= 0.0) || !std::isfinite(s.max_lag_s)) throw std::invalid_argument("maximum lag must be >= 0 s");
  if (!positive(s.initial_velocity_sigma_mps) || !positive(s.initial_acceleration_sigma_mps2))
    throw std::invalid_argument("initial velocity and acceleration spreads must be > 0");
  if (s.restart_after_rejections == 0) throw std::invalid_argument("restart after rejections must be >= 1");
  if (s.history_per_joint == 0) throw std::invalid_argument("measurements kept per joint must be >= 1");
  counts_.resize(s.cameras.size());
  history_.resize(kJointCount * (s.history_per_joint + std::size_t{1}));
  reset();
}

void JointEstimator::reset() noexcept {
  joints_.fill(JointFilter{});
  histories_.fill(JointHistory{});
  std::fill(history_.begin(), history_.end(), KeptMeasurement{});
  std::fill(counts_.begin(), counts_.end(), CameraCounts{});
  unknown_camera_frames_ = 0;
}

double JointEstimator::measurement_variance(Joint j, const JointState& s, std::uint32_t camera) const noexcept {
  const double sigma = settings_.cameras[camera].sigma_m.of(j);
  return sigma * sigma / std::max(static_cast<double>(s.confidence), settings_.min_confidence);
}

void JointEstimator::propagate(const JointFilter& f, Joint j, double t, State& x, Covariance& P) const noexcept {
  // Prediction (Thrun et al. 2005, Table 3.1, lines 2–3): x ← F x, P ← F P Fᵀ + Q. Backwards in
  // time (t before the joint's time) Q(|τ|) is still added: the answer is never surer than it is.
  time_update(settings_.model, f.x, f.P, settings_.process_noise.of(j), t - f.time, x, P);
}

bool JointEstimator::lost(const JointFilter& f, double t, double position_variance) const noexcept {
  return !(position_variance <= settings_.missing_sigma_m * settings_.missing_sigma_m) || t - f.time > settings_.max_coast_s;
}

JointEstimator::Outcome JointEstimator::measure(JointFilter& f, Joint j, const Eigen::Vector3d& z, double r, double t) const noexcept {
  const EstimatorSettings& s = settings_;
  const auto start_tentative = [&] {
    f.track = Track::Tentative;
    f.time = t;
    f.x.setZero();
    f.x.row(0) = z.transpose();
    f.P.setZero();
    f.P(0, 0) = r;
    f.rejected_in_a_row = 0;
    return Outcome::Started;
  };
  const auto rejected = [&](Outcome o) {
    if (++f.rejected_in_a_row >= s.restart_after_rejections) start_tentative();
    return o;
  };

  if (f.track == Track::Empty) return start_tentative();

  if (f.track == Track::Tentative) {
    // Two-point differencing initialization (Bar-Shalom, Li, Kirubarajan 2001): the
    // tentative measurement and this one start the joint when they agree within the gate, with
    // the velocity prior's spread over their time apart; otherwise this one is kept as the
    // tentative one.
    const double dt = t - f.time;
    if (dt > s.max_lag_s) return start_tentative();
    const Eigen::Vector3d z0 = f.x.row(0).transpose();
    const double r0 = f.P(0, 0);
    const double spread = r0 + r + std::pow(s.initial_velocity_sigma_mps * dt, 2);
    if ((z - z0).squaredNorm() / spread > s.gate_chi2) return start_tentative();
    f.x.setZero();
    f.P.setZero();
    const double v0 = s.initial_velocity_sigma_mps * s.initial_velocity_sigma_mps;
    if (dt * dt * v0 < r0 + r) {
      // Too close in time to tell a velocity: fuse the positions (inverse-variance mean), keep
      // the velocity prior.
      f.P(0, 0) = 1.0 / (1.0 / r0 + 1.0 / r);
      f.x.row(0) = (f.P(0, 0) * (z0 / r0 + z / r)).transpose();
      f.P(1, 1) = v0;
    } else {
      // x = [z₂, (z₂ − z₁)/Δ], P = [r₂, r₂/Δ; r₂/Δ, (r₁ + r₂)/Δ²].
      f.x.row(0) = z.transpose();
      f.x.row(1) = ((z - z0) / dt).transpose();
      f.P(0, 0) = r;
      f.P(0, 1) = f.P(1, 0) = r / dt;
      f.P(1, 1) = (r0 + r) / (dt * dt);
    }
    if (s.model == MotionModel::ConstantAcceleration) f.P(2, 2) = s.initial_acceleration_sigma_mps2 * s.initial_acceleration_sigma_mps2;
    f.time = t;
    f.slow_x = f.x;
    f.slow_P = f.P;
    f.slow_nis = 3.0;
    if (s.model == MotionModel::InteractingMultipleModel) start_modes(f.modes, f.x, f.P, s.initial_stationary_probability);
    f.track = Track::Running;
    f.rejected_in_a_row = 0;
    return Outcome::Started;
  }

  // Running: predict to t (Thrun et al. 2005, Table 3.1, lines 2–3).
  State x;
  Covariance P;
  propagate(f, j, t, x, P);
  if (lost(f, t, P(0, 0))) return start_tentative();  // coasted past the bound
  // Update (Thrun et al. 2005, Table 3.1, lines 4–6; measurement_update above).
  const Row nu = z.transpose() - x.row(0);
  const double S = P(0, 0) + r;
  // Validation gate: the normalized innovation squared νᵀ S⁻¹ ν, χ² with 3 degrees of freedom. A
  // gated measurement leaves the joint as it was.
  if (nu.squaredNorm() / S > s.gate_chi2) return rejected(Outcome::Gated);
  measurement_update(s.model, nu, S, r, x, P);
  f.P = P;
  if (s.model == MotionModel::InteractingMultipleModel) {
    f.x = x;  // before: a manoeuvre restarts the IMM from it
    imm_update(f, j, z, r, t - f.time);  // also the manoeuvre detection, on its moving model
    f.time = t;
    f.rejected_in_a_row = 0;
    return Outcome::Accepted;
  }
  // The prediction filter takes the same measurement, by the same equations with its own q.
  time_update(s.model, f.slow_x, f.slow_P, s.prediction_process_noise.of(j), t - f.time, f.slow_x, f.slow_P);
  const Row nu_slow = z.transpose() - f.slow_x.row(0);
  const double S_slow = f.slow_P(0, 0) + r;
  measurement_update(s.model, nu_slow, S_slow, r, f.slow_x, f.slow_P);
  f.x = x;
  f.time = t;
  // Manoeuvre detection: the prediction filter's averaged NIS past its χ² bound (settings).
  f.slow_nis = s.manoeuvre_memory * f.slow_nis + (1.0 - s.manoeuvre_memory) * nu_slow.squaredNorm() / S_slow;
  if (f.slow_nis > s.manoeuvre_nis) {
    f.slow_x = f.x;
    f.slow_P = f.P;
    f.slow_nis = 3.0;
  }
  f.rejected_in_a_row = 0;
  return Outcome::Accepted;
}

void JointEstimator::imm_update(JointFilter& f, Joint j, const Eigen::Vector3d& z, double r, double tau) const noexcept {
  const EstimatorSettings& s = settings_;
  const double p_switch = switch_probability(tau, s.mode_sojourn_s);
  double nis = 0.0;  // the moving model's, summed over the axes: χ² with 3 degrees of freedom
  for (std::size_t a = 0; a < 3; ++a) {
    AxisModes& m = f.modes[a];
    m = mix(m, p_switch);  // step 1; m.still_probability is now c̄_s
    predict_modes(m, s.moving_process_noise.of(j), s.stationary_process_noise.of(j), tau);  // step 2a
    nis += update_modes(m, z(static_cast<Eigen::Index>(a)), r);                             // steps 2b, 3
  }
  // Manoeuvre detection (beyond the textbook, as the constant velocity prediction filter's): the
  // moving model's averaged NIS past its bound restarts both models from the tracking filter, each
  // axis keeping its mode probability (the still model's likelihood then decides it afresh).
  f.slow_nis = s.manoeuvre_memory * f.slow_nis + (1.0 - s.manoeuvre_memory) * nis;
  if (f.slow_nis > s.manoeuvre_nis) {
    std::array<double, 3> kept_probability{};
    for (std::size_t a = 0; a < 3; ++a) kept_probability[a] = f.modes[a].still_probability;
    start_modes(f.modes, f.x, f.P, 0.0);
    for (std::size_t a = 0; a < 3; ++a) f.modes[a].still_probability = kept_probability[a];
    f.slow_nis = 3.0;
  }
}

void JointEstimator::imm_predict(const JointFilter& f, Joint j, double tau, State& x, Eigen::Vector3d* variance) const noexcept {
  // The IMM's prediction without a measurement: steps 1 and 2a, then step 4 with the predicted
  // mode probabilities c̄ⱼ (no likelihood to update them by).
  const EstimatorSettings& s = settings_;
  const double p_switch = switch_probability(tau, s.mode_sojourn_s);
  x.setZero();
  for (std::size_t a = 0; a < 3; ++a) {
    AxisModes m = mix(f.modes[a], p_switch);
    predict_modes(m, s.moving_process_noise.of(j), s.stationary_process_noise.of(j), tau);
    const auto i = static_cast<Eigen::Index>(a);
    combine(m, x(0, i), x(1, i));
    if (variance != nullptr) (*variance)(i) = combined_variance(m, x(0, i));
  }
}

JointEstimator::KeptMeasurement& JointEstimator::kept(Joint j, std::size_t k) noexcept {
  const std::size_t slots = settings_.history_per_joint + std::size_t{1};
  std::size_t slot = histories_[index(j)].first + k;  // first < slots and k < slots
  if (slot >= slots) slot -= slots;
  return history_[index(j) * slots + slot];
}

JointEstimator::Outcome JointEstimator::take(Joint j, const Eigen::Vector3d& z, double r, double t) noexcept {
  JointHistory& h = histories_[index(j)];
  JointFilter& now = joints_[index(j)];  // = kept(j, h.size).after
  if (t < kept(j, 0).time || kept(j, h.size).time - t > settings_.max_lag_s) {
    // Too old: beyond the lag, or before a measurement already forgotten (its place is lost).
    // Several in a row mean the joint's clock is wrong, not the cameras' (a timestamp far ahead
    // moved it): the joint starts afresh from this one.
    if (++h.too_old_in_a_row < settings_.restart_after_rejections) return Outcome::TooOld;
    h = JointHistory{};
    kept(j, 0) = KeptMeasurement{};
    now = JointFilter{};
    static_cast<void>(measure(now, j, z, r, t));  // an empty joint: Started (counted as too old)
    h.size = 1;
    kept(j, 1) = KeptMeasurement{t, z, r, now};
    return Outcome::TooOld;
  }
  h.too_old_in_a_row = 0;
  // Its place: after every measurement at or before t (equal times in order of arrival).
  std::size_t k = h.size;
  while (k > 0 && kept(j, k).time > t) --k;
  if (h.size == settings_.history_per_joint) {
    if (k == 0) {
      // Older than every kept one, not than the forgotten ones: it joins the forgotten ones.
      KeptMeasurement& forgotten = kept(j, 0);
      const Outcome outcome = measure(forgotten.after, j, z, r, t);
      forgotten.time = t;
      refilter(j, 1);
      return outcome;
    }
    h.first = (h.first + 1) % (settings_.history_per_joint + std::size_t{1});  // forget the oldest kept one
    --h.size;
    --k;
  }
  ++h.size;
  if (k + 1 == h.size) {  // in time order: the usual case
    const Outcome outcome = measure(now, j, z, r, t);
    KeptMeasurement& m = kept(j, h.size);
    m.time = t;
    m.z = z;
    m.r = r;
    m.after = now;
    return outcome;
  }
  for (std::size_t i = h.size; i > k + 1; --i) kept(j, i) = kept(j, i - 1);
  KeptMeasurement& m = kept(j, k + 1);
  m = KeptMeasurement{t, z, r, kept(j, k).after};
  const Outcome outcome = measure(m.after, j, z, r, t);
  refilter(j, k + 2);
  return outcome;
}

void JointEstimator::refilter(Joint j, std::size_t from) noexcept {
  // The joint's later measurements again (their counts were taken when they arrived).
  const std::size_t size = histories_[index(j)].size;
  for (std::size_t i = from; i <= size; ++i) {
    KeptMeasurement& m = kept(j, i);
    m.after = kept(j, i - 1).after;
    static_cast<void>(measure(m.after, j, m.z, m.r, m.time));
  }
  joints_[index(j)] = kept(j, size).after;
}

FrameUpdate JointEstimator::update(const SkeletonFrame& frame) noexcept {
  FrameUpdate u;
  if (frame.camera_id >= counts_.size()) {
    ++unknown_camera_frames_;
    u.status = EstimatorStatus::UnknownCamera;
    return u;
  }
  CameraCounts& c = counts_[frame.camera_id];
  ++c.frames;
  if (!std::isfinite(frame.timestamp)) {
    ++c.bad_timestamps;
    u.status = EstimatorStatus::BadTimestamp;
    return u;
  }
  for (Joint j : kAllJoints) {
    const JointState& m = frame[j];
    if (!m.observed()) continue;
    if (!m.position.allFinite() || !std::isfinite(m.confidence)) {
      ++c.non_finite;
      ++u.rejected;
      continue;
    }
    switch (take(j, m.position, measurement_variance(j, m, frame.camera_id), frame.timestamp)) {
      case Outcome::Accepted:
        ++c.accepted;
        ++u.accepted;
        u.measured |= 1U << index(j);
        break;
      case Outcome::Started:
        ++c.started;
        ++u.started;
        u.measured |= 1U << index(j);
        break;
      case Outcome::Gated:
        ++c.gated;
        ++c.gated_by_joint[index(j)];
        ++u.gated;
        break;
      case Outcome::TooOld:
        ++c.too_old;
        ++u.rejected;
        break;
    }
  }
  return u;
}

void JointEstimator::estimate(double t, PoseEstimate& out) const noexcept {
  out.time = t;
  out.pose.timestamp = t;
  out.pose.person_id = 0;
  out.pose.camera_id = 0;
  for (Joint j : kAllJoints) {
    const JointFilter& f = joints_[index(j)];
    const std::size_t i = index(j);
    out.velocity[i].setZero();
    out.position_variance[i] = 0.0;
    State x;
    Covariance P;
    if (f.track == Track::Running) propagate(f, j, t, x, P);
    if (f.track != Track::Running || lost(f, t, P(0, 0))) {
      out.pose.clear(j);
      continue;
    }
    out.pose.observe(j, x.row(0).transpose(), static_cast<float>(1.0 - std::sqrt(P(0, 0)) / settings_.missing_sigma_m));
    out.velocity[i] = x.row(1).transpose();
    out.position_variance[i] = P(0, 0);
  }
}

void JointEstimator::predict(double t, const PredictionSettings& prediction, PoseEstimate& out) const noexcept {
  const double shift = prediction.shift_s;
  const double limb_time = std::min(shift, prediction.limb_horizon_s);
  const double reach = prediction.max_speed_mps * shift;
  const auto capped = [reach](const Eigen::Vector3d& d) {
    const double n = d.norm();
    return n > reach ? Eigen::Vector3d(d * (reach / n)) : d;
  };
  std::array<State, kJointCount> slow{};    // the prediction filter at t: positions, velocities
  std::array<double, kJointCount> shifted_variance{};
  std::array<bool, kJointCount> running{};
  for (Joint j : kAllJoints) {
    const JointFilter& f = joints_[index(j)];
    if (f.track != Track::Running) continue;
    State x;
    Covariance P;
    propagate(f, j, t, x, P);
    running[index(j)] = !lost(f, t, P(0, 0));  // the tracking filter decides what is missing
    // The prediction filter, whose velocity moves the joint, at t and then over the shift: its
    // position variance (F(s) P_t Fᵀ(s) + Q(s))₀₀, P_t = F(τ) P Fᵀ(τ) + Q(τ), τ = t − time.
    if (settings_.model == MotionModel::InteractingMultipleModel) {
      // The combined estimate at t moves the joint; the variance is the combined one a shift
      // later, the largest of the three axes' (the covariance is within it × identity).
      imm_predict(f, j, t - f.time, slow[index(j)], nullptr);
      State ahead;  // its variance only: the displacement is predict()'s rule below
      Eigen::Vector3d variance_ahead;
      imm_predict(f, j, t + shift - f.time, ahead, &variance_ahead);
      shifted_variance[index(j)] = variance_ahead.maxCoeff();
      continue;
    }
    const double q_slow = settings_.prediction_process_noise.of(j);
    Covariance P_t;
    time_update(settings_.model, f.slow_x, f.slow_P, q_slow, t - f.time, slow[index(j)], P_t);
    State slow_ahead;  // its variance only: the displacement is predict()'s rule below
    Covariance P_shifted;
    time_update(settings_.model, slow[index(j)], P_t, q_slow, shift, slow_ahead, P_shifted);
    shifted_variance[index(j)] = P_shifted(0, 0);
  }
  // The body's motion: the mean of the trunk joints the filter has.
  Eigen::Vector3d body_shift = Eigen::Vector3d::Zero();
  Eigen::Vector3d body_limb_time = Eigen::Vector3d::Zero();
  int trunk = 0;
  for (Joint j : {Joint::Neck, Joint::RHip, Joint::LHip}) {
    if (!running[index(j)]) continue;
    body_shift += displacement(slow[index(j)], shift);
    body_limb_time += displacement(slow[index(j)], limb_time);
    ++trunk;
  }
  if (trunk > 0) {
    body_shift /= trunk;
    body_limb_time /= trunk;
  }
  out.time = t + shift;
  out.pose.timestamp = out.time;
  out.pose.person_id = 0;
  out.pose.camera_id = 0;
  for (Joint j : kAllJoints) {
    const std::size_t i = index(j);
    out.velocity[i].setZero();
    out.position_variance[i] = 0.0;
    if (!running[i]) {
      out.pose.clear(j);
      continue;
    }
    const Eigen::Vector3d p = slow[i].row(0).transpose();
    const Eigen::Vector3d d = is_trunk(j) ? capped(body_shift) : capped(body_shift + displacement(slow[i], limb_time) - body_limb_time);
    const double sigma = std::sqrt(shifted_variance[i]);
    out.pose.observe(j, p + d, static_cast<float>(std::max(0.0, 1.0 - sigma / settings_.missing_sigma_m)));
    out.velocity[i] = slow[i].row(1).transpose();
    out.position_variance[i] = shifted_variance[i];
  }
}

const char* to_string(MotionModel model) noexcept {
  switch (model) {
    case MotionModel::ConstantVelocity: return "constant-velocity";
    case MotionModel::ConstantAcceleration: return "constant-acceleration";
    case MotionModel::InteractingMultipleModel: return "imm";
  }
  return "constant-velocity";
}

bool motion_model_from_name(const std::string& name, MotionModel& model) noexcept {
  for (MotionModel m : {MotionModel::ConstantVelocity, MotionModel::ConstantAcceleration, MotionModel::InteractingMultipleModel}) {
    if (name == to_string(m)) {
      model = m;
      return true;
    }
  }
  return false;
}

const char* to_string(EstimatorStatus status) noexcept {
  switch (status) {
    case EstimatorStatus::Ok: return "ok";
    case EstimatorStatus::UnknownCamera: return "unknown camera";
    case EstimatorStatus::BadTimestamp: return "bad timestamp";
  }
  return "ok";
}

}  // namespace sweepwatch
