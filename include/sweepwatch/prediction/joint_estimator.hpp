#pragma once
/// \file
/// The per-joint state estimator (issue 13, beyond the paper: docs/DESIGN.md, "Joint estimator"):
/// one Kalman filter per joint that fuses the accepted frames of any number of cameras, each
/// measurement at its own timestamp with its own noise, and answers at the monitor's cycle time
/// with positions, velocities and their uncertainty, and with the pose predicted a shift ahead.
///
/// Model (per joint, per axis x, y, z, the three axes independent and alike): the state is
/// position, velocity and, for the constant-acceleration model, acceleration; the motion is a
/// continuous white-noise acceleration (constant velocity) or white-noise jerk (constant
/// acceleration, "Wiener process acceleration") model of spectral density q (Bar-Shalom, Li,
/// Kirubarajan, "Estimation with Applications to Tracking and Navigation", 2001, §6.2.2 and
/// §6.2.3). Every measurement is the joint's position with isotropic noise σ² / c: σ by joint
/// class and camera, c the tracker's confidence (clamped from below). Because R and Q are
/// isotropic, the three axes share one covariance matrix P (3×3 over the derivatives).
///
/// The interacting multiple model (MotionModel::InteractingMultipleModel) tracks as constant
/// velocity and predicts from an IMM (Blom, Bar-Shalom, "The interacting multiple model algorithm
/// for systems with Markovian switching coefficients", IEEE TAC 33(8), 1988; Bar-Shalom, Li,
/// Kirubarajan 2001, §11.6.6) of two models per joint and axis: constant position (a random walk of
/// small density) and constant velocity; a still joint's predicted velocity shrinks toward zero, a
/// moving one keeps its velocity (docs/DESIGN.md, "Joint estimator").

#include <array>
#include <cstdint>
#include <limits>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "sweepwatch/prediction/prediction_settings.hpp"
#include "sweepwatch/skeleton/skeleton_frame.hpp"

