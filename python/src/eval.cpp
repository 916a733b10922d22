// The evaluation: sweepwatch.evaluate(suite) runs every run of a suite file against its ground
// truth, as `sweepwatch eval` does (without the dither test and the reports), and returns the
// per-run metrics as dicts: the columns of runs.csv.

#include <pybind11/functional.h>
#include <pybind11/stl.h>
#include <pybind11/stl/filesystem.h>

#include <filesystem>
#include <functional>
#include <map>
#include <string>

#include "binding.hpp"
#include "sweepwatch/eval/evaluation.hpp"

namespace sweepwatch::python {
namespace {

using namespace pybind11::literals;

py::object optional_float(const std::optional<double>& v) { return v ? py::object(py::float_(*v)) : py::object(py::none()); }

// "met", "missed", or None when the target does not apply to the run.
py::object target(TargetVerdict v) { return v == TargetVerdict::NotApplicable ? py::object(py::none()) : py::object(py::str(to_string(v))); }

py::dict loop_dict(const RobotLoopMetrics& l) {
  return py::dict("contacts_moving"_a = l.contacts_moving, "contacts_stopped"_a = l.contacts_stopped, "productivity"_a = l.productivity,
                  "stopped_s"_a = l.stopped_s, "slowed_s"_a = l.slowed_s, "stop_frames"_a = l.stop_frames,
                  "first_stop"_a = optional_float(l.first_stop_s), "min_distance"_a = l.min_distance_m);
}

py::dict metrics_dict(const RunMetrics& r) {
  py::dict d("name"_a = r.name, "true_contact"_a = r.true_contact, "first_contact"_a = r.true_contact ? py::object(py::float_(r.first_contact_s)) : py::none(),
             "min_distance"_a = r.min_distance_m, "truth_model"_a = std::string(to_string(r.truth_model)),
             "first_stop"_a = optional_float(r.first_stop_s),
             "lead_time"_a = r.true_contact && r.first_stop_s ? py::object(py::float_(r.lead_time_s)) : py::none(),
             "outcome"_a = to_string(r.outcome), "predicted"_a = r.outcome == RunOutcome::PredictedInTime,
             "stopped_blind"_a = r.outcome == RunOutcome::StoppedBlind, "missed"_a = r.outcome == RunOutcome::Missed, "frames"_a = r.frames,
             "stop_frames"_a = r.stop_frames, "false_alarm_frames"_a = r.false_alarm_frames, "slow_frames"_a = r.slow_frames,
             "no_data_events"_a = r.no_data_events, "frames_rejected"_a = r.frames_rejected, "joints_repaired"_a = r.joints_repaired);
  d["joints_occluded"] = r.tracker.joints_occluded;
  d["joints_dropped"] = r.tracker.joints_dropped;
  d["joints_wild"] = r.tracker.joints_wild;
  d["total_ms_mean"] = r.timing.total.mean;
  d["total_ms_p99"] = r.timing.total.p99;
  d["open_loop"] = loop_dict(r.robot);
  d["closed_loop"] = r.closed_loop ? py::object(loop_dict(*r.closed_loop)) : py::object(py::none());
  d["robot_margin"] = r.robot_margin_m;
  d["closest_part"] = std::string(body_part_name(r.truth.closest_part));
  d["closest_link"] = r.truth.closest_link + 1;
  d["closest_link_speed"] = r.truth.closest_link_speed_mps;
  const RunTargets t = run_targets(r);
  d["targets"] = py::dict("no_contact_while_moving"_a = target(t.no_contact_while_moving), "no_missed_contact"_a = target(t.no_missed_contact),
                          "no_stop_when_clear"_a = target(t.no_stop_when_clear), "productivity"_a = target(t.productivity));
  return d;
}

}  // namespace

void bind_eval(py::module_& m) {
  m.def(
      "evaluate",
      [](const std::filesystem::path& suite_file, const std::function<void(std::size_t, std::size_t, const py::dict&)>& progress) {
        Suite suite;
        {
          py::gil_scoped_release release;
          suite = load_suite(suite_file);
        }
        std::map<std::filesystem::path, SweptVolume> robots;  // one robot sweep per scenario file, as `sweepwatch eval`
        py::list out;
        for (std::size_t i = 0; i < suite.runs.size(); ++i) {
          RunMetrics metrics;
          {
            py::gil_scoped_release release;
            const SuiteRun& run = suite.runs[i];
            const Scenario s = load_suite_run(run);
            auto it = robots.find(run.scenario);
            if (it == robots.end()) it = robots.emplace(run.scenario, sweep_schedule(s)).first;
            metrics = evaluate_suite_run(s, it->second);
          }
          py::dict d = metrics_dict(metrics);
          out.append(d);
          if (progress) progress(i + 1, suite.runs.size(), d);
        }
        return out;
      },
      "suite"_a, "progress"_a = py::none(),
      "Runs every run of an evaluation suite file (README.md, evaluation suite) against its ground truth, open loop and "
      "closed loop, as `sweepwatch eval` does without the dither test: a list of dicts, one per run, with the columns of "
      "runs.csv (name, true_contact, first_contact, min_distance, truth_model ('whole body' or '18 points'), first_stop, "
      "lead_time, outcome (as `demo` prints it), predicted, stopped_blind, missed, frames, stop_frames, false_alarm_frames, "
      "slow_frames, no_data_events, frames_rejected, joints_repaired, joints_occluded, joints_dropped, joints_wild, "
      "total_ms_mean, total_ms_p99, robot_margin, closest_part, closest_link (1-based), closest_link_speed), open_loop and "
      "closed_loop (dicts: contacts_moving, contacts_stopped, productivity, stopped_s, slowed_s, stop_frames, first_stop, "
      "min_distance) and targets (no_contact_while_moving, no_missed_contact, no_stop_when_clear, productivity: 'met', "
      "'missed' or None where it does not apply). progress(done, total, run) is called after each run.");
}

}  // namespace sweepwatch::python
