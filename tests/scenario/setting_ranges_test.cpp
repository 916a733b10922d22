// Every setting that bears on safety has a documented range and is refused outside it, naming
// the file, line and field (issue 16: `stale_timeout: 1e300` held `clear` through a 5 s gap,
// `robot.margin: 10` took 6.6 GB, `camera_rate: 3e38` and `start_time: 1e15` never finished).

#include <cmath>
#include <limits>
#include <ostream>
#include <string>

#include <gtest/gtest.h>

#include "sweepwatch/core/input_error.hpp"
#include "sweepwatch/monitor/setting_ranges.hpp"
#include "sweepwatch/scenario/replay.hpp"
#include "sweepwatch/scenario/scenario.hpp"

#include "test_support.hpp"

namespace sweepwatch {
namespace {

// A small scenario: the real CMU walk beside a UR5 holding still. `human_extra`, `robot_extra`
// and `monitor_block` are spliced in as YAML lines; the line numbers below follow this layout.
std::string scenario_text(const std::string& human_extra, const std::string& robot_extra, const std::string& monitor_block) {
  return "sweepwatch_scenario: 1\n"                                                          // 1
         "human:\n"                                                                          // 2
         "  source: " + test::data_file("mocap/cmu/07_01.bvh").string() + "\n"               // 3
         "  camera_rate: 27\n"                                                               // 4
         + human_extra +                                                                     // 5
         "robot:\n"
         "  model: ur5\n"
         "  base: {xyz: [1.5, 0.0, 0.8]}\n"
         + robot_extra +
         "  tasks:\n"
         "    - hold: [0, -1.57, 0, -1.57, 0, 0]\n"
         "      duration: 2\n"
         + monitor_block;
}

struct Refusal {
  const char* name;
  std::string human_extra, robot_extra, monitor_block;
  std::size_t line;   // where the bad value stands
  const char* field;  // what the message names
  const char* words;  // the range, as the message says it
};

void PrintTo(const Refusal& r, std::ostream* os) { *os << r.name; }

std::string refusal_of(const Refusal& r) {
  const test::TempDir dir;
  test::write_file(dir / "s.yaml", scenario_text(r.human_extra, r.robot_extra, r.monitor_block));
  try {
    (void)load_scenario(dir / "s.yaml");
  } catch (const InputError& e) {
    return e.what();
  }
  return "(accepted)";
}

class SettingOutOfRange : public ::testing::TestWithParam<Refusal> {};

TEST_P(SettingOutOfRange, IsRefusedNamingFileLineAndField) {
  const Refusal& r = GetParam();
  const std::string message = refusal_of(r);
  EXPECT_NE(message.find("s.yaml:" + std::to_string(r.line) + ": " + r.field + ": "), std::string::npos) << message;
  EXPECT_NE(message.find(r.words), std::string::npos) << message;
}

// Line 5 is the spliced human line; with none, the robot's spliced line is line 8 and the monitor
// block's first key line 12.
INSTANTIATE_TEST_SUITE_P(
    Scenario, SettingOutOfRange,
    ::testing::Values(
        Refusal{"stale_timeout_1e300", "", "", "monitor:\n  stale_timeout: 1e300\n", 12, "monitor.stale_timeout", "<= 0.5 s"},
        Refusal{"stale_timeout_zero", "", "", "monitor:\n  stale_timeout: 0\n", 12, "monitor.stale_timeout", "must be > 0"},
        // 0.3 s is inside the absolute range but 8 periods at 27 Hz.
        Refusal{"stale_timeout_8_periods", "", "", "monitor:\n  stale_timeout: 0.3\n", 12, "monitor.stale_timeout",
                "at most 5 camera periods"},
        Refusal{"safety_margin_1m", "", "", "monitor:\n  safety_margin: 1\n", 12, "monitor.safety_margin", "[0, 0.1] m"},
        Refusal{"stop_horizon_was_replaced", "", "", "monitor:\n  stop_horizon: 0.3\n", 12, "monitor.stop_horizon",
                "replaced by the graded reaction"},
        Refusal{"resume_after_an_hour", "", "", "monitor:\n  reaction: {resume_after: 3600}\n", 12, "monitor.reaction.resume_after",
                "[0, 10] s"},
        Refusal{"stopping_time_an_hour", "", "  stopping: {time: 3600, distance: 0.5, reference_speed: 2}\n", "", 8,
                "robot.stopping.time", "<= 5 s"},
        Refusal{"stopping_without_distance", "", "  stopping: {time: 0.3, reference_speed: 2}\n", "", 8, "robot.stopping.distance",
                "missing"},
        Refusal{"prediction_shift_1e9", "", "", "monitor:\n  prediction_shift: 1e9\n", 12, "monitor.prediction_shift", "<= 2 s"},
        Refusal{"prediction_speed_light", "", "", "monitor:\n  max_prediction_speed: 3e8\n", 12, "monitor.max_prediction_speed",
                "<= 5 m/s"},
        Refusal{"grid_1m", "", "", "monitor:\n  grid: 1\n", 12, "monitor.grid", "[0.005, 0.05] m"},
        Refusal{"carry_hidden_hour", "", "", "monitor:\n  carry_hidden: 3600\n", 12, "monitor.carry_hidden", "[0, 2] s"},
        Refusal{"start_time_1e15", "  start_time: 1e15\n", "", "", 5, "human.start_time", "[-1e+06, 1e+06] s"},
        Refusal{"tracker_dropout_above_one", "  tracker: {dropout: 1.5}\n", "", "", 5, "human.tracker.dropout", "[0, 1]"},
        Refusal{"tracker_noise_metres", "  tracker: {noise_limb: 3}\n", "", "", 5, "human.tracker.noise_limb", "[0, 0.5] m"},
        Refusal{"robot_margin_10m", "", "  margin: 10\n", "", 8, "robot.margin", "[0, 0.3] m"},
        Refusal{"camera_latency_negative", "  cameras:\n    - {latency: -0.1}\n", "", "", 6, "human.cameras[0].latency", "[0, 0.5] s"},
        Refusal{"camera_rate_1000", "  cameras:\n    - {}\n    - {rate: 1000}\n", "", "", 7, "human.cameras[1].rate", "[10, 240] Hz"},
        Refusal{"camera_noise_metres", "  cameras:\n    - {noise_torso: 2}\n", "", "", 6, "human.cameras[0].noise_torso", "[0, 0.5] m"},
        Refusal{"source_noise_metres", "  noise: {limb: 3}\n", "", "", 5, "human.noise.limb", "<= 0.5 m"},
        Refusal{"source_noise_zero", "  noise: {torso: 0}\n", "", "", 5, "human.noise.torso", "must be > 0"},
        Refusal{"source_noise_with_a_tracker", "  tracker: {}\n  noise: {limb: 0.002}\n", "", "", 6, "human.noise",
                "the recording's own noise"},
        Refusal{"tracker_noise_zero_with_the_estimator", "  tracker: {noise_limb: 0}\n", "", "monitor:\n  prediction: estimator\n", 5,
                "human.tracker.noise_limb", "must be > 0 with monitor.prediction: estimator"},
        Refusal{"camera_noise_zero_with_the_estimator", "  cameras:\n    - {}\n    - {noise_extremity: 0}\n", "",
                "monitor:\n  prediction: estimator\n", 7, "human.cameras[1].noise_extremity", "must be > 0 with monitor.prediction: estimator"},
        Refusal{"estimator_model_unknown", "", "", "monitor:\n  estimator_model: kalman\n", 12, "monitor.estimator_model",
                "expected constant-velocity, constant-acceleration or imm"},
        Refusal{"plausibility_unknown", "", "", "monitor:\n  plausibility: per-limb\n", 12, "monitor.plausibility",
                "expected whole-frame or per-joint"},
        Refusal{"plausibility_not_a_name", "", "", "monitor:\n  plausibility: [per-joint]\n", 12, "monitor.plausibility",
                "whole-frame or per-joint"},
        // Nothing would read it: the monitor predicts without the estimator (review 12, #9).
        Refusal{"estimator_model_without_the_estimator", "", "", "monitor:\n  estimator_model: imm\n", 12, "monitor.estimator_model",
                "does not predict with the estimator"},
        Refusal{"estimator_model_with_constant_velocity", "", "", "monitor:\n  prediction: constant-velocity\n  estimator_model: imm\n", 13,
                "monitor.estimator_model", "set monitor.prediction: estimator"},
        Refusal{"tracker_and_cameras", "  tracker: {}\n  cameras:\n    - {}\n", "", "", 7, "human.cameras", "not both"},
        Refusal{"cameras_not_a_list", "  cameras: 3\n", "", "", 5, "human.cameras", "expected a list"},
        Refusal{"several_cameras_without_the_estimator", "  cameras:\n    - {}\n    - {seed: 2}\n", "", "", 6, "human.cameras",
                "monitor.prediction: estimator"},
        Refusal{"uncertainty_sigmas_10", "", "", "monitor:\n  uncertainty_sigmas: 10\n", 12, "monitor.uncertainty_sigmas", "[0, 5]"},
        Refusal{"uncertainty_margin_1m", "", "", "monitor:\n  max_uncertainty_margin: 1\n", 12, "monitor.max_uncertainty_margin",
                "[0, 0.1] m"}),
    [](const ::testing::TestParamInfo<Refusal>& p) { return std::string(p.param.name); });

TEST(SettingRanges, SeveralCamerasAreReadAndSimulated) {
  // Two cameras, the second later, out of phase, faster and noisier: each entry's fields reach its
  // TrackerModel, and the deliveries are what the simulator makes of those models.
  const test::TempDir dir;
  test::write_file(dir / "s.yaml", scenario_text("  cameras:\n"
                                                 "    - {camera: [2.5, 0.0, 1.6], seed: 3}\n"
                                                 "    - {camera: [-2.0, 1.0, 2.2], look_at: [0, 0, 1], rate: 30, latency: 0.04,\n"
                                                 "       start_offset: 0.01, noise_limb: 0.03, dropout: 0, occlusion: false, seed: 4}\n",
                                                 "", "monitor:\n  prediction: estimator\n"));
  const Scenario s = load_scenario(dir / "s.yaml");
  ASSERT_EQ(s.cameras.size(), 2U);
  EXPECT_EQ(s.cameras[0].camera_id, 0U);
  EXPECT_EQ(s.cameras[0].rate_hz, 27.0);  // human.camera_rate
  EXPECT_EQ(s.cameras[0].seed, 3U);
  EXPECT_EQ(s.cameras[1].camera_id, 1U);
  EXPECT_EQ(s.cameras[1].rate_hz, 30.0);
  EXPECT_EQ(s.cameras[1].latency_s, 0.04);
  EXPECT_EQ(s.cameras[1].start_offset_s, 0.01);
  EXPECT_EQ(s.cameras[1].noise_limb_m, 0.03);
  EXPECT_EQ(s.cameras[1].dropout_probability, 0.0);
  EXPECT_FALSE(s.cameras[1].occlusion);
  EXPECT_EQ(s.cameras[1].camera_position, Eigen::Vector3d(-2.0, 1.0, 2.2));
  EXPECT_FALSE(s.tracker.has_value());
  const std::vector<CameraDelivery> expected = simulate_cameras(s.human, s.robot, s.schedule, s.cameras);
  ASSERT_EQ(s.camera_deliveries.size(), expected.size());
  std::size_t from_0 = 0;
  for (std::size_t i = 0; i < expected.size(); ++i) {
    EXPECT_EQ(s.camera_deliveries[i].arrival_s, expected[i].arrival_s);
    EXPECT_EQ(s.camera_deliveries[i].frame.camera_id, expected[i].frame.camera_id);
    from_0 += expected[i].frame.camera_id == 0 ? 1 : 0;
  }
  EXPECT_EQ(s.camera.frames.size(), from_0);  // the monitor's one stream: camera 0
  ASSERT_EQ(s.camera_stats.size(), 2U);
  EXPECT_EQ(s.camera_stats[1].joints_dropped, 0U);
  // The estimator knows each camera's noise: camera 1's limbs 3 cm, the rest the defaults.
  ASSERT_EQ(s.monitor.estimator.cameras.size(), 2U);
  EXPECT_EQ(s.monitor.estimator.cameras[1].sigma_m.limb, 0.03);
  EXPECT_EQ(s.monitor.estimator.cameras[0].sigma_m.limb, TrackerModel{}.noise_limb_m);
}

TEST(SettingRanges, TheRecordingsOwnNoiseIsWhatTheEstimatorIsToldOfCleanFrames) {
  // `human.noise` for a source seen as recorded (no tracker simulated): the estimator's one camera
  // takes the file's sigma per joint class, the class not given keeps the simulator's default; and
  // placing the person again (as a suite run does) keeps it.
  const test::TempDir dir;
  test::write_file(dir / "told.yaml", scenario_text("  noise: {torso: 0.001, limb: 0.002}\n", "", "monitor:\n  prediction: estimator\n"));
  test::write_file(dir / "untold.yaml", scenario_text("", "", "monitor:\n  prediction: estimator\n"));
  Scenario s = load_scenario(dir / "told.yaml");
  for (int placed = 0; placed < 2; ++placed) {
    ASSERT_EQ(s.monitor.estimator.cameras.size(), 1U);
    const PerJointClass& sigma = s.monitor.estimator.cameras[0].sigma_m;
    EXPECT_EQ(sigma.torso, 0.001);
    EXPECT_EQ(sigma.limb, 0.002);
    EXPECT_EQ(sigma.extremity, TrackerModel{}.noise_extremity_m);
    EXPECT_FALSE(s.tracker.has_value());
    place_human(s, Eigen::Isometry3d(Eigen::Translation3d(0.1, 0.0, 0.0)));
  }
  const Scenario untold = load_scenario(dir / "untold.yaml");
  ASSERT_EQ(untold.monitor.estimator.cameras.size(), 1U);
  EXPECT_EQ(untold.monitor.estimator.cameras[0].sigma_m.limb, TrackerModel{}.noise_limb_m);
}

TEST(SettingRanges, TheEstimatorsModelIsReadAndANoiselessTrackerNeedsNoEstimator) {
  const test::TempDir dir;
  test::write_file(dir / "imm.yaml", scenario_text("", "", "monitor:\n  prediction: estimator\n  estimator_model: imm\n"));
  EXPECT_EQ(load_scenario(dir / "imm.yaml").monitor.estimator.model, MotionModel::InteractingMultipleModel);
  test::write_file(dir / "default.yaml", scenario_text("", "", "monitor:\n  prediction: estimator\n"));
  EXPECT_EQ(load_scenario(dir / "default.yaml").monitor.estimator.model, MotionModel::ConstantVelocity);
  // Exact frames through the simulator (σ 0) stay possible for the constant velocity prediction.
  test::write_file(dir / "exact.yaml", scenario_text("  tracker: {noise_torso: 0, noise_limb: 0, noise_extremity: 0}\n", "", ""));
  const Scenario exact = load_scenario(dir / "exact.yaml");
  ASSERT_TRUE(exact.tracker.has_value());
  EXPECT_EQ(exact.tracker->noise_limb_m, 0.0);
}

TEST(SettingRanges, ThePlausibilityRuleIsReadAndDefaultsToThePapers) {
  const test::TempDir dir;
  test::write_file(dir / "joints.yaml", scenario_text("", "", "monitor:\n  plausibility: per-joint\n"));
  EXPECT_EQ(load_scenario(dir / "joints.yaml").monitor.plausibility, PlausibilityRule::PerJoint);
  test::write_file(dir / "frame.yaml", scenario_text("", "", "monitor:\n  plausibility: whole-frame\n"));
  EXPECT_EQ(load_scenario(dir / "frame.yaml").monitor.plausibility, PlausibilityRule::WholeFrame);
  test::write_file(dir / "default.yaml", scenario_text("", "", ""));
  EXPECT_EQ(load_scenario(dir / "default.yaml").monitor.plausibility, PlausibilityRule::WholeFrame);
}

TEST(SettingRanges, CameraRateOfThreeE38IsRefused) {
  // Written apart from the table: the rate replaces line 4 itself.
  const test::TempDir dir;
  std::string text = scenario_text("", "", "");
  text.replace(text.find("camera_rate: 27"), 15, "camera_rate: 3e38");
  test::write_file(dir / "s.yaml", text);
  try {
    (void)load_scenario(dir / "s.yaml");
    FAIL() << "accepted";
  } catch (const InputError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("s.yaml:4: human.camera_rate: must lie in [10, 240] Hz"), std::string::npos) << m;
  }
}

TEST(SettingRanges, ValuesAtTheEdgesAreAccepted) {
  // 5 camera periods at 27 Hz, the largest margins, the longest shift: all inside.
  const test::TempDir dir;
  test::write_file(dir / "s.yaml", scenario_text("  start_time: -1000000\n", "  margin: 0.3\n",
                                                 "monitor:\n  stale_timeout: 0.185\n  safety_margin: 0.1\n"
                                                 "  prediction_shift: 2\n  reaction: {resume_after: 10, speed_ramp_up: 100, cycle: 0.5}\n"));
  const Scenario s = load_scenario(dir / "s.yaml");
  EXPECT_DOUBLE_EQ(s.monitor.stale_timeout_s, 0.185);
  EXPECT_DOUBLE_EQ(s.robot_margin_m, 0.3);
  EXPECT_DOUBLE_EQ(s.monitor.collision.safety_margin_m, 0.1);
  EXPECT_DOUBLE_EQ(s.camera.frames.front().timestamp, -1e6);
}

TEST(SettingRanges, AClipLongerThanAnHourIsRefused) {
  // The walk's frames stretched 2000× (2.6 s → 88 min): the replay would write ~140,000 events.
  const test::TempDir dir;
  Recording r = test::cmu_walk();
  const double t0 = r.frames.front().timestamp;
  for (SkeletonFrame& f : r.frames) f.timestamp = t0 + (f.timestamp - t0) * 2000.0;
  Scenario s;
  s.camera = r;
  s.camera_rate_hz = 27.0;
  const SweptVolume robot(0.01);
  try {
    (void)replay(s, robot, {});
    FAIL() << "replayed";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("more than a scenario may (3600"), std::string::npos) << e.what();
  }
}

