#pragma once
/// \file
/// Judging the watchdog against ground truth: metrics of one run (with its outcome,
/// `eval/run_outcome.hpp`), a suite of runs generated from
/// a parameter file (scenarios × placements × tracker variants), and the dither test of the
/// paper's Table I.

#include <array>
#include <filesystem>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "sweepwatch/core/value_range.hpp"
#include "sweepwatch/eval/run_outcome.hpp"
#include "sweepwatch/eval/run_targets.hpp"
#include "sweepwatch/scenario/replay.hpp"
#include "sweepwatch/scenario/scenario.hpp"
#include "sweepwatch/sim/ground_truth.hpp"

namespace sweepwatch {

/// What the robot did in one replay and how it was touched (docs/DESIGN.md 6.6, "Closed loop").
struct RobotLoopMetrics {
  bool closed_loop = false;          ///< the robot followed the monitor (else it ran its plan)
  /// True contacts while the touching link's surface point moved faster than
  /// kMovingContactSpeed_mps (0.05 m/s), and with a robot at rest (allowed under speed and
  /// separation monitoring), counted as contact intervals of the ground truth.
  std::size_t contacts_moving = 0;
  std::size_t contacts_stopped = 0;
  double productivity = 1.0;         ///< planned schedule seconds completed per scenario second (1 open loop)
  double stopped_s = 0.0;            ///< scenario seconds under a commanded stop (any reason, `no data` too)
  double slowed_s = 0.0;             ///< scenario seconds under a commanded slow
  std::size_t stop_frames = 0;       ///< frames with a stop for a predicted collision
  std::optional<double> first_stop_s;
  /// The closest approach of this loop's ground truth (closed loop: the robot where it actually
  /// was), surface to surface, without the margin.
  double min_distance_m = 0.0;
};

/// Safety metrics of one run, from the ground truth.
struct RunMetrics {
  std::string name;
  bool true_contact = false;
  double first_contact_s = 0.0;
  double min_distance_m = 0.0;
  TruthBodyModel truth_model = TruthBodyModel::Points18;  ///< the body the ground truth measured
  double robot_margin_m = 0.0;         ///< the scenario's robot margin (in the monitor's sweep, not in the truth)
  std::optional<double> first_stop_s;  ///< first stop for a predicted collision
  double lead_time_s = 0.0;            ///< first_contact − first stop (when both exist)
  RunOutcome outcome = RunOutcome::Clear;
  std::size_t frames = 0;
  std::size_t stop_frames = 0;         ///< frames with a stop for a predicted collision
  /// Of those, the ones with no true contact within the prediction window plus 0.2 s.
  std::size_t false_alarm_frames = 0;
  std::size_t slow_frames = 0;
  std::size_t no_data_events = 0;
  std::size_t frames_rejected = 0;
  std::size_t joints_repaired = 0;
  TrackerStats tracker{};
  TimingSummary timing{};
  GroundTruth truth;        ///< the ground truth measured (closed loop: against the robot's actual motion)
  RobotLoopMetrics robot;   ///< this replay's robot (its loop)
  /// `sweepwatch eval`: the same run with the robot following the monitor, beside the open loop.
  std::optional<RobotLoopMetrics> closed_loop;
};

/// The run judged by the targets (run_targets.hpp): its open loop, and its closed loop when it has one.
[[nodiscard]] RunTargets run_targets(const RunMetrics& run) noexcept;

/// The body model of the scenario's ground truth: the whole body when its source gave every point
/// of a hierarchy (`Scenario::human_hierarchy`: BVH), else the 18 points.
TruthBodyModel scenario_truth_model(const Scenario& scenario);

/// The scenario's ground truth: its true human (never the tracker's frames) against its robot and
/// schedule over [t_begin, t_end] every `step_s`, with the body of `scenario_truth_model`
/// (`whole_body_ground_truth` or `ground_truth`); the robot on its plan, or, given `actual`, where
/// it actually was (closed loop).
GroundTruth scenario_ground_truth(const Scenario& scenario, double step_s = 0.002, const ScheduleTimeline* actual = nullptr);

/// Replays the scenario with `options` (its events, timing CSV, pace, loop and callback as given)
/// and measures the run against `truth`, the scenario's ground truth on the robot's plan. Closed
/// loop (options.closed_loop) the ground truth is measured again, at truth's step, against the
/// robot's actual motion (ReplaySummary::robot_clock), and the run is judged by that.
RunMetrics evaluate_run(const Scenario& scenario, const GroundTruth& truth, const SweptVolume& robot, const ReplayOptions& options = {});

/// The same against the scenario's own ground truth.
RunMetrics evaluate_run(const Scenario& scenario, const SweptVolume& robot, const ReplayOptions& options = {});

/// A suite's run as `sweepwatch eval` makes it: open loop against the ground truth on the robot's
/// plan, then the same frames closed loop (RunMetrics::closed_loop) beside it. `on_closed_event`,
/// when given, sees every event of the closed loop (the run report records it).
RunMetrics evaluate_suite_run(const Scenario& scenario, const SweptVolume& robot, const EventCallback& on_closed_event = {});

/// One tracker variant of a suite; `seeds` empty means clean frames (no tracker).
struct TrackerVariant {
  std::string name = "clean";
  std::optional<TrackerModel> model;
  /// Several cameras (issue 13), ids 0, 1, ... in order, each with its own seed derived from the
  /// run's; they are fused by the joint estimator (PredictionMode::Estimator). Empty: `model`.
  std::vector<TrackerModel> cameras;
  /// The monitor's prediction mode for this variant (Estimator with `cameras`); unset: the scenario's.
  std::optional<PredictionMode> prediction;
  /// Clean frames only (no seeds): `noise: {torso, limb, extremity}`, the frames' noise the joint
  /// estimator is told (Scenario::source_noise); unset: the scenario's.
  std::optional<CameraNoise> source_noise;
  /// The joint estimator's motion model for this variant (`estimator_model`); unset: the scenario's.
  std::optional<MotionModel> estimator_model;
  std::vector<std::uint64_t> seeds;
  /// Where the variant stands in its suite file (its entry's line; `noise:`'s line), for the
  /// refusals that need the scenario (load_suite() makes them over each scenario).
  std::string suite_file;
  std::size_t line = 0;
  std::size_t noise_line = 0;
  std::string field;  ///< "trackers[i]"
};

/// The runs a suite file describes: every scenario × every placement offset × every tracker
/// variant × its seeds.
struct SuiteRun {
  std::filesystem::path scenario;
  Eigen::Vector2d offset_m = Eigen::Vector2d::Zero();  ///< extra horizontal placement of the human
  TrackerVariant tracker;
  std::uint64_t seed = 0;
  std::string name;
  std::optional<PlausibilityRule> plausibility;  ///< the suite's `plausibility` (unset: the scenario's)
};

/// One camera set-up of the dither test (issue 13): the side camera of Table I alone, or with the
/// one placed opposite it and above (2), and one behind the person and above (3).
struct DitherVariant {
  std::string name = "one camera";
  std::size_t cameras = 1;  ///< 1 to kMaxDitherCameras
  /// The monitor's prediction mode; unset: the base scenario's. Several cameras need Estimator.
  std::optional<PredictionMode> prediction;
  /// The joint estimator's motion model (`estimator_model`); unset: the base scenario's.
  std::optional<MotionModel> estimator_model;
  /// `estimator_model`'s line in the suite file, for its refusal over the base scenario (load_suite()).
  std::size_t estimator_model_line = 0;
};
inline constexpr std::size_t kMaxDitherCameras = 3;
/// Where the dither test's hand starts: this far from each point (m), to 0.05 m past it.
inline constexpr double kDitherApproachFrom_m = 0.40;
/// Before it approaches, the dither test's person stands this long at the start (s), seen by the
/// cameras and left out of the band: the monitor's first frames of a person (the estimator just
/// started, every joint as unsure as the bounds allow) are its start, not its dither.
inline constexpr double kDitherLeadIn_s = 1.0;
/// The starts `dither.approach_from` may give (m); at most 1.00: a run of 21 s at 5 cm/s.
inline constexpr ValueRange kDitherApproachFromRange{0.20, 1.00, "m"};

struct Suite {
  std::string name;
  std::vector<SuiteRun> runs;
  bool dither = true;          ///< also run the Table I dither test
  std::size_t dither_runs = 10;  ///< seeds per point
  /// The dither test once per variant (`dither.variants`); by default the side camera alone.
  std::vector<DitherVariant> dither_variants{DitherVariant{}};
  double dither_approach_from_m = kDitherApproachFrom_m;  ///< `dither.approach_from`
  /// `plausibility`: every run's and the dither test's monitor.plausibility (unset: each scenario's).
  std::optional<PlausibilityRule> plausibility;
};

/// Reads a suite file (README.md "Evaluation suite") and loads each of its scenarios, to judge
/// every tracker variant over it (and the dither test's variants over the first): a variant the
/// scenario makes meaningless is refused here, before any run is computed. Throws InputError
/// naming file, line, field.
Suite load_suite(const std::filesystem::path& path);

/// The scenario of one run of a suite, prepared as `sweepwatch eval` runs it: the scenario file
/// loaded and named after the run, its tracker variant applied (at the scenario's camera rate,
/// with the run's seed) and the person moved by the run's offset. Throws like load_scenario() and
/// load_suite().
Scenario load_suite_run(const SuiteRun& run);

/// The five points of Table I on a UR5 at its home pose.
enum class DitherPoint : std::uint8_t { Link2 = 0, Joint2, Joint3, Joint1, Joint5 };
inline constexpr std::size_t kDitherPoints = 5;
const char* to_string(DitherPoint p) noexcept;

struct DitherResult {
  DitherPoint point = DitherPoint::Link2;
  std::vector<double> flicker_start_m;  ///< per run: largest true distance with a non-clear verdict
  std::vector<double> solid_m;          ///< per run: below this every frame before contact is non-clear
  // Frames without data (NoData) and frames after contact are left out.
  std::vector<double> band_m;           ///< per run: flicker_start − solid (the paper's "error")
  std::size_t blind_at_contact = 0;     ///< runs whose last verdict before contact was a "no data" stop
};

/// One dither run's events as the test counts them (dither_test feeds it every frame event with
/// the ground truth's surface distance at its time; negative: contact). From the monitor's first
/// accepted frame on, a frame at or after kDitherLeadIn_s (the person standing at the start, seen:
/// the monitor's start, not its dither) and before contact is a sample: non-clear or not, at its
/// distance — a held verdict (a rejected frame) is what the last fresh one said, a `resuming` one
/// (the hysteresis, no contact predicted) is clear, and `no data` frames say nothing of distance.
class DitherRunCount {
 public:
  void add(const MonitorEvent& event, double distance_m);
  /// The farthest non-clear sample (0: none).
  [[nodiscard]] double flicker_start_m() const noexcept;
  /// Below this every sample is non-clear: the nearest clear sample below the flicker start, or
  /// the flicker start (0 when there is none).
  [[nodiscard]] double solid_m() const noexcept;
  /// The last verdict before contact was a `no data` stop (or held after one).
  [[nodiscard]] bool blind_at_contact() const noexcept { return last_before_contact_ == VerdictReason::NoData; }