namespace sweepwatch {

/// The motion model of every joint's filter.
enum class MotionModel : std::uint8_t {
  ConstantVelocity = 0,  ///< state position, velocity; white-noise acceleration of density q (m²/s³)
  ConstantAcceleration,  ///< state position, velocity, acceleration; white-noise jerk of density q (m²/s⁵)
  /// Tracking as ConstantVelocity; the prediction from an IMM per joint and axis of a constant
  /// position model (stationary_process_noise) and a constant velocity one (moving_process_noise).
  InteractingMultipleModel,
};

/// "constant-velocity", "constant-acceleration", "imm" (the settings' names).
[[nodiscard]] const char* to_string(MotionModel model) noexcept;
/// The model of that name; false when the name is unknown.
[[nodiscard]] bool motion_model_from_name(const std::string& name, MotionModel& model) noexcept;

/// Which noise class a joint belongs to (as the tracker simulator's noise classes).
enum class JointNoiseClass : std::uint8_t {
  Torso = 0,  ///< neck, hips
  Limb,       ///< shoulders, elbows, knees
  Extremity,  ///< wrists, ankles, nose, eyes, ears
};

[[nodiscard]] JointNoiseClass noise_class(Joint j) noexcept;

/// One value per joint noise class.
struct PerJointClass {
  double torso = 0.0;
  double limb = 0.0;
  double extremity = 0.0;
  [[nodiscard]] double of(Joint j) const noexcept;
};

/// One camera's measurement noise: the per-axis standard deviation of a joint's position at
/// confidence 1, m (the tracker simulator's defaults).
struct CameraNoise {
  PerJointClass sigma_m{0.008, 0.012, 0.020};
};

struct EstimatorSettings {
  MotionModel model = MotionModel::ConstantVelocity;
  /// Spectral density q of the process noise of the tracking filter, per joint class: m²/s³
  /// (constant velocity) or m²/s⁵ (constant acceleration). It decides the estimate at the cycle's
  /// time, the gate and the coasting.
  PerJointClass process_noise{1.0, 4.0, 8.0};
  /// The same for the prediction filter: a second filter per joint, fed the measurements the
  /// tracking filter accepted, whose velocity (and acceleration) predict() extrapolates. Far
  /// smaller than the tracking filter's: over a quarter of a second, a velocity averaged over a
  /// longer window predicts better than the newest one, as long as the person keeps moving as
  /// before (tuned on the 07_01 and 79_13 clips, EVALUATION.md, "Prediction error"; the tracking
  /// filter at such a q lags the joints by centimetres).
  PerJointClass prediction_process_noise{1e-4, 1e-3, 1e-3};
  /// Manoeuvre detection of the prediction filter (a person who starts, stops or turns is no
  /// longer the average of the last seconds): its normalized innovation squared, averaged
  /// exponentially, ε ← m·ε + (1 − m)·NIS, restarts it from the tracking filter when ε exceeds
  /// manoeuvre_nis. Not tuned: m = 0.8 averages about (1 + m)/(1 − m) = 9 measurements, and 5.2 is
  /// the 99 % point of χ² with 9·3 = 27 degrees of freedom (46.96) divided by 9 — a filter that
  /// fits its measurements crosses it on 1 % of them.
  double manoeuvre_memory = 0.8;
  double manoeuvre_nis = 5.2;
  /// InteractingMultipleModel only (its prediction; tracking stays process_noise's constant
  /// velocity). The constant velocity model's process noise, m²/s³ per joint class, and the
  /// constant position model's, m²/s (white-noise velocity: the position a random walk). Chosen
  /// so that the two models differ: the still model far surer of a joint's next position than the
  /// moving one (with the still model's q at 1e-3, a random walk of 6 mm per frame, a still joint's
  /// probability of the still model stayed at 0.17–0.33: the mode no longer told still from
  /// moving; JointEstimatorImm's still neck, docs/DESIGN.md 6.9). From
  /// `sweepwatch_prediction_error --tune-imm`, the best of the grid with the still model at 1e-5:
  /// 76.2 mm against the grid's best 73.9 (still 1e-3) and the prediction filter's 83.1.
  PerJointClass moving_process_noise{1e-3, 1e-2, 1e-2};
  PerJointClass stationary_process_noise{1e-5, 1e-5, 1e-5};
  /// The mean time the motion of a joint's axis stays in one model before it switches: a
  /// continuous-time two-state Markov chain, switching with probability (1 − e^(−2τ/T)) / 2 over τ.
  double mode_sojourn_s = 1.0;
  /// A fresh joint's probability of the constant position model.
  double initial_stationary_probability = 0.5;
  /// One entry per camera id 0, 1, ...; a frame of any other camera is rejected (counted).
  std::vector<CameraNoise> cameras = std::vector<CameraNoise>(1);
  /// The tracker's confidence c scales a measurement's variance to σ² / max(c, min_confidence).
  double min_confidence = 0.2;
  /// Mahalanobis gate on the normalized innovation squared, χ² with 3 degrees of freedom:
  /// 16.27 rejects 0.1 % of consistent measurements.
  double gate_chi2 = 16.27;
  /// A joint whose position standard deviation (per axis) exceeds this, or that no measurement
  /// has updated for longer than max_coast_s, is reported missing, and its next measurement starts
  /// it afresh. The time bound is the carry's (CarrySettings::hidden_s): with the tuned, small
  /// process noise the variance alone would let a hidden joint coast for seconds.
  double missing_sigma_m = 0.10;
  double max_coast_s = 0.3;
  /// A measurement older than the joint's newest measurement by more than this is rejected
  /// (counted, `too_old`); a younger one is put in its place in time and the joint's later
  /// measurements are filtered again after it (exact: see JointEstimator::update).
  double max_lag_s = 0.2;
  /// Measurements kept per joint (with the filter after each) for that re-filtering. A late
  /// measurement older than every kept one and than the newest forgotten one is rejected as too
  /// old. Enough for max_lag_s at the cameras' summed rate: 48 covers 0.2 s of three 60 Hz
  /// cameras with room to spare.
  std::uint16_t history_per_joint = 48;
  /// Prior standard deviation of a fresh joint's velocity (m/s) and acceleration (m/s²): the
  /// spread two first measurements may disagree by (over their time apart) and still start it.
  double initial_velocity_sigma_mps = 1.5;
  double initial_acceleration_sigma_mps2 = 10.0;
  /// A joint whose measurements were gated this many times in a row (from any cameras), or too old
  /// this many times in a row (counted apart: a too-old one is outside the filter's time order), is
  /// started afresh from the last of them: the estimate, not the cameras, is taken to be wrong (it
  /// may have locked onto a wild point, or a timestamp far ahead moved it off the clock).
  std::uint8_t restart_after_rejections = 3;
};

/// Outcome of one frame (status of the frame as a whole).
enum class [[nodiscard]] EstimatorStatus : std::uint8_t {
  Ok = 0,         ///< the frame's joints were judged one by one (see FrameUpdate's counts)
  UnknownCamera,  ///< camera_id has no entry in EstimatorSettings::cameras: nothing used
  BadTimestamp,   ///< the timestamp is not finite: nothing used
};

/// "ok", "unknown camera", "bad timestamp" (the events file's names).
[[nodiscard]] const char* to_string(EstimatorStatus status) noexcept;

/// What one frame did to the estimate.
struct [[nodiscard]] FrameUpdate {
  EstimatorStatus status = EstimatorStatus::Ok;
  std::uint8_t accepted = 0;  ///< measurements that updated a running joint
  std::uint8_t started = 0;   ///< measurements that started (or confirmed the start of) a joint
  std::uint8_t gated = 0;     ///< wild points: outside the Mahalanobis gate
  std::uint8_t rejected = 0;  ///< non-finite positions, or older than max_lag_s
  /// Bit index(j) set when this frame's measurement of joint j was accepted or started it: where
  /// the frame saw j is where the estimate of j now is (the monitor's carry remembers only those).
  std::uint32_t measured = 0;
  [[nodiscard]] bool measured_joint(Joint j) const noexcept { return (measured >> index(j) & 1U) != 0; }
};

/// Counts per camera since construction or reset().
struct CameraCounts {
  std::uint64_t frames = 0;
  std::uint64_t bad_timestamps = 0;
  std::uint64_t accepted = 0;
  std::uint64_t started = 0;
  std::uint64_t gated = 0;
  std::uint64_t non_finite = 0;
  std::uint64_t too_old = 0;
  std::array<std::uint32_t, kJointCount> gated_by_joint{};
};

/// The estimate at one time.
struct PoseEstimate {
  double time = 0.0;
  /// Observed (confidence 1 − σ / missing_sigma_m) where the joint is running within the
  /// bound, Missing (NaN) elsewhere. timestamp = time.
  SkeletonFrame pose;
  std::array<Eigen::Vector3d, kJointCount> velocity{};
  /// Per-axis position variance, m²: the position covariance is this × identity (zero where missing).
  std::array<double, kJointCount> position_variance{};
};

/// The estimator of one person. Construction allocates (the per-camera counts, the kept
/// measurements); update(), estimate() and predict() allocate nothing and throw nothing.
class JointEstimator {
 public:
  /// Throws std::invalid_argument for settings out of their domain (no camera, a σ or q that is not
  /// > 0, a gate or bound that is not > 0).
  explicit JointEstimator(EstimatorSettings settings);

