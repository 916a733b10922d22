#include "sweepwatch/eval/evaluation.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <numeric>
#include <sstream>

#include "core/yaml_reader.hpp"
#include "scenario/scenario_sections.hpp"

#include "sweepwatch/skeleton/torso_frame.hpp"
#include "sweepwatch/core/input_error.hpp"
#include "sweepwatch/core/number_format.hpp"

namespace sweepwatch {
namespace {

bool contact_within(const GroundTruth& gt, double t0, double t1) {
  for (const ContactInterval& c : gt.contacts)
    if (c.begin_s <= t1 && c.end_s >= t0) return true;
  return false;
}

double mean(const std::vector<double>& v) { return v.empty() ? 0.0 : std::accumulate(v.begin(), v.end(), 0.0) / static_cast<double>(v.size()); }

double stddev(const std::vector<double>& v) {
  if (v.size() < 2) return 0.0;
  const double m = mean(v);
  double s = 0.0;
  for (double x : v) s += (x - m) * (x - m);
  return std::sqrt(s / static_cast<double>(v.size() - 1));
}

// A horizontal bar chart as SVG: one bar per label, optional ± error.
std::string bar_chart(const std::string& title, const std::string& unit, const std::vector<std::string>& labels,
                      const std::vector<double>& values, const std::vector<double>& errors = {},
                      const std::vector<std::string>& colours = {}) {
  const int row = 22, left = 330, width = 420, top = 40;
  const int height = top + row * static_cast<int>(labels.size()) + 40;
  double vmax = 1e-9;
  for (std::size_t i = 0; i < values.size(); ++i) vmax = std::max(vmax, values[i] + (errors.empty() ? 0.0 : errors[i]));
  std::ostringstream s;
  s << "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" << left + width + 80 << "\" height=\"" << height
    << "\" font-family=\"sans-serif\" font-size=\"12\">\n<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n"
    << "<text x=\"10\" y=\"22\" font-size=\"15\">" << title << "</text>\n";
  for (std::size_t i = 0; i < labels.size(); ++i) {
    const int y = top + row * static_cast<int>(i);
    const double w = std::max(0.0, values[i]) / vmax * width;
    s << "<text x=\"" << left - 8 << "\" y=\"" << y + 15 << "\" text-anchor=\"end\">" << labels[i] << "</text>\n"
      << "<rect x=\"" << left << "\" y=\"" << y + 3 << "\" width=\"" << w << "\" height=\"" << row - 6 << "\" fill=\""
      << (colours.empty() ? "steelblue" : colours[i]) << "\"/>\n";
    if (!errors.empty() && errors[i] > 0) {
      const double x0 = left + std::max(0.0, values[i] - errors[i]) / vmax * width;
      const double x1 = left + (values[i] + errors[i]) / vmax * width;
      s << "<line x1=\"" << x0 << "\" y1=\"" << y + row / 2 << "\" x2=\"" << x1 << "\" y2=\"" << y + row / 2 << "\" stroke=\"black\"/>\n";
    }
    char buf[64];
    std::snprintf(buf, sizeof buf, "%.3g %s", values[i], unit.c_str());
    s << "<text x=\"" << left + w + 6 << "\" y=\"" << y + 15 << "\">" << buf << "</text>\n";
  }
  s << "</svg>\n";
  return s.str();
}

// The closed loop beside the open loop (docs/DESIGN.md 6.6): per run and in total, contacts while
// the robot moved and with a robot at rest, productivity, seconds stopped and slowed.
void closed_loop_section(std::ostringstream& md, const std::vector<RunMetrics>& runs) {
  std::size_t with = 0, open_moving = 0, open_stopped = 0, moving = 0, stopped = 0, runs_moving = 0, clear_runs = 0;
  double stopped_s = 0.0, slowed_s = 0.0, open_stopped_s = 0.0, open_slowed_s = 0.0, productivity = 0.0, clear_productivity = 1.0;
  for (const RunMetrics& r : runs) {
    if (!r.closed_loop) continue;
    const RobotLoopMetrics& c = *r.closed_loop;
    ++with;
    open_moving += r.robot.contacts_moving;
    open_stopped += r.robot.contacts_stopped;
    open_stopped_s += r.robot.stopped_s;
    open_slowed_s += r.robot.slowed_s;
    moving += c.contacts_moving;
    stopped += c.contacts_stopped;
    runs_moving += c.contacts_moving > 0 ? 1 : 0;
    stopped_s += c.stopped_s;
    slowed_s += c.slowed_s;
    productivity += c.productivity;
    if (c.contacts_moving + c.contacts_stopped == 0) {
      clear_productivity = clear_runs == 0 ? c.productivity : std::min(clear_productivity, c.productivity);
      ++clear_runs;
    }
  }
  if (with == 0) return;
  md << "\n## Closed loop\n\nThe same runs with the robot following the monitor (it advances along its schedule at the commanded "
        "speed scale, stops over its stopping time, speeds up at the governor's ramp), the ground truth measured on its actual "
        "motion. A contact counts as moving when the touching link's surface point is faster than 0.05 m/s. Open loop: the "
        "robot runs its plan (the figures above). Seconds stopped / slowed: scenario time under a commanded stop / slow.\n\n";
  char buf[512];
  std::snprintf(buf, sizeof buf,
                "| runs | contacts while moving, open → closed | runs with one, closed | contacts with the robot stopped, open → closed | "
                "productivity mean | productivity min, runs without contact | s stopped open → closed | s slowed open → closed |\n"
                "|---|---|---|---|---|---|---|---|\n| %zu | %zu → %zu | %zu | %zu → %zu | %s | %s (%zu runs) | %s → %s | %s → %s |\n\n",
                with, open_moving, moving, runs_moving, open_stopped, stopped, format_fixed(productivity / static_cast<double>(with), 3).c_str(),
                format_fixed(clear_productivity, 3).c_str(), clear_runs, format_fixed(open_stopped_s, 1).c_str(), format_fixed(stopped_s, 1).c_str(),
                format_fixed(open_slowed_s, 1).c_str(), format_fixed(slowed_s, 1).c_str());
  md << buf
     << "| run | contacts moving / stopped, open | contacts moving / stopped, closed | first stop, closed | productivity | s stopped | "
        "s slowed |\n|---|---|---|---|---|---|---|\n";
  for (const RunMetrics& r : runs) {
    if (!r.closed_loop) continue;
    const RobotLoopMetrics& c = *r.closed_loop;
    std::snprintf(buf, sizeof buf, "| %s | %zu / %zu | %zu / %zu | %s | %s | %s | %s |\n", r.name.c_str(), r.robot.contacts_moving,
                  r.robot.contacts_stopped, c.contacts_moving, c.contacts_stopped,
                  c.first_stop_s ? (format_fixed(*c.first_stop_s, 3) + " s").c_str() : "none", format_fixed(c.productivity, 3).c_str(),
                  format_fixed(c.stopped_s, 2).c_str(), format_fixed(c.slowed_s, 2).c_str());
    md << buf;
  }
}

// The targets (run_targets.hpp) per run and in total: how many runs each applies to, met, missed.
void targets_section(std::ostringstream& md, const std::vector<RunMetrics>& runs) {
  struct Count {
    const char* name;
    const char* applies;
    std::size_t met = 0, missed = 0;
  };
  std::array<Count, 4> counts{{{"0 contacts while the robot moves, closed loop", "every run made closed loop"},
                               {"0 missed contacts, open loop", "runs whose plan touches the person"},
                               {"no stop for a predicted collision, either loop", "closest approach (plan, no margin) ≥ margin + 5 cm"},
                               {"productivity ≥ 0.90, closed loop", "runs whose plan does not touch the person"}}};
  const auto add = [](Count& c, TargetVerdict v) {
    c.met += v == TargetVerdict::Met ? 1 : 0;
    c.missed += v == TargetVerdict::Missed ? 1 : 0;
  };
  for (const RunMetrics& r : runs) {
    const RunTargets t = run_targets(r);
    add(counts[0], t.no_contact_while_moving);
    add(counts[1], t.no_missed_contact);
    add(counts[2], t.no_stop_when_clear);
    add(counts[3], t.productivity);
  }
  md << "\n## Targets\n\nIssue 12's targets per run (EVALUATION.md). The closest approach is the open loop's ground truth (the "
        "robot on its plan), surface to surface without the robot's margin, with the body part and link nearest each other then "
        "and the speed of that link's surface point; a stop is one for a predicted collision (the `no data` stops are in the "
        "seconds stopped above).\n\n| target | applies to | runs | met | missed |\n|---|---|---|---|---|\n";
  char buf[768];
  for (const Count& c : counts) {
    std::snprintf(buf, sizeof buf, "| %s | %s | %zu | %zu | %zu |\n", c.name, c.applies, c.met + c.missed, c.met, c.missed);
    md << buf;
  }
  md << "\n| run | closest (m) | beyond margin (m) | nearest, link, its speed | stop frames open / closed | first stop, closed | "
        "contacts moving, closed | productivity | moving contact | missed | stop when clear | productivity ≥ 0.90 |\n"
        "|---|---|---|---|---|---|---|---|---|---|---|---|\n";
  const auto cell = [](TargetVerdict v) { return v == TargetVerdict::NotApplicable ? std::string("-") : std::string(to_string(v)); };
  for (const RunMetrics& r : runs) {
    const RunTargets t = run_targets(r);
    const RobotLoopMetrics* c = r.closed_loop ? &*r.closed_loop : nullptr;
    std::snprintf(buf, sizeof buf, "| %s | %s | %s | %s, link %zu, %s m/s | %zu / %s | %s | %s | %s | %s | %s | %s | %s |\n", r.name.c_str(),
                  format_fixed(r.min_distance_m, 3).c_str(), format_fixed(r.min_distance_m - r.robot_margin_m, 3).c_str(),
                  std::string(body_part_name(r.truth.closest_part)).c_str(), r.truth.closest_link + 1,
                  format_fixed(r.truth.closest_link_speed_mps, 2).c_str(), r.stop_frames, c ? std::to_string(c->stop_frames).c_str() : "-",
                  c && c->first_stop_s ? (format_fixed(*c->first_stop_s, 3) + " s").c_str() : (c ? "none" : "-"),
                  c ? std::to_string(c->contacts_moving).c_str() : "-", c ? format_fixed(c->productivity, 3).c_str() : "-",
                  cell(t.no_contact_while_moving).c_str(), cell(t.no_missed_contact).c_str(), cell(t.no_stop_when_clear).c_str(),
                  cell(t.productivity).c_str());
    md << buf;
  }
}

void write(const std::filesystem::path& p, const std::string& text) {
  std::ofstream out(p);
  if (!out) throw InputError(p.string(), 0, "", "cannot open for writing");
  out << text;
}

}  // namespace

TruthBodyModel scenario_truth_model(const Scenario& s) {
  return s.human_hierarchy.frame_count() > 0 ? TruthBodyModel::WholeBody : TruthBodyModel::Points18;
}

GroundTruth scenario_ground_truth(const Scenario& s, double step_s, const ScheduleTimeline* actual) {
  std::vector<GroundTruth> each;
  for (std::size_t p = 0; p < s.person_count(); ++p) {
    const HierarchyMotion& body = s.person_hierarchy(p);
    each.push_back(body.frame_count() > 0
                       ? whole_body_ground_truth(body, s.robot, s.schedule, s.t_begin, s.t_end, step_s, {}, &s.person_motion(p), actual)
                       : ground_truth(s.person_motion(p), s.robot, s.schedule, s.t_begin, s.t_end, step_s, {}, actual));
  }
  return each.size() == 1 ? std::move(each.front()) : combined_ground_truth(each);
}

namespace {

// What the evaluation keeps of each event: the truth of a closed-loop run is known only after it.
struct SeenEvent {
  double time = 0.0;
  Verdict verdict = Verdict::Stop;
  VerdictReason reason = VerdictReason::NoData;
  double window_s = 0.0;
  double speed_scale = 0.0;
};

}  // namespace

RunMetrics evaluate_run(const Scenario& s, const GroundTruth& plan_truth, const SweptVolume& robot, const ReplayOptions& options) {
  std::vector<SeenEvent> seen;
  ReplayOptions o = options;
  // The cell's verdicts (with several people the most severe), each with its deciding person's window.
  o.on_cell_event = [&](const CellEvent& c, const PeopleMonitor& people) {
    if (options.on_cell_event) options.on_cell_event(c, people);
    double window_s = 0.0;
    if (c.person != Association::kNone) {
      const MonitorEvent& e = people.person(static_cast<std::size_t>(c.person)).last_event();
      window_s = e.window_end_s - e.window_begin_s;
    }
    seen.push_back({c.time, c.verdict, c.reason, window_s, c.speed_scale});
  };
  const ReplaySummary r = replay(s, robot, o);
  RunMetrics m;
  m.truth = options.closed_loop ? scenario_ground_truth(s, plan_truth.step_s, &r.robot_clock) : plan_truth;
  const GroundTruth& gt = m.truth;
  m.name = s.name;
  m.tracker = s.tracker_stats;
  m.true_contact = gt.collides();
  m.first_contact_s = gt.first_contact();
  m.min_distance_m = gt.min_distance_m;
  m.truth_model = gt.body_model;
  m.robot_margin_m = s.robot_margin_m;
  Verdict at_contact = Verdict::Clear;
  for (std::size_t i = 0; i < seen.size(); ++i) {
    const SeenEvent& e = seen[i];
    if (m.true_contact && e.time <= m.first_contact_s) at_contact = e.verdict;
    if (e.reason == VerdictReason::NoData) ++m.no_data_events;
    if (e.verdict == Verdict::Slow) ++m.slow_frames;
    if (e.verdict == Verdict::Stop && e.reason == VerdictReason::CollisionPredicted) {
      ++m.stop_frames;
      if (!m.first_stop_s) m.first_stop_s = e.time;
      if (!contact_within(gt, e.time, e.time + e.window_s + 0.2)) ++m.false_alarm_frames;
    }
    // The commanded scale holds until the next event (a dropped frame's time is not later).
    const double held = i + 1 < seen.size() ? std::max(0.0, seen[i + 1].time - e.time) : 0.0;
    if (e.speed_scale <= 0.0) m.robot.stopped_s += held;
    if (e.speed_scale > 0.0 && e.speed_scale < 1.0) m.robot.slowed_s += held;
  }
  m.robot.closed_loop = options.closed_loop;
  m.robot.contacts_moving = gt.contacts_moving();
  m.robot.contacts_stopped = gt.contacts_stopped();
  m.robot.stop_frames = m.stop_frames;
  m.robot.first_stop_s = m.first_stop_s;
  m.robot.min_distance_m = gt.min_distance_m;
  m.robot.productivity = options.closed_loop && !seen.empty() ? r.robot_clock.productivity(s.camera.frames.back().timestamp) : 1.0;
  m.frames = r.frames;
  m.frames_rejected = r.frames - r.frames_accepted;
  m.joints_repaired = r.joints_repaired;
  m.timing = r.timing;
  m.outcome = classify_run({.first_contact_s = m.true_contact ? std::optional<double>(m.first_contact_s) : std::nullopt,
                            .first_stop_s = m.first_stop_s,
                            .stop_in_force_at_contact = at_contact == Verdict::Stop});
  if (m.true_contact && m.first_stop_s) m.lead_time_s = m.first_contact_s - *m.first_stop_s;
  return m;
}

RunMetrics evaluate_run(const Scenario& s, const SweptVolume& robot, const ReplayOptions& options) {
  return evaluate_run(s, scenario_ground_truth(s), robot, options);
}

RunMetrics evaluate_suite_run(const Scenario& s, const SweptVolume& robot, const EventCallback& on_closed_event) {
  const GroundTruth plan_truth = scenario_ground_truth(s);
  RunMetrics m = evaluate_run(s, plan_truth, robot);
  ReplayOptions closed;
  closed.closed_loop = true;
  closed.on_event = on_closed_event;
  m.closed_loop = evaluate_run(s, plan_truth, robot, closed).robot;
  return m;
}

RunTargets run_targets(const RunMetrics& r) noexcept {
  TargetFacts f{.true_contact = r.true_contact,
                .closest_approach_m = r.min_distance_m,
                .robot_margin_m = r.robot_margin_m,
                .outcome = r.outcome,
                .stop_frames = r.stop_frames,
                .closed_loop = std::nullopt};
  if (r.closed_loop)
    f.closed_loop = TargetFacts::ClosedLoop{r.closed_loop->contacts_moving, r.closed_loop->stop_frames, r.closed_loop->productivity};
  return judge_targets(f);
}

namespace {

// The run's tracker variant applied to its scenario `s` (as load_scenario() gave it), without
// simulating the cameras: the variant's camera or cameras (at the scenario's camera rate, with the
// run's seed), prediction mode, motion model and clean frames' noise. Refuses, naming the suite's
// file, line and field, what the variant cannot mean over this scenario; load_suite() calls it
// for every variant over every scenario, so that a suite is refused before any run is computed.
void apply_variant(const SuiteRun& run, Scenario& s) {
  if (run.tracker.model) {
    TrackerModel m = *run.tracker.model;
    m.rate_hz = s.camera_rate_hz;
    m.seed = run.seed;
    s.tracker = m;
    s.cameras.clear();  // the variant's one camera instead of the scenario's (which would win: scenario.cpp)
  }
  if (!run.tracker.cameras.empty()) {
    s.tracker.reset();
    s.cameras = run.tracker.cameras;
    for (std::size_t i = 0; i < s.cameras.size(); ++i) {
      s.cameras[i].camera_id = static_cast<std::uint32_t>(i);
      s.cameras[i].rate_hz = s.camera_rate_hz;
      s.cameras[i].seed = i == 0 ? run.seed : run.seed * 1000 + i;  // camera 0 as one camera with this seed
    }
  }
  if (run.plausibility) s.monitor.plausibility = *run.plausibility;
  if (run.tracker.prediction) s.monitor.prediction.mode = *run.tracker.prediction;
  if (run.tracker.estimator_model) s.monitor.estimator.model = *run.tracker.estimator_model;
  const TrackerVariant& tv = run.tracker;
  if (tv.estimator_model && s.monitor.prediction.mode != PredictionMode::Estimator)
    throw InputError(tv.suite_file, tv.line, tv.field + ".estimator_model",
                     "is the joint estimator's motion model, but the run does not predict with the estimator: add prediction: "
                     "estimator to the variant or to " + run.scenario.string());
  // Told by the variant or by the scenario; a scenario's own estimator_model without the estimator
  // is refused by load_scenario().
  if (tv.source_noise && (s.tracker || !s.cameras.empty()))
    throw InputError(tv.suite_file, tv.noise_line, tv.field + ".noise",
                     "is the clean frames' noise, but " + run.scenario.string() +
                         " simulates its own tracker, whose sigma the estimator is told: remove noise, or give the variant seeds");
  if (s.monitor.prediction.mode == PredictionMode::Estimator) {
    // A simulated camera without noise (noise_scale: 0, or the scenario's noise_* = 0: zero_noise_key)
    // is refused, naming the variant.
    bool refused = s.tracker && zero_noise_key(*s.tracker) != nullptr;
    for (const TrackerModel& m : s.cameras) refused = refused || zero_noise_key(m) != nullptr;
    if (refused)
      throw InputError(tv.suite_file, tv.line, tv.field + (tv.model || !tv.cameras.empty() ? ".noise_scale" : ".prediction"),
                       "a camera of " + run.scenario.string() +
                           " has noise 0, and the estimator (monitor.prediction: estimator) weighs each measurement by 1/sigma^2");
  }
  if (run.tracker.source_noise) s.source_noise = run.tracker.source_noise;
}

}  // namespace

Scenario load_suite_run(const SuiteRun& run) {
  Scenario s = load_scenario(run.scenario);
  s.name = run.name;
  apply_variant(run, s);
  place_human(s, Eigen::Isometry3d(Eigen::Translation3d(run.offset_m.x(), run.offset_m.y(), 0.0)));
  return s;
}

namespace {

constexpr ValueRange kNoiseScaleRange{0.0, 10.0, ""};
constexpr std::size_t kMaxDitherRuns = 1000;  // per location: 1000 × 5 locations is hours already
constexpr std::size_t kMaxDitherVariants = 8;

// A variant's `prediction` (unset when absent).
std::optional<PredictionMode> read_variant_prediction(const detail::YamlReader& y, const YAML::Node& v, const std::string& base) {
  if (!v["prediction"]) return std::nullopt;
  return detail::read_prediction_mode(y, v["prediction"], base + ".prediction");
}

// A variant's `estimator_model` (unset when absent).
std::optional<MotionModel> read_variant_estimator_model(const detail::YamlReader& y, const YAML::Node& v, const std::string& base) {
  if (!v["estimator_model"]) return std::nullopt;
  return detail::read_motion_model(y, v["estimator_model"], base + ".estimator_model");
}

// One camera of a tracker variant: its pose, noise scale, dropout and wild points. `fused`: the
// variant's monitor is on the estimator, which weighs each measurement by 1 / sigma^2 (no scale 0).
TrackerModel read_variant_camera(const detail::YamlReader& y, const YAML::Node& v, const std::string& base, bool fused) {
  TrackerModel m;
  if (v["camera"]) m.camera_position = y.vec3(v["camera"], base + ".camera");
  if (v["look_at"]) m.look_at = y.vec3(v["look_at"], base + ".look_at");
  // 10× the default noise (8-20 mm) is 8-20 cm: far past any tracker worth evaluating.
  const double scale = y.number_in(v, "noise_scale", base + ".noise_scale", 1.0, kNoiseScaleRange);
  m.noise_torso_m *= scale;
  m.noise_limb_m *= scale;
  m.noise_extremity_m *= scale;
  if (fused && zero_noise_key(m) != nullptr)
    throw InputError(y.file(), y.line(v["noise_scale"]), base + ".noise_scale",
                     "must be > 0 with prediction: estimator, which weighs each measurement by 1/sigma^2");
  m.dropout_probability = y.number_in(v, "dropout", base + ".dropout", m.dropout_probability, kProbabilityRange);
  m.wild_probability = y.number_in(v, "wild", base + ".wild", m.wild_probability, kProbabilityRange);
  return m;
}

}  // namespace

Suite load_suite(const std::filesystem::path& path) {
  const std::string file = path.string();
  const detail::YamlReader y(file);
  const YAML::Node root = y.load();
  const YAML::Node version = y.require(root, "sweepwatch_suite", "sweepwatch_suite");
  if (y.as<int>(version, "sweepwatch_suite", "an integer") != 1)
    throw InputError(file, y.line(version), "sweepwatch_suite", "unsupported version (expected 1)");
  Suite suite;
  suite.name = root["name"] ? y.as<std::string>(root["name"], "name", "a string") : path.stem().string();
  const YAML::Node scenarios = y.list(y.require(root, "scenarios", "scenarios"), "scenarios");
  std::vector<Eigen::Vector2d> placements{Eigen::Vector2d::Zero()};
  if (const YAML::Node p = y.list(root["placements"], "placements")) {
    placements.clear();
    for (std::size_t i = 0; i < p.size(); ++i) {
      const std::vector<double> q = y.numbers(p[i], "placements[" + std::to_string(i) + "]", 2);
      placements.emplace_back(q[0], q[1]);
    }
  }
  std::vector<TrackerVariant> trackers{TrackerVariant{}};
  if (const YAML::Node t = y.list(root["trackers"], "trackers")) {
    trackers.clear();
    for (std::size_t i = 0; i < t.size(); ++i) {
      const std::string base = "trackers[" + std::to_string(i) + "]";
      const YAML::Node v = y.section(t[i], base);
      TrackerVariant tv;
      tv.name = y.as<std::string>(y.require(v, "name", base + ".name"), base + ".name", "a string");
      tv.prediction = read_variant_prediction(y, v, base);
      tv.suite_file = file;
      tv.line = y.line(v);
      tv.field = base;
      tv.estimator_model = read_variant_estimator_model(y, v, base);
      if (const YAML::Node seeds = y.list(v["seeds"], base + ".seeds")) {
        if (const YAML::Node cams = y.list(v["cameras"], base + ".cameras")) {
          if (v["camera"] || v["look_at"])
            throw InputError(file, y.line(v), base + ".cameras", "give either camera (one camera) or cameras, not both");
          if (cams.size() < 2) throw InputError(file, y.line(cams), base + ".cameras", "give at least two cameras (one: camera)");
          for (std::size_t c = 0; c < cams.size(); ++c) {
            const std::string cb = base + ".cameras[" + std::to_string(c) + "]";
            tv.cameras.push_back(read_variant_camera(y, y.section(cams[c], cb), cb, true));
          }
          if (tv.prediction && *tv.prediction != PredictionMode::Estimator)
            throw InputError(file, y.line(v["prediction"]), base + ".prediction", "several cameras are fused by the estimator");
          tv.prediction = PredictionMode::Estimator;
        } else {
          tv.model = read_variant_camera(y, v, base, tv.prediction == PredictionMode::Estimator);
        }
        for (std::size_t k = 0; k < seeds.size(); ++k)
          tv.seeds.push_back(y.as<std::uint64_t>(seeds[k], base + ".seeds[" + std::to_string(k) + "]", "a non-negative integer"));
        if (tv.seeds.empty()) throw InputError(file, y.line(v), base + ".seeds", "give at least one seed");
      }
      if (v["noise"]) {
        if (!tv.seeds.empty())
          throw InputError(file, y.line(v["noise"]), base + ".noise", "is the clean frames' noise; a simulated camera's is noise_scale");
        tv.source_noise = detail::read_camera_noise(y, v["noise"], base + ".noise", CameraNoise{});
        tv.noise_line = y.line(v["noise"]);
      }
      trackers.push_back(tv);
    }
  }
  if (root["plausibility"]) suite.plausibility = detail::read_plausibility_rule(y, root["plausibility"], "plausibility");
  for (std::size_t i = 0; i < scenarios.size(); ++i) {
    const std::filesystem::path p = y.relative_path(scenarios[i], "scenarios[" + std::to_string(i) + "]");
    for (const Eigen::Vector2d& off : placements)
      for (const TrackerVariant& tv : trackers) {
        const std::vector<std::uint64_t> seeds = tv.model ? tv.seeds : std::vector<std::uint64_t>{0};
        for (std::uint64_t seed : seeds) {
          SuiteRun r{p, off, tv, seed, "", suite.plausibility};
          char buf[96];
          std::snprintf(buf, sizeof buf, "%+.2f%+.2f", off.x(), off.y());
          r.name = p.stem().string() + " @" + buf + " " + tv.name + (tv.model ? " s" + std::to_string(seed) : "");
          suite.runs.push_back(r);
        }
      }
  }
  if (const YAML::Node d = root["dither"]) {
    if (d.IsScalar()) {
      suite.dither = y.as<bool>(d, "dither", "true or false");
    } else {
      (void)y.section(d, "dither");  // a mapping: a list is refused
      suite.dither = true;
      if (d["runs"]) {
        suite.dither_runs = y.as<std::size_t>(d["runs"], "dither.runs", "a positive integer");
        if (suite.dither_runs < 1 || suite.dither_runs > kMaxDitherRuns)
          throw InputError(file, y.line(d["runs"]), "dither.runs", "must lie in [1, " + std::to_string(kMaxDitherRuns) + "]");
      }
      suite.dither_approach_from_m =
          y.number_in(d, "approach_from", "dither.approach_from", kDitherApproachFrom_m, kDitherApproachFromRange);
      if (const YAML::Node vs = y.list(d["variants"], "dither.variants")) {
        if (vs.size() < 1 || vs.size() > kMaxDitherVariants)
          throw InputError(file, y.line(vs), "dither.variants", "give 1 to " + std::to_string(kMaxDitherVariants) + " variants");
        suite.dither_variants.clear();
        for (std::size_t i = 0; i < vs.size(); ++i) {
          const std::string base = "dither.variants[" + std::to_string(i) + "]";
          const YAML::Node v = y.section(vs[i], base);
          DitherVariant dv;
          dv.name = y.as<std::string>(y.require(v, "name", base + ".name"), base + ".name", "a string");
          if (v["cameras"]) {
            dv.cameras = y.as<std::size_t>(v["cameras"], base + ".cameras", "a camera count");
            if (dv.cameras < 1 || dv.cameras > kMaxDitherCameras)
              throw InputError(file, y.line(v["cameras"]), base + ".cameras", "must lie in [1, " + std::to_string(kMaxDitherCameras) + "]");
          }
          dv.prediction = read_variant_prediction(y, v, base);
          dv.estimator_model = read_variant_estimator_model(y, v, base);
          if (dv.estimator_model) dv.estimator_model_line = y.line(v["estimator_model"]);
          if (dv.cameras > 1 && dv.prediction.value_or(PredictionMode::Estimator) != PredictionMode::Estimator)
            throw InputError(file, y.line(v), base + ".prediction", "several cameras are fused by the estimator");
          if (dv.cameras > 1) dv.prediction = PredictionMode::Estimator;
          suite.dither_variants.push_back(dv);
        }
      }
    }
  }
  if (suite.runs.empty()) throw InputError(file, 0, "scenarios", "no runs");
  // Every tracker variant over every scenario, and the dither test's variants over its base (the
  // first scenario), judged now: as each run began, a bad variant late in a suite was refused
  // only after every earlier run had been computed (minutes in the close-work suite).
  for (std::size_t i = 0; i < scenarios.size(); ++i) {
    const std::filesystem::path p = y.relative_path(scenarios[i], "scenarios[" + std::to_string(i) + "]");
    const Scenario loaded = load_scenario(p);
    for (const TrackerVariant& tv : trackers) {
      Scenario s = loaded;
      apply_variant(SuiteRun{p, Eigen::Vector2d::Zero(), tv, tv.seeds.empty() ? 0 : tv.seeds.front(), "", suite.plausibility}, s);
    }
    if (i > 0 || !suite.dither) continue;
    for (std::size_t k = 0; k < suite.dither_variants.size(); ++k) {
      const DitherVariant& dv = suite.dither_variants[k];
      if (dv.estimator_model && dv.prediction.value_or(loaded.monitor.prediction.mode) != PredictionMode::Estimator)
        throw InputError(file, dv.estimator_model_line, "dither.variants[" + std::to_string(k) + "].estimator_model",
                         "is the joint estimator's motion model, but the dither test does not predict with the estimator: add "
                         "prediction: estimator to the variant or to " + p.string());
    }
  }
  return suite;
}

const char* to_string(DitherPoint p) noexcept {
  switch (p) {
    case DitherPoint::Link2: return "Location 1: Link 2";
    case DitherPoint::Joint2: return "Location 2: Joint 2";
    case DitherPoint::Joint3: return "Location 3: Joint 3";
    case DitherPoint::Joint1: return "Location 4: Joint 1";
    case DitherPoint::Joint5: return "Location 5: Joint 5";
  }
  return "?";
}

void DitherRunCount::add(const MonitorEvent& e, double dist) {
  seeing_ = seeing_ || e.frame_accepted;
  if (!e.has_frame || !seeing_) return;  // before the first accepted frame the stop says nothing of distance
  // A frame that predicted a contact detected it, whichever stop holds the robot (a held `no data`
  // stop keeps its reason, docs/DESIGN.md 6.6). A held verdict is what the last fresh one said:
  // blind if that was "no data".
  const VerdictReason own = e.frame_accepted && e.collision.collision ? VerdictReason::CollisionPredicted : e.reason;
  if (own != VerdictReason::HeldAfterRejection && own != VerdictReason::TimeNotIncreasing) fresh_ = own;
  const VerdictReason why = own == VerdictReason::HeldAfterRejection ? fresh_ : own;
  if (e.time < kDitherLeadIn_s) return;  // standing at the start: the monitor settles
  if (dist >= 0.0) last_before_contact_ = why;
  // Blind frames say nothing about distance; after contact the test is over.
  if (why == VerdictReason::NoData || dist < 0.0) return;
  // A frame the reaction's hysteresis holds (`resuming`: no contact predicted on it) is what
  // the detection said, clear: the band measures detection, not the hold that hides it.
  seen_.emplace_back(dist, e.verdict != Verdict::Clear && why != VerdictReason::Resuming);
}

double DitherRunCount::flicker_start_m() const noexcept {
  double flicker = 0.0;
  for (const auto& [dist, hit] : seen_)
    if (hit) flicker = std::max(flicker, dist);
  return flicker;
}

double DitherRunCount::solid_m() const noexcept {
  const double flicker = flicker_start_m();
  double solid = flicker;
  for (const auto& [dist, hit] : seen_)
    if (!hit && dist < flicker) solid = std::min(solid, dist);
  return solid;
}

std::array<DitherResult, kDitherPoints> dither_test(const Scenario& base, const Recording& stand, std::size_t runs,
                                                    const std::function<void(std::size_t, std::size_t)>& progress,
                                                    const DitherVariant& variant, double approach_from_m) {
  if (variant.cameras < 1 || variant.cameras > kMaxDitherCameras)
    throw std::invalid_argument("dither test: " + std::to_string(variant.cameras) + " cameras (1 to " +
                                std::to_string(kMaxDitherCameras) + ")");
  if (!kDitherApproachFromRange.contains(approach_from_m))
    throw std::invalid_argument("dither test: the approach must start " + format_shortest(kDitherApproachFromRange.min) + " to " +
                                format_shortest(kDitherApproachFromRange.max) + " m from the point");
  // The robot's pose at the start of the base scenario, held.
  const JointVector home = base.schedule.front().trajectory.q.front();
  RobotPose pose;
  forward_kinematics(base.robot, home, pose);
  const RobotModel& ur = base.robot;
  std::array<Eigen::Vector3d, kDitherPoints> points;
  points[0] = 0.5 * (pose.body[1].translation() + pose.body[2].translation());  // link 2: middle of the upper arm
  points[1] = pose.body[1].translation();                                          // joint 2: shoulder
  points[2] = pose.body[2].translation();                                          // joint 3: elbow
  points[3] = pose.body[0] * Eigen::Vector3d(0, 0, 0.5 * ur.link_paths[0].back().z());  // joint 1: the base column
  points[4] = pose.body[4].translation();                                          // joint 5

  // A real standing pose with the right arm held straight out forward.
  SkeletonFrame pose0 = stand.frames.front();
  const TorsoFrame torso = torso_frame(pose0[Joint::Neck].position, pose0[Joint::RHip].position, pose0[Joint::LHip].position);
  Eigen::Vector3d fwd = torso.u_z();
  fwd.z() = 0.0;
  fwd.normalize();
  const double upper = (pose0[Joint::RElbow].position - pose0[Joint::RShoulder].position).norm();
  const double fore = (pose0[Joint::RWrist].position - pose0[Joint::RElbow].position).norm();
  pose0.observe(Joint::RElbow, pose0[Joint::RShoulder].position + upper * fwd);
  pose0.observe(Joint::RWrist, pose0[Joint::RElbow].position + fore * fwd);

  constexpr double kSpeed = 0.05, kEnd = -0.05, kClip = 120.0;
  const double duration = kDitherLeadIn_s + (approach_from_m - kEnd) / kSpeed;
  RobotTask still;
  still.trajectory.t = {0.0, duration + 2.0};
  still.trajectory.q = {home, home};
  Scenario s = base;
  if (variant.prediction) s.monitor.prediction.mode = *variant.prediction;
  if (variant.estimator_model) s.monitor.estimator.model = *variant.estimator_model;
  s.schedule = {still};
  s.t_begin = 0.0;
  s.t_end = duration + 0.6;
  const SweptVolume robot = sweep_schedule(s);

  std::array<DitherResult, kDitherPoints> out;
  std::size_t done = 0;
  for (std::size_t k = 0; k < kDitherPoints; ++k) {
    DitherResult& res = out[k];
    res.point = static_cast<DitherPoint>(k);
    const Eigen::Vector3d& P = points[k];
    // The person faces d and slides so that the wrist runs from P − d·approach_from_m to P + d·0.05. Of
    // twelve horizontal directions, the one whose start pose is farthest from the whole robot
    // (the approach must begin clear of every link, not only of the target).
    const auto posed = [&](const Eigen::Vector3d& dir, double gap, const Eigen::Matrix3d& rot, const Eigen::Vector3d& w0) {
      SkeletonFrame f = pose0;
      f.transform(Eigen::Translation3d(P - dir * gap - w0) * Eigen::Isometry3d(rot));
      return f;
    };
    const auto rotation_to = [&](const Eigen::Vector3d& dir) {
      return Eigen::AngleAxisd(std::atan2(dir.y(), dir.x()) - std::atan2(fwd.y(), fwd.x()), Eigen::Vector3d::UnitZ()).toRotationMatrix();
    };
    Eigen::Vector3d d = Eigen::Vector3d::UnitX();
    double best_clearance = -1e9;
    for (int a = 0; a < 12; ++a) {
      const Eigen::Vector3d dir(std::cos(a * M_PI / 6), std::sin(a * M_PI / 6), 0.0);
      const Eigen::Matrix3d rot = rotation_to(dir);
      const SkeletonFrame f = posed(dir, approach_from_m, rot, rot * pose0[Joint::RWrist].position);
      std::array<Eigen::Vector3d, kJointCount> p;
      for (Joint j : kAllJoints) p[index(j)] = f[j].position;
      const double c = human_robot_distance(p, ur, pose, HumanCapsuleRadii{});
      if (c > best_clearance) {
        best_clearance = c;
        d = dir;
      }
    }
    const Eigen::Matrix3d R = rotation_to(d);
    const Eigen::Vector3d wrist0 = R * pose0[Joint::RWrist].position;
    Recording clean;
    clean.source = "dither approach";
    for (std::size_t i = 0; i <= static_cast<std::size_t>(duration * kClip); ++i) {
      const double t = static_cast<double>(i) / kClip;
      SkeletonFrame f = posed(d, approach_from_m - kSpeed * std::max(0.0, t - kDitherLeadIn_s), R, wrist0);
      f.timestamp = t;
      clean.frames.push_back(f);
    }
    s.human = clean;
    s.human_hierarchy = {};  // the approach is made of the 18 points only
    for (std::size_t run = 0; run < runs; ++run) {
      TrackerModel m;
      const Eigen::Vector3d side(-d.y(), d.x(), 0.0);
      m.camera_position = P + 2.0 * side + Eigen::Vector3d(0, 0, 0.5);
      m.look_at = P;
      m.seed = 1000 * (k + 1) + run + 1;
      if (variant.cameras == 1) {
        s.tracker = m;
        s.cameras.clear();
        s.camera_deliveries.clear();
      } else {
        // Camera 0 is the side camera of one camera (the same seed, so the same frames); camera 1
        // stands opposite it and above, camera 2 behind the person and above, all looking at P.
        s.tracker.reset();
        s.cameras.assign(1, m);
        TrackerModel opposite = m;
        opposite.camera_id = 1;
        opposite.camera_position = P - 2.0 * side + Eigen::Vector3d(0, 0, 1.2);
        opposite.seed = m.seed + 500000;
        s.cameras.push_back(opposite);
        if (variant.cameras == 3) {
          TrackerModel behind = m;
          behind.camera_id = 2;
          behind.camera_position = P - 2.5 * d + Eigen::Vector3d(0, 0, 1.0);
          behind.seed = m.seed + 900000;
          s.cameras.push_back(behind);
        }
      }
      place_human(s, Eigen::Isometry3d::Identity());  // where it is: simulates the cameras
      DitherRunCount count;
      ReplayOptions o;
      o.on_event = [&](const MonitorEvent& e, const Monitor&, const SkeletonFrame*) {
        if (!e.has_frame) return;
        std::array<Eigen::Vector3d, kJointCount> p;
        joint_positions_at(s.human, e.time, p);  // the clean pose the tracker saw
        count.add(e, human_robot_distance(p, ur, pose, HumanCapsuleRadii{}));
      };
      replay(s, robot, o);
      res.flicker_start_m.push_back(count.flicker_start_m());
      res.solid_m.push_back(count.solid_m());
      res.band_m.push_back(std::max(0.0, count.flicker_start_m() - count.solid_m()));
      if (count.blind_at_contact()) ++res.blind_at_contact;
      if (progress) progress(++done, kDitherPoints * runs);
    }
  }
  return out;
}

std::string write_report(const std::filesystem::path& folder, const std::string& suite, const std::vector<RunMetrics>& runs,
                         const std::vector<DitherRun>& dither) {
  std::filesystem::create_directories(folder);
  std::ostringstream csv;
  csv << "run,true_contact,first_contact_s,min_distance_m,truth_model,first_stop_s,lead_time_s,missed,stopped_blind,frames,stop_frames,false_alarm_frames,"
         "slow_frames,no_data_events,frames_rejected,joints_repaired,joints_occluded,joints_wild,total_ms_mean,total_ms_p99,"
         "contacts_moving,contacts_stopped,stopped_s,slowed_s,closed_contacts_moving,closed_contacts_stopped,closed_productivity,"
         "closed_stopped_s,closed_slowed_s,closed_stop_frames,closed_first_stop_s,robot_margin_m,closest_part,closest_link,"
         "closest_link_speed_mps,closed_min_distance_m,target_no_contact_while_moving,target_no_missed_contact,"
         "target_no_stop_when_clear,target_productivity\n";
  std::ostringstream md;
  md << "# sweepwatch evaluation: " << suite << "\n\n";
  std::size_t contacts = 0, missed = 0, blind = 0, clear_runs = 0, clear_with_stop = 0, false_frames = 0, frames = 0, rejected = 0, repaired = 0;
  std::size_t whole_body = 0;
  std::vector<double> leads;
  for (const RunMetrics& r : runs) {
    csv << '"' << r.name << "\"," << r.true_contact << ',' << r.first_contact_s << ',' << r.min_distance_m << ','
        << to_string(r.truth_model) << ',' << (r.first_stop_s ? std::to_string(*r.first_stop_s) : "") << ',' << (r.true_contact && r.first_stop_s ? std::to_string(r.lead_time_s) : "")
        << ',' << (r.outcome == RunOutcome::Missed) << ',' << (r.outcome == RunOutcome::StoppedBlind) << ',' << r.frames << ',' << r.stop_frames << ',' << r.false_alarm_frames << ',' << r.slow_frames << ','
        << r.no_data_events << ',' << r.frames_rejected << ',' << r.joints_repaired << ',' << r.tracker.joints_occluded << ','
        << r.tracker.joints_wild << ',' << r.timing.total.mean << ',' << r.timing.total.p99 << ',' << r.robot.contacts_moving << ','
        << r.robot.contacts_stopped << ',' << r.robot.stopped_s << ',' << r.robot.slowed_s;
    if (const auto& c = r.closed_loop) {
      csv << ',' << c->contacts_moving << ',' << c->contacts_stopped << ',' << c->productivity << ',' << c->stopped_s << ',' << c->slowed_s
          << ',' << c->stop_frames << ',' << (c->first_stop_s ? std::to_string(*c->first_stop_s) : "");
    } else {
      csv << ",,,,,,,";
    }
    const RunTargets t = run_targets(r);
    csv << ',' << r.robot_margin_m << ',' << body_part_name(r.truth.closest_part) << ',' << r.truth.closest_link + 1 << ','
        << r.truth.closest_link_speed_mps << ',' << (r.closed_loop ? format_fixed(r.closed_loop->min_distance_m, 6) : std::string()) << ','
        << to_string(t.no_contact_while_moving) << ',' << to_string(t.no_missed_contact) << ',' << to_string(t.no_stop_when_clear) << ','
        << to_string(t.productivity) << '\n';
    frames += r.frames;
    whole_body += r.truth_model == TruthBodyModel::WholeBody ? 1 : 0;
    false_frames += r.false_alarm_frames;
    rejected += r.frames_rejected;
    repaired += r.joints_repaired;
    if (r.true_contact) {
      ++contacts;
      missed += r.outcome == RunOutcome::Missed ? 1 : 0;
      blind += r.outcome == RunOutcome::StoppedBlind ? 1 : 0;
      if (r.outcome == RunOutcome::PredictedInTime) leads.push_back(r.lead_time_s);
    } else {
      ++clear_runs;
      clear_with_stop += r.outcome == RunOutcome::FalseAlarm ? 1 : 0;
    }
  }
  char buf[512];
  std::snprintf(buf, sizeof buf,
                "| runs | with true contact | predicted in time | stopped blind (no data) | missed | lead time mean / min (s) | "
                "runs without contact | of those with a stop | false-alarm frames | frames | rejected | joints repaired |\n"
                "|---|---|---|---|---|---|---|---|---|---|---|---|\n"
                "| %zu | %zu | %zu | %zu | %zu | %s / %s | %zu | %zu | %zu | %zu | %zu | %zu |\n\n",
                runs.size(), contacts, contacts - missed - blind, blind, missed, format_fixed(mean(leads), 3).c_str(),
                format_fixed(leads.empty() ? 0.0 : *std::min_element(leads.begin(), leads.end()), 3).c_str(), clear_runs,
                clear_with_stop, false_frames, frames, rejected, repaired);
  md << "## Totals\n\n" << buf;
  md << "Ground-truth body: whole body in " << whole_body << " of " << runs.size()
     << " runs (every bone of the BVH hierarchy as a capsule, united with the 18-point model), 18 points in " << runs.size() - whole_body
     << " (hand and head as spheres at wrist and nose).\n\n";
  md << "## Runs\n\n| run | truth body | ground truth | first stop | lead (s) | false-alarm frames | rejected | repaired | total ms mean / p99 |\n"
        "|---|---|---|---|---|---|---|---|---|\n";
  for (const RunMetrics& r : runs) {
    const std::string gt = r.true_contact ? "contact " + format_fixed(r.first_contact_s, 3) + " s"
                                          : "clear, closest " + format_fixed(r.min_distance_m, 3) + " m";
    const std::string stop = r.first_stop_s ? format_fixed(*r.first_stop_s, 3) + " s" : "none";
    std::string lead = "-";
    if (r.outcome == RunOutcome::PredictedInTime) lead = format_fixed(r.lead_time_s, 3);
    if (r.outcome == RunOutcome::StoppedBlind) lead = "not predicted; stopped blind";
    if (r.outcome == RunOutcome::Missed) lead = "**MISSED**";
    std::snprintf(buf, sizeof buf, "| %s | %s | %s | %s | %s | %zu | %zu | %zu | %s / %s |\n", r.name.c_str(),
                  std::string(to_string(r.truth_model)).c_str(), gt.c_str(), stop.c_str(),
                  lead.c_str(), r.false_alarm_frames, r.frames_rejected, r.joints_repaired, format_fixed(r.timing.total.mean, 2).c_str(),
                  format_fixed(r.timing.total.p99, 2).c_str());
    md << buf;
  }
  closed_loop_section(md, runs);
  targets_section(md, runs);
  // Plots.
  std::vector<std::string> lead_labels, alarm_labels, colours;
  std::vector<double> lead_values, alarm_values;
  for (const RunMetrics& r : runs) {
    if (r.true_contact) {
      lead_labels.push_back(r.name);
      const bool predicted = r.outcome == RunOutcome::PredictedInTime;
      lead_values.push_back(predicted ? r.lead_time_s : 0.0);
      colours.push_back(predicted ? "steelblue" : "red");
    }
    alarm_labels.push_back(r.name);
    alarm_values.push_back(static_cast<double>(r.false_alarm_frames));
  }
  write(folder / "lead_times.svg", bar_chart("Lead time of the first stop before the true contact (red: not predicted)", "s", lead_labels, lead_values, {}, colours));
  write(folder / "false_alarms.svg", bar_chart("False-alarm frames (a stop with no contact within the window + 0.2 s)", "frames", alarm_labels, alarm_values));
  md << "\n![lead times](lead_times.svg)\n\n![false alarms](false_alarms.svg)\n";
  if (!dither.empty()) {
    static constexpr double kPaperMean[kDitherPoints] = {13.11, 18.29, 15.57, 22.28, 21.42};
    static constexpr double kPaperStd[kDitherPoints] = {5.93, 4.34, 6.03, 3.48, 4.29};
    std::ostringstream dcsv;
    dcsv << "variant,point,run,flicker_start_m,solid_m,band_m\n";
    md << "\n## Dither test (Table I)\n\nRobot still at home; an outstretched hand, after standing 1 s at the start (left out), "
          "approaches each point at 5 cm/s through the "
          "simulated tracker (a camera to the side; with two cameras also one opposite it and above, with three also one behind "
          "the person and above); distances are the ground truth's surface distances, in mm.\n";
    std::vector<std::string> labels;
    std::vector<double> values, errors;
    for (const DitherRun& run : dither) {
      const std::string mode = run.variant.prediction ? std::string(", prediction ") + to_string(*run.variant.prediction) : std::string();
      md << "\n### " << run.variant.name << " (" << run.variant.cameras << (run.variant.cameras == 1 ? " camera" : " cameras") << mode
         << ")\n\n| location | flicker starts at (mean ± sd) | solid from (mean ± sd) | dither band (mean ± sd) | runs blind at contact | "
            "paper: band mean ± sd |\n|---|---|---|---|---|---|\n";
      for (std::size_t k = 0; k < kDitherPoints; ++k) {
        const DitherResult& d = run.points[k];
        for (std::size_t i = 0; i < d.band_m.size(); ++i)
          dcsv << '"' << run.variant.name << "\",\"" << to_string(d.point) << "\"," << i << ',' << d.flicker_start_m[i] << ',' << d.solid_m[i]
               << ',' << d.band_m[i] << '\n';
        const auto mm = [](const std::vector<double>& v) { return format_fixed(1e3 * mean(v), 1) + " ± " + format_fixed(1e3 * stddev(v), 1); };
        std::snprintf(buf, sizeof buf, "| %s | %s | %s | %s | %zu of %zu | %s ± %s |\n", to_string(d.point), mm(d.flicker_start_m).c_str(),
                      mm(d.solid_m).c_str(), mm(d.band_m).c_str(), d.blind_at_contact, d.band_m.size(),
                      format_fixed(kPaperMean[k], 2).c_str(), format_fixed(kPaperStd[k], 2).c_str());
        md << buf;
        labels.push_back(std::string(to_string(d.point)) + " (" + run.variant.name + ")");
        values.push_back(1e3 * mean(d.band_m));
        errors.push_back(1e3 * stddev(d.band_m));
      }
    }
    for (std::size_t k = 0; k < kDitherPoints; ++k) {
      labels.push_back(std::string(to_string(static_cast<DitherPoint>(k))) + " (paper)");
      values.push_back(kPaperMean[k]);
      errors.push_back(kPaperStd[k]);
    }
    write(folder / "dither.csv", dcsv.str());
    write(folder / "dither.svg", bar_chart("Dither band per point, mean ± sd (paper's Table I beside)", "mm", labels, values, errors));
    md << "\n![dither](dither.svg)\n";
  }
  write(folder / "runs.csv", csv.str());
  write(folder / "report.md", md.str());
  return md.str();
}

}  // namespace sweepwatch