 private:
  std::vector<std::pair<double, bool>> seen_;  // (true distance, not clear)
  bool seeing_ = false;
  VerdictReason last_before_contact_ = VerdictReason::NoCollision;
  VerdictReason fresh_ = VerdictReason::NoData;
};

/// The dither test of one variant.
struct DitherRun {
  DitherVariant variant;
  std::array<DitherResult, kDitherPoints> points;
};

/// Table I: the robot of `base` still at the first pose of its schedule; the first frame of
/// `standing` (a real standing pose) with its right arm held straight out forward stands
/// kDitherLeadIn_s at the start and then approaches
/// each point at 5 cm/s, hand first, from `approach_from_m` away to 0.05 m past it, through the
/// simulated tracker (a camera 2 m to the side; `runs` seeds; `variant` adds cameras and sets the
/// prediction mode); distances are the ground truth's surface distances. Throws
/// std::invalid_argument for a start outside kDitherApproachFromRange.
std::array<DitherResult, kDitherPoints> dither_test(const Scenario& base, const Recording& standing, std::size_t runs,
                                                    const std::function<void(std::size_t, std::size_t)>& progress = {},
                                                    const DitherVariant& variant = {},
                                                    double approach_from_m = kDitherApproachFrom_m);

/// Writes report.md, runs.csv, dither.csv and the plots lead_times.svg, false_alarms.svg and
/// dither.svg into `folder`; returns the Markdown.
std::string write_report(const std::filesystem::path& folder, const std::string& suite, const std::vector<RunMetrics>& runs,
                         const std::vector<DitherRun>& dither);

}  // namespace sweepwatch