  /// Takes one camera frame (already judged by the plausibility filter of §3.2): every Observed
  /// joint is a measurement at frame.timestamp from camera frame.camera_id.
  /// Measurements may arrive out of time order (a late camera): each joint's filter is then the
  /// same, bit for bit, as if its measurements (equal times in order of arrival) had come in time
  /// order — a late one is filtered from the kept filter just before its time and the joint's
  /// later measurements are filtered again after it (reprocessing: exact for any lag, where the
  /// closed-form out-of-sequence updates, e.g. Bar-Shalom, IEEE TAES 38(3), 2002, are exact for
  /// one lag of a linear filter, and this filter gates and restarts). Within max_lag_s and
  /// history_per_joint; the counts are of each measurement's outcome when it arrived (a
  /// re-filtered one keeps its count).
  FrameUpdate update(const SkeletonFrame& frame) noexcept;

  /// The estimate at time t (normally the monitor cycle's time), without changing the filter.
  void estimate(double t, PoseEstimate& out) const noexcept;

  /// The pose predicted prediction.shift_s after t, without changing the filter: from the
  /// prediction filter's position at t, the body (mean of neck and hips) continues its estimated
  /// motion for the whole shift, each other joint its own motion relative to the body for at most
  /// prediction.limb_horizon_s (as the constant-velocity predictor, with the prediction filter's
  /// velocities); displacements capped at max_speed_mps · shift_s. The joints are those estimate(t)
  /// reports (the tracking filter decides what is missing).
  /// The variance is the prediction filter's (whose velocity moves the joint), propagated to t and
  /// over the shift (Thrun et al., Probabilistic Robotics, 2005, §3.2.1, Table 3.1, lines 2–3).
  /// out.time = t + shift_s.
  void predict(double t, const PredictionSettings& prediction, PoseEstimate& out) const noexcept;

  /// Forgets every joint and every count.
  void reset() noexcept;

  [[nodiscard]] const CameraCounts& counts(std::uint32_t camera_id) const noexcept { return counts_[camera_id]; }
  [[nodiscard]] std::size_t camera_count() const noexcept { return counts_.size(); }
  [[nodiscard]] std::uint64_t unknown_camera_frames() const noexcept { return unknown_camera_frames_; }
  [[nodiscard]] const EstimatorSettings& settings() const noexcept { return settings_; }

