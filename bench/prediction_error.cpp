// The prediction-error table of EVALUATION.md ("Prediction error"): on every bundled motion-capture
// clip, the mean and 95th-percentile joint position error (over every joint of every cycle, like
// the human-motion-prediction literature's MPJPE tables) of the pose predicted 0.1, 0.25 and 0.5 s
// ahead by zero velocity, today's constant-velocity predictor and the joint estimator, against the
// clip's own motion at that time; with exact camera frames and with the tracker simulator's
// default noise. The estimator is told each condition's camera noise (told_its_camera), as a user
// configures a camera's `noise:`. `--tune` prints the process-noise grid on the tuning clips instead.
//
//   sweepwatch_prediction_error            the table (markdown)
//   sweepwatch_prediction_error --tune     the process-noise grid: mean error at 0.25 s, tuning clips only

#include <algorithm>
#include <array>
#include <cstdio>
#include <cstring>
#include <functional>
#include <string>
#include <vector>

#include "sweepwatch/core/number_format.hpp"
#include "sweepwatch/io/source.hpp"
#include "sweepwatch/collision/collision_check.hpp"
#include "sweepwatch/prediction/constant_velocity_predictor.hpp"
#include "sweepwatch/prediction/hidden_joint_carry.hpp"
#include "sweepwatch/prediction/joint_estimator.hpp"
#include "sweepwatch/scenario/scenario.hpp"
#include "sweepwatch/sim/tracker_simulator.hpp"
#include "sweepwatch/skeleton/frame_cleaning.hpp"