TEST(SettingRanges, TheMonitorRefusesSettingsOutsideTheirRanges) {
  // For library and Python users, who build settings without a scenario file.
  const SweptVolume robot(0.01);
  MonitorSettings s;
  s.stale_timeout_s = 1e300;
  try {
    const Monitor m(s, robot);
    FAIL() << "constructed";
  } catch (const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(), "monitor.stale_timeout: must be > 0 and <= 0.5 s (got 1e+300)");
  }
  s = MonitorSettings{};
  s.collision.safety_margin_m = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THROW(Monitor(s, robot), std::invalid_argument);
  s = MonitorSettings{};
  EXPECT_EQ(monitor_settings_problem(s), "");  // the defaults are inside
}

TEST(ValueRange, DescribesAndContains) {
  constexpr ValueRange closed{0.0, 0.3, "m"};
  constexpr ValueRange open{0.0, 0.5, "s", true};
  EXPECT_EQ(closed.describe(), "must lie in [0, 0.3] m");
  EXPECT_EQ(open.describe(), "must be > 0 and <= 0.5 s");
  EXPECT_TRUE(closed.contains(0.0));
  EXPECT_TRUE(closed.contains(0.3));
  EXPECT_FALSE(closed.contains(0.30000000001));
  EXPECT_FALSE(open.contains(0.0));
  EXPECT_TRUE(open.contains(0.5));
  EXPECT_FALSE(closed.contains(std::numeric_limits<double>::quiet_NaN()));
  EXPECT_FALSE(closed.contains(std::numeric_limits<double>::infinity()));
}

}  // namespace
}  // namespace sweepwatch