  using State = Eigen::Matrix3d;       ///< rows: position, velocity, acceleration; columns: x, y, z
  using Covariance = Eigen::Matrix3d;  ///< over position, velocity, acceleration; the same for every axis

  /// The IMM's two models on one axis of one joint (InteractingMultipleModel).
  struct AxisModes {
    Eigen::Vector2d moving_x = Eigen::Vector2d::Zero();  ///< constant velocity: position, velocity
    Eigen::Matrix2d moving_P = Eigen::Matrix2d::Zero();
    double still_x = 0.0;  ///< constant position: position (its velocity is zero, exactly)
    double still_P = 0.0;
    double still_probability = 0.5;  ///< μ of the constant position model; the other's is 1 − μ
  };
  /// Joint j's IMM after its newest measurement (x, y, z; meaningful while the joint is running
  /// with MotionModel::InteractingMultipleModel).
  [[nodiscard]] const std::array<AxisModes, 3>& modes(Joint j) const noexcept { return joints_[index(j)].modes; }

 private:
  enum class Track : std::uint8_t { Empty = 0, Tentative, Running };
  struct JointFilter {
    Track track = Track::Empty;
    double time = 0.0;  ///< of x and P (Running), of the tentative measurement (Tentative)
    State x = State::Zero();
    Covariance P = Covariance::Zero();
    State slow_x = State::Zero();  ///< the prediction filter: prediction_process_noise
    Covariance slow_P = Covariance::Zero();
    double slow_nis = 3.0;  ///< averaged normalized innovation squared of the prediction filter
    std::array<AxisModes, 3> modes{};  ///< the prediction's IMM (InteractingMultipleModel) instead of slow_x, slow_P
    std::uint8_t rejected_in_a_row = 0;
  };

  /// One kept measurement of a joint and the joint's filter right after it.
  struct KeptMeasurement {
    double time = -std::numeric_limits<double>::infinity();
    Eigen::Vector3d z = Eigen::Vector3d::Zero();
    double r = 0.0;
    JointFilter after;
  };
  /// A joint's measurements in history_: a ring of history_per_joint + 1 slots from `first`.
  /// Position 0 stands for every forgotten measurement (the newest forgotten one's time, the
  /// filter after all of them: an empty one at first), positions 1..size are the kept ones in time
  /// order. Forgetting the oldest kept one moves `first`, copying nothing.
  struct JointHistory {
    std::size_t first = 0;
    std::size_t size = 0;
    std::uint8_t too_old_in_a_row = 0;
  };

  [[nodiscard]] double measurement_variance(Joint j, const JointState& s, std::uint32_t camera) const noexcept;
  /// Which of update()'s counts a measurement goes to.
  enum class Outcome : std::uint8_t { Accepted, Started, Gated, TooOld };
  [[nodiscard]] bool lost(const JointFilter& f, double t, double position_variance) const noexcept;
  /// One measurement at t >= f.time (the filter's own time): the Kalman step.
  [[nodiscard]] Outcome measure(JointFilter& f, Joint j, const Eigen::Vector3d& z, double r, double t) const noexcept;
  /// One measurement in its place among the joint's kept ones (update()'s reprocessing).
  [[nodiscard]] Outcome take(Joint j, const Eigen::Vector3d& z, double r, double t) noexcept;
  /// Filters joint j's kept measurements from position `from` on again, each after the one before.
  void refilter(Joint j, std::size_t from) noexcept;
  /// Position k (0: the forgotten ones, 1..size: the kept ones) of joint j's ring.
  [[nodiscard]] KeptMeasurement& kept(Joint j, std::size_t k) noexcept;
  void propagate(const JointFilter& f, Joint j, double t, State& x, Covariance& P) const noexcept;
  /// The IMM's prediction filter takes measurement z of variance r at f.time + tau (one IMM cycle per axis).
  void imm_update(JointFilter& f, Joint j, const Eigen::Vector3d& z, double r, double tau) const noexcept;
  /// The IMM's combined estimate tau after f.time without a measurement: positions and velocities
  /// into x (rows 0, 1), each axis's position variance into *variance when it is given.
  void imm_predict(const JointFilter& f, Joint j, double tau, State& x, Eigen::Vector3d* variance) const noexcept;

  EstimatorSettings settings_;
  std::array<JointFilter, kJointCount> joints_{};  ///< each joint's filter after its newest measurement
  std::array<JointHistory, kJointCount> histories_{};
  std::vector<KeptMeasurement> history_;  ///< kJointCount × (history_per_joint + 1), allocated at construction
  std::vector<CameraCounts> counts_;
  std::uint64_t unknown_camera_frames_ = 0;
};

}  // namespace sweepwatch