namespace sweepwatch {
namespace {

constexpr std::array<double, 3> kHorizons = {0.1, 0.25, 0.5};
constexpr double kCameraRate = 27.0;
constexpr double kWarmUp_s = 0.5;  // every predictor has seen a few frames

struct Clip {
  const char* name;
  const char* file;
  bool tuning;  // process noise is tuned on these only
};
constexpr std::array<Clip, 4> kClips = {{
    {"07_01 walk", "mocap/cmu/07_01.bvh", true},
    {"79_13 mixing batter", "mocap/cmu/79_13.bvh", true},
    {"62_08 hammering", "mocap/cmu/62_08.bvh", false},
    {"131_01 start, walk, stop", "mocap/bvh11/scaled_131_01.bvh", false},
}};

// The predictors compared, each a row of the table.
enum class Method : std::uint8_t { ZeroVelocity = 0, ConstantVelocity, EstimatorCv, EstimatorCvExtrapolated, EstimatorCa, EstimatorImm };
constexpr std::array<const char*, 6> kMethodNames = {"zero velocity",
                                                     "constant velocity (today)",
                                                     "estimator, CV (limb horizon)",
                                                     "estimator, CV (pure extrapolation)",
                                                     "estimator, CA (limb horizon)",
                                                     "estimator, IMM still + CV (limb horizon)"};
constexpr std::size_t kMethods = kMethodNames.size();

struct Errors {
  std::array<std::array<std::vector<double>, kHorizons.size()>, kMethods> e;  // m
  std::size_t estimator_fallbacks = 0;  // joints the estimator had missing: held at the last frame
};

double mean(const std::vector<double>& v) {
  double s = 0.0;
  for (double x : v) s += x;
  return v.empty() ? 0.0 : s / static_cast<double>(v.size());
}
double p95(std::vector<double> v) {
  if (v.empty()) return 0.0;
  const std::size_t k = static_cast<std::size_t>(0.95 * static_cast<double>(v.size() - 1));
  std::nth_element(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(k), v.end());
  return v[k];
}

// A robot far away that occludes nothing: only the person's own body hides joints.
struct NoRobot {
  RobotModel robot = ur5();
  TaskSchedule schedule;
  NoRobot() {
    robot.T_world_base = Eigen::Translation3d(50.0, 50.0, 0.0) * Eigen::Isometry3d::Identity();
    RobotTask t;
    t.trajectory.t = {-1e5, 1e5};
    t.trajectory.q = {JointVector::Zero(), JointVector::Zero()};
    schedule = {t};
  }
};

// The tracker simulator's default camera, placed relative to the clip: 2.5 m from the mean trunk
// position along +x, 1.6 m high, looking at it at 1.0 m.
TrackerModel default_camera(const Recording& clean) {
  Eigen::Vector3d c = Eigen::Vector3d::Zero();
  for (const SkeletonFrame& f : clean.frames) c += f[Joint::Neck].position;
  c /= static_cast<double>(clean.frames.size());
  TrackerModel m;
  m.rate_hz = kCameraRate;
  m.camera_position = Eigen::Vector3d(c.x() + 2.5, c.y(), 1.6);
  m.look_at = Eigen::Vector3d(c.x(), c.y(), 1.0);
  return m;
}

// Every method's errors over `camera`'s frames against `clean`; `imm_only`: the IMM estimator's
// alone (the others' rows stay empty: --tune-imm reads no other).
Errors run(const Recording& clean, const Recording& camera, const EstimatorSettings& cv, const EstimatorSettings& ca,
           const EstimatorSettings& imm, bool imm_only = false) {
  Errors out;
  const BodyProfile profile = default_adult_profile();
  std::array<ConstantVelocityPredictor, kHorizons.size()> constant_velocity = {
      ConstantVelocityPredictor({PredictionMode::ConstantVelocity, kHorizons[0]}),
      ConstantVelocityPredictor({PredictionMode::ConstantVelocity, kHorizons[1]}),
      ConstantVelocityPredictor({PredictionMode::ConstantVelocity, kHorizons[2]})};
  HiddenJointCarry carry(CarrySettings{0.3, 0.0, true});  // the monitor's defaults, no robot to vanish near
  const CollisionChecker no_robot(0.01, {});
  JointEstimator estimator_cv(cv);
  JointEstimator estimator_ca(ca);
  JointEstimator estimator_imm(imm);
  const double t_first = clean.frames.front().timestamp;
  const double t_last = clean.frames.back().timestamp;
  std::array<Eigen::Vector3d, kJointCount> truth;
  SkeletonFrame predicted;
  PoseEstimate estimate;
  for (const SkeletonFrame& raw : camera.frames) {
    // The monitor's stages (Monitor::process): wild face points, the filter of §3.2, the carry of
    // hidden joints, the repair of §3.4. The estimator takes what the filter accepted as observed.
    const double t = raw.timestamp;
    SkeletonFrame cleaned = raw;
    (void)drop_wild_face_points(cleaned);
    if (!check_plausibility(cleaned, profile).accepted()) continue;  // the monitor drops it: nothing learns from it
    if (!imm_only) {
      (void)estimator_cv.update(cleaned);
      (void)estimator_ca.update(cleaned);
    }
    (void)estimator_imm.update(cleaned);
    (void)carry.carry(cleaned, t, no_robot);
    if (!repair(cleaned, profile).ok()) continue;
    carry.remember(cleaned, t);
    for (std::size_t h = 0; h < kHorizons.size(); ++h) {
      constant_velocity[h].predict(cleaned, t, predicted);
      const double target = t + kHorizons[h];
      if (t < t_first + kWarmUp_s || target > t_last) continue;
      joint_positions_at(clean, target, truth);
      const auto add = [&](Method m, const SkeletonFrame& pose) {
        for (Joint j : kAllJoints) {
          const bool have = pose[j].present();
          if (!have && m != Method::ZeroVelocity && m != Method::ConstantVelocity) ++out.estimator_fallbacks;
          const Eigen::Vector3d& p = have ? pose[j].position : cleaned[j].position;  // carried or repaired
          out.e[static_cast<std::size_t>(m)][h].push_back((p - truth[index(j)]).norm());
        }
      };
      add(Method::ZeroVelocity, cleaned);
      add(Method::ConstantVelocity, predicted);
      PredictionSettings p;
      p.shift_s = kHorizons[h];
      if (!imm_only) {
        estimator_cv.predict(t, p, estimate);
        add(Method::EstimatorCv, estimate.pose);
        PredictionSettings pure = p;
        pure.limb_horizon_s = kHorizons[h];
        estimator_cv.predict(t, pure, estimate);
        add(Method::EstimatorCvExtrapolated, estimate.pose);
        estimator_ca.predict(t, p, estimate);
        add(Method::EstimatorCa, estimate.pose);
      }
      estimator_imm.predict(t, p, estimate);
      add(Method::EstimatorImm, estimate.pose);
    }
  }
  return out;
}

Recording load(const Clip& c) { return read_source(std::string(SWEEPWATCH_DATA_DIR) + "/" + c.file); }

// What the predictors see.
enum class Condition : std::uint8_t {
  Exact = 0,  ///< the clip at the camera rate
  Noise,      ///< the tracker simulator's default noise and dropout, no occlusion
  Occlusion,  ///< the tracker simulator's defaults: noise, dropout, self-occlusion and wild points
};
constexpr std::array<const char*, 3> kConditionNames = {
    "Exact camera frames (the clip at 27 Hz, no noise; the estimator is told σ 1 mm)",
    "With the tracker simulator's default noise (σ 8 / 12 / 20 mm per axis for trunk / limbs / extremities, 1 % dropout, seed 1), no occlusion",
    "With the tracker simulator's defaults including self-occlusion and wild points at occlusion edges (camera 2.5 m to the side of "
    "the clip's mean position, 1.6 m high)"};

// The camera noise the estimator is told, as a user configures each camera's `noise:`: the
// tracker simulator's own σ for the noisy conditions; for exact frames, whose true noise is zero,
// 1 mm (the estimator needs σ > 0; 0.1 and 3 mm give about the same table, EVALUATION.md).
constexpr double kExactFramesSigma_m = 0.001;

EstimatorSettings told_its_camera(EstimatorSettings s, Condition c) {
  if (c == Condition::Exact) {
    s.cameras.assign(1, CameraNoise{{kExactFramesSigma_m, kExactFramesSigma_m, kExactFramesSigma_m}});
  } else {
    const TrackerModel m;
    s.cameras.assign(1, CameraNoise{{m.noise_torso_m, m.noise_limb_m, m.noise_extremity_m}});
  }
  return s;
}

Recording camera_frames(const Recording& clean, Condition c) {
  if (c == Condition::Exact) return at_camera_rate(clean, kCameraRate);
  static const NoRobot none;
  TrackerModel m = default_camera(clean);
  m.occlusion = c == Condition::Occlusion;
  return simulate_tracker(clean, none.robot, none.schedule, m);
}

EstimatorSettings with_q(MotionModel model, const PerJointClass& q) {
  EstimatorSettings s;
  s.model = model;
  s.prediction_process_noise = q;
  return s;
}

// The tuning clips, each exact and with noise.
struct TuningCase {
  Recording clean;
  Recording camera;
  Condition condition;
};
std::vector<TuningCase> tuning_cases() {
  std::vector<TuningCase> cases;
  for (const Clip& c : kClips)
    if (c.tuning)
      for (Condition condition : {Condition::Exact, Condition::Noise}) {
        Recording clean = load(c);
        Recording camera = camera_frames(clean, condition);
        cases.push_back({std::move(clean), std::move(camera), condition});
      }
  return cases;
}

// The grid of the prediction filter's process noise, on the tuning clips only. Objective: the mean
// error at 0.25 s, each tuning clip and each of the exact and the noisy condition weighing the same.
void tune() {
  const std::vector<TuningCase> cases = tuning_cases();
  std::printf("model q_trunk q_limb q_extremity objective_mm exact_mm noise_mm (mean error at 0.25 s over the tuning clips)\n");
  for (MotionModel model : {MotionModel::ConstantVelocity, MotionModel::ConstantAcceleration}) {
    const std::vector<double> base = model == MotionModel::ConstantVelocity ? std::vector<double>{1e-5, 1e-4, 1e-3, 0.01, 0.1, 1}
                                                                             : std::vector<double>{0.01, 0.1, 1, 10, 100, 1000};
    const std::size_t method = static_cast<std::size_t>(model == MotionModel::ConstantVelocity ? Method::EstimatorCv : Method::EstimatorCa);
    for (double q : base)
      for (double limb : {0.1, 1.0, 10.0})
        for (double extremity : {0.1, 1.0, 10.0}) {
          const PerJointClass pq{q, q * limb, q * extremity};
          std::array<double, 2> by_condition{};  // exact, noise: mean of the clips' means
          for (std::size_t i = 0; i < cases.size(); ++i) {
            const Errors e = run(cases[i].clean, cases[i].camera, told_its_camera(with_q(MotionModel::ConstantVelocity, pq), cases[i].condition),
                                 told_its_camera(with_q(MotionModel::ConstantAcceleration, pq), cases[i].condition),
                                 told_its_camera(with_q(MotionModel::InteractingMultipleModel, EstimatorSettings{}.prediction_process_noise),
                                                 cases[i].condition));
            by_condition[i % 2] += mean(e.e[method][1]) / static_cast<double>(cases.size() / 2);
          }
          std::printf("%s %s %s %s %s %s %s\n", model == MotionModel::ConstantVelocity ? "cv" : "ca", format_shortest(pq.torso).c_str(),
                      format_shortest(pq.limb).c_str(), format_shortest(pq.extremity).c_str(),
                      format_fixed((by_condition[0] + by_condition[1]) / 2 * 1000, 1).c_str(), format_fixed(by_condition[0] * 1000, 1).c_str(),
                      format_fixed(by_condition[1] * 1000, 1).c_str());
        }
  }
}

// The IMM's grid (`--tune-imm`): its moving model's process noise (a multiple of the prediction
// filter's), the still model's (alike for every joint class) and the mode sojourn time. Same objective.
void tune_imm() {
  const std::vector<TuningCase> cases = tuning_cases();
  std::printf("q_moving_scale q_still sojourn_s objective_mm exact_mm noise_mm (mean error at 0.25 s over the tuning clips)\n");
  const PerJointClass cv_q = EstimatorSettings{}.prediction_process_noise;
  for (double scale : {0.1, 1.0, 10.0, 100.0})
    for (double q : {1e-5, 1e-4, 1e-3, 1e-2})
      for (double sojourn : {0.25, 1.0, 4.0}) {
        EstimatorSettings imm;
        imm.model = MotionModel::InteractingMultipleModel;
        imm.moving_process_noise = PerJointClass{cv_q.torso * scale, cv_q.limb * scale, cv_q.extremity * scale};
        imm.stationary_process_noise = PerJointClass{q, q, q};
        imm.mode_sojourn_s = sojourn;
        std::array<double, 2> by_condition{};
        for (std::size_t i = 0; i < cases.size(); ++i) {
          const EstimatorSettings told = told_its_camera(imm, cases[i].condition);
          const Errors e = run(cases[i].clean, cases[i].camera, told, told, told, /*imm_only=*/true);
          by_condition[i % 2] += mean(e.e[static_cast<std::size_t>(Method::EstimatorImm)][1]) / static_cast<double>(cases.size() / 2);
        }
        std::printf("%s %s %s %s %s %s\n", format_shortest(scale).c_str(), format_shortest(q).c_str(), format_shortest(sojourn).c_str(),
                    format_fixed((by_condition[0] + by_condition[1]) / 2 * 1000, 1).c_str(), format_fixed(by_condition[0] * 1000, 1).c_str(),
                    format_fixed(by_condition[1] * 1000, 1).c_str());
      }
}

// The constant-acceleration model's process noise (jerk, m²/s⁵), from `--tune`.
constexpr PerJointClass kConstantAccelerationProcessNoise{0.01, 0.01, 0.01};

void table() {
  const EstimatorSettings cv = with_q(MotionModel::ConstantVelocity, EstimatorSettings{}.prediction_process_noise);
  EstimatorSettings ca = with_q(MotionModel::ConstantAcceleration, kConstantAccelerationProcessNoise);
  const EstimatorSettings imm = with_q(MotionModel::InteractingMultipleModel, EstimatorSettings{}.prediction_process_noise);  // its defaults
  for (Condition condition : {Condition::Exact, Condition::Noise, Condition::Occlusion}) {
    std::printf("\n%s:\n\n", kConditionNames[static_cast<std::size_t>(condition)]);
    std::printf("| clip | predictor | mean 0.1 s | p95 0.1 s | mean 0.25 s | p95 0.25 s | mean 0.5 s | p95 0.5 s |\n");
    std::printf("|---|---|---:|---:|---:|---:|---:|---:|\n");
    Errors pooled;
    for (const Clip& c : kClips) {
      const Recording clean = load(c);
      const Errors e = run(clean, camera_frames(clean, condition), told_its_camera(cv, condition), told_its_camera(ca, condition),
                           told_its_camera(imm, condition));
      for (std::size_t m = 0; m < kMethods; ++m) {
        std::printf("| %s%s | %s |", c.name, c.tuning ? " (tuning)" : "", kMethodNames[m]);
        for (std::size_t h = 0; h < kHorizons.size(); ++h) {
          std::printf(" %s | %s |", format_fixed(mean(e.e[m][h]) * 1000, 1).c_str(), format_fixed(p95(e.e[m][h]) * 1000, 1).c_str());
          pooled.e[m][h].insert(pooled.e[m][h].end(), e.e[m][h].begin(), e.e[m][h].end());
        }
        std::printf("\n");
      }
      pooled.estimator_fallbacks += e.estimator_fallbacks;
    }
    for (std::size_t m = 0; m < kMethods; ++m) {
      std::printf("| **all clips** | %s |", kMethodNames[m]);
      for (std::size_t h = 0; h < kHorizons.size(); ++h)
        std::printf(" %s | %s |", format_fixed(mean(pooled.e[m][h]) * 1000, 1).c_str(), format_fixed(p95(pooled.e[m][h]) * 1000, 1).c_str());
      std::printf("\n");
    }
    std::printf("\nmm; %zu joint predictions in all (per predictor and horizon); the four estimator rows had %zu joint predictions "
                "missing (held at the last frame instead).\n",
                pooled.e[0][1].size(), pooled.estimator_fallbacks);
  }
}

}  // namespace
}  // namespace sweepwatch

int main(int argc, char** argv) {
  try {
    if (argc > 1 && std::strcmp(argv[1], "--tune") == 0) {
      sweepwatch::tune();
    } else if (argc > 1 && std::strcmp(argv[1], "--tune-imm") == 0) {
      sweepwatch::tune_imm();
    } else {
      sweepwatch::table();
    }
  } catch (const std::exception& e) {
    std::fprintf(stderr, "error: %s\n", e.what());
    return 2;
  }
  return 0;
}
