// The monitor: sweepwatch.Settings (MonitorSettings, named as in a scenario's `monitor:` section),
// sweepwatch.Scenario, sweepwatch.Monitor and sweepwatch.run.
//
// Monitor.process and Monitor.tick are raw CPython methods (METH_FASTCALL), not pybind11 ones:
// pybind11 2.10's dispatcher allocates two std::vector per call (function_call's argument
// lists), and the per-frame call must not allocate on the C++ side. They copy the frame into the
// monitor's own input frame, release the GIL for Monitor::process, and return an Event (a Python
// object from Python's allocator, event.cpp). A lock held for the call refuses a second thread
// on the same monitor instead of racing it.

#include <pybind11/functional.h>
#include <pybind11/stl.h>
#include <pybind11/stl/filesystem.h>

#include <chrono>
#include <cmath>
#include <filesystem>
#include <limits>
#include <memory>
#include <mutex>
#include <optional>
#include <vector>

#include "binding.hpp"
#include "sweepwatch/eval/evaluation.hpp"
#include "sweepwatch/scenario/replay.hpp"
#include "sweepwatch/scenario/scenario.hpp"
#include "sweepwatch/sim/ground_truth.hpp"

namespace sweepwatch::python {
namespace {

using namespace pybind11::literals;

struct PyMonitor {
  std::shared_ptr<const SweptVolume> robot;  // the monitor's checker points into it: kept alive here
  // Monitor(scenario): the robot follows the scenario's schedule, as in `run` (its state is given
  // to the monitor before every call); null for Monitor(settings, robot_sweep).
  std::shared_ptr<const Scenario> scenario;
  std::unique_ptr<Monitor> monitor;
  SkeletonFrame input{};  // the frame of the call in progress, copied in while the GIL is held
  std::mutex busy;
};

class Busy {
 public:
  explicit Busy(PyMonitor& m) : lock_(m.busy, std::try_to_lock) {
    if (!lock_) throw std::runtime_error("this Monitor is in use by another thread: one thread per monitor");
  }

 private:
  std::unique_lock<std::mutex> lock_;
};

PyMonitor& monitor_of(PyObject* self) {
  py::detail::make_caster<PyMonitor> c;
  if (!c.load(self, false)) throw py::type_error("not a sweepwatch.Monitor");
  return py::detail::cast_op<PyMonitor&>(c);
}

// Runs one per-frame call of the monitor without the GIL and returns its event.
template <typename Call>
PyObject* run_without_gil(PyMonitor& pm, Call&& call) {
  PyThreadState* state = PyEval_SaveThread();  // Monitor::process and tick are noexcept
  const MonitorEvent& e = call(*pm.monitor);
  PyEval_RestoreThread(state);
  return make_event(e);
}

PyObject* monitor_process(PyObject* self, PyObject* const* args, Py_ssize_t nargs) {
  try {
    PyMonitor& pm = monitor_of(self);
    const Busy busy(pm);
    if (nargs == 1) {
      py::detail::make_caster<SkeletonFrame> frame;
      if (!frame.load(args[0], false))
        throw py::type_error("process(frame) takes a sweepwatch.Frame; or process(t, joints, confidence=None) with arrays");
      pm.input = py::detail::cast_op<const SkeletonFrame&>(frame);
    } else if (nargs == 2 || nargs == 3) {
      const double t = PyFloat_AsDouble(args[0]);
      if (t == -1.0 && PyErr_Occurred()) throw py::error_already_set();
      pm.input.camera_id = 0;
      pm.input.person_id = 0;
      frame_from_arrays(t, args[1], nargs == 3 ? py::handle(args[2]) : py::handle(Py_None), pm.input);
    } else {
      throw py::type_error("process(frame) or process(t, joints, confidence=None): " + std::to_string(nargs) + " arguments given");
    }
    return run_without_gil(pm, [&](Monitor& m) -> const MonitorEvent& {
      if (pm.scenario) m.observe_robot(planned_robot_state(pm.scenario->schedule, pm.input.timestamp));
      return m.process(pm.input);
    });
  } catch (...) {
    set_python_error_from_current_exception();
    return nullptr;
  }
}

PyObject* monitor_tick(PyObject* self, PyObject* const* args, Py_ssize_t nargs) {
  try {
    PyMonitor& pm = monitor_of(self);
    const Busy busy(pm);
    if (nargs != 1) throw py::type_error("tick(now) takes the time, s");
    const double now = PyFloat_AsDouble(args[0]);
    if (now == -1.0 && PyErr_Occurred()) throw py::error_already_set();
    if (!std::isfinite(now)) throw py::value_error("tick time must be finite");
    return run_without_gil(pm, [&](Monitor& m) -> const MonitorEvent& {
      if (pm.scenario) m.observe_robot(planned_robot_state(pm.scenario->schedule, now));
      return m.tick(now);
    });
  } catch (...) {
    set_python_error_from_current_exception();
    return nullptr;
  }
}

PyMethodDef g_process_def = {
    "process", reinterpret_cast<PyCFunction>(reinterpret_cast<void (*)()>(&monitor_process)), METH_FASTCALL,
    "process(frame) or process(t, joints, confidence=None) -> Event\n\n"
    "One camera frame through the monitor (filter, carry, repair, curves, prediction, sweep, check, verdict), in the world "
    "frame: a sweepwatch.Frame, or a time (s) with an (18, 3) float64 array of positions (NaN rows missing) and an optional "
    "(18,) confidence. Releases the GIL; allocates nothing on the C++ side."};
PyMethodDef g_tick_def = {
    "tick", reinterpret_cast<PyCFunction>(reinterpret_cast<void (*)()>(&monitor_tick)), METH_FASTCALL,
    "tick(now) -> Event\n\nA clock tick without a frame: stop with 'no data' once the last accepted frame is older than the "
    "stale timeout, else the previous verdict holds."};

void add_raw_method(py::handle cls, PyMethodDef* def) {
  PyObject* descr = PyDescr_NewMethod(reinterpret_cast<PyTypeObject*>(cls.ptr()), def);
  if (descr == nullptr || PyObject_SetAttrString(cls.ptr(), def->ml_name, descr) != 0) {
    Py_XDECREF(descr);
    throw py::error_already_set();
  }
  Py_DECREF(descr);
}

py::object event_object(const MonitorEvent& e) {
  PyObject* o = make_event(e);
  if (o == nullptr) throw py::error_already_set();
  return py::reinterpret_steal<py::object>(o);
}

py::list event_list(const std::vector<MonitorEvent>& events) {
  py::list out(events.size());
  for (std::size_t i = 0; i < events.size(); ++i) out[i] = event_object(events[i]);
  return out;
}

std::shared_ptr<const SweptVolume> schedule_sweep(const Scenario& s, const std::optional<std::filesystem::path>& cache, double merge_gap) {
  if (!(merge_gap >= 0.0)) throw py::value_error("merge_gap must be >= 0 s");
  py::gil_scoped_release release;
  return std::make_shared<const SweptVolume>(cache ? cached_schedule_sweep(s, *cache, merge_gap) : sweep_schedule(s, merge_gap));
}

py::dict schedule_entry(const RobotTask& t) {
  return py::dict("name"_a = t.name, "start"_a = t.start_time_s, "end"_a = t.start_time_s + t.trajectory.duration(),
                  "trajectory"_a = t.trajectory);
}

}  // namespace

void bind_monitor(py::module_& m) {
  py::class_<MonitorSettings> settings_class(
      m, "Settings",
      "The monitor's settings, named as in a scenario's `monitor:` section (README.md, scenarios). Settings(**kw): the "
      "library's defaults, then the given ones.");
  settings_class.def(py::init([](const py::kwargs& kw) {
    py::object s = py::cast(MonitorSettings{});
    for (const auto& [key, value] : kw) {
      if (!py::hasattr(s, key)) throw py::type_error("Settings() has no setting '" + key.cast<std::string>() + "'");
      py::setattr(s, key, value);
    }
    return s.cast<MonitorSettings>();
  }));
  settings_class.def_property("grid", [](const MonitorSettings& s) { return s.grid_spacing_m; },
          [](MonitorSettings& s, double v) {
            if (!(v >= kMinGridSpacing_m && v <= kMaxGridSpacing_m)) throw py::value_error("grid must lie in [0.005, 0.05] m");
            s.grid_spacing_m = v;
          },
          "grid spacing, m");
  settings_class.def_property("prediction", [](const MonitorSettings& s) { return to_string(s.prediction.mode); },
          [](MonitorSettings& s, const std::string& name) {
            if (!prediction_mode_from_name(name, s.prediction.mode))
              throw py::value_error("unknown prediction '" + name + "' (paper, none, constant-velocity)");
          },
          "'paper', 'none' or 'constant-velocity'");
  settings_class.def_property("prediction_shift", [](const MonitorSettings& s) { return s.prediction.shift_s; },
          [](MonitorSettings& s, double v) { s.prediction.shift_s = v; }, "s ahead");
  settings_class.def_property("max_prediction_speed", [](const MonitorSettings& s) { return s.prediction.max_speed_mps; },
          [](MonitorSettings& s, double v) { s.prediction.max_speed_mps = v; }, "m/s");
  settings_class.def_property("limb_horizon", [](const MonitorSettings& s) { return s.prediction.limb_horizon_s; },
          [](MonitorSettings& s, double v) { s.prediction.limb_horizon_s = v; }, "s");
  settings_class.def_property("velocity_time_constant", [](const MonitorSettings& s) { return s.prediction.velocity_time_constant_s; },
          [](MonitorSettings& s, double v) { s.prediction.velocity_time_constant_s = v; }, "s");
  settings_class.def_property("carry_hidden", [](const MonitorSettings& s) { return s.carry.hidden_s; },
          [](MonitorSettings& s, double v) { s.carry.hidden_s = v; }, "s a hidden joint keeps its offset from its parent");
  settings_class.def_property("carry_near_robot", [](const MonitorSettings& s) { return s.carry.near_robot_m; },
          [](MonitorSettings& s, double v) { s.carry.near_robot_m = v; }, "m");
  settings_class.def_property("carry_hands", [](const MonitorSettings& s) { return s.carry.hands_while_hidden; },
          [](MonitorSettings& s, bool v) { s.carry.hands_while_hidden = v; }, "a hidden hand is carried while hidden");
  settings_class.def_property("plausibility", [](const MonitorSettings& s) { return to_string(s.plausibility); },
          [](MonitorSettings& s, const std::string& name) {
            if (!plausibility_rule_from_name(name, s.plausibility))
              throw py::value_error("unknown plausibility '" + name + "' (whole-frame, per-joint)");
          },
          "'whole-frame' (the paper's §3.2) or 'per-joint' (drop_wild_joints; README, \"Filter\")");
  settings_class.def_property("resume_after", [](const MonitorSettings& s) { return s.reaction.resume_after_s; },
          [](MonitorSettings& s, double v) { s.reaction.resume_after_s = v; }, "s without a predicted contact before a stop is left");
  settings_class.def_property("speed_ramp_up", [](const MonitorSettings& s) { return s.reaction.speed_ramp_up_per_s; },
          [](MonitorSettings& s, double v) { s.reaction.speed_ramp_up_per_s = v; }, "1/s: how fast the speed scale may rise");
  settings_class.def_property("human_speed", [](const MonitorSettings& s) { return s.reaction.human_speed_mps; },
          [](MonitorSettings& s, double v) { s.reaction.human_speed_mps = v; }, "m/s: v_h when the prediction estimates none");
  settings_class.def_property("reaction_cycle", [](const MonitorSettings& s) { return s.reaction.cycle_s; },
          [](MonitorSettings& s, double v) { s.reaction.cycle_s = v; }, "s: the monitor's cycle in the reaction time");
  settings_class.def_property("camera_period", [](const MonitorSettings& s) { return s.reaction.camera_period_s; },
          [](MonitorSettings& s, double v) { s.reaction.camera_period_s = v; }, "s: one camera period, in the reaction time");
  settings_class.def_property("intrusion", [](const MonitorSettings& s) { return s.reaction.intrusion_m; },
          [](MonitorSettings& s, double v) { s.reaction.intrusion_m = v; }, "m: C of the protective separation distance");
  settings_class.def_property("stopping", [](const MonitorSettings& s) {
            const StoppingProfile& p = s.reaction.stopping;
            return py::dict("time"_a = p.stopping_time_s, "distance"_a = p.stopping_distance_m, "reference_speed"_a = p.reference_speed_mps,
                            "source"_a = p.source);
          },
          [](MonitorSettings& s, const py::dict& d) {
            StoppingProfile p;
            p.stopping_time_s = d["time"].cast<double>();
            p.stopping_distance_m = d["distance"].cast<double>();
            p.reference_speed_mps = d["reference_speed"].cast<double>();
            p.source = d.contains("source") ? d["source"].cast<std::string>() : std::string("python");
            s.reaction.stopping = p;
          },
          "the robot's stop: {time (s), distance (m), reference_speed (m/s), source}");
  settings_class.def_property("stale_timeout", [](const MonitorSettings& s) { return s.stale_timeout_s; },
          [](MonitorSettings& s, double v) { s.stale_timeout_s = v; }, "s without an accepted frame before 'no data'");
  settings_class.def_property("safety_margin", [](const MonitorSettings& s) { return s.collision.safety_margin_m; },
          [](MonitorSettings& s, double v) { s.collision.safety_margin_m = v; }, "m, voxel neighbourhood in the check");
  settings_class.def_property("time_tolerance", [](const MonitorSettings& s) { return s.collision.time_tolerance_s; },
          [](MonitorSettings& s, double v) { s.collision.time_tolerance_s = v; }, "s");
  settings_class.def_property("interior", [](const MonitorSettings& s) { return s.sweep.interior; },
          [](MonitorSettings& s, bool v) { s.sweep.interior = v; }, "sweep the body's interior as a solid, not its surface alone");
  settings_class.def_readwrite("profile", &MonitorSettings::profile, "the body profile (sweepwatch.Profile)");
  settings_class.def("__repr__", [](const MonitorSettings& s) {
    return "Settings(grid=" + std::to_string(s.grid_spacing_m) + ", prediction='" + to_string(s.prediction.mode) +
           "', prediction_shift=" + std::to_string(s.prediction.shift_s) + ", resume_after=" + std::to_string(s.reaction.resume_after_s) + ")";
  });

  py::class_<Scenario, std::shared_ptr<Scenario>>(
      m, "Scenario",
      "A scenario (README.md, scenarios): the person's recording placed in the cell, what the camera delivers, the "
      "robot, its task schedule and the monitor's settings. Read-only: pass other settings to Monitor or run.")
      .def_readonly("name", &Scenario::name)
      .def_readonly("description", &Scenario::description)
      .def_property_readonly("file", [](const Scenario& s) { return s.file; })
      .def_property_readonly("human", [](const Scenario& s) { return std::make_shared<Recording>(s.human); },
                             "the recording placed in the cell, full rate (the ground truth's input)")
      .def_property_readonly("camera", [](const Scenario& s) { return std::make_shared<Recording>(s.camera); },
                             "what the monitor receives: the human at the camera rate, or the simulated tracker's frames")
      .def_readonly("camera_rate", &Scenario::camera_rate_hz, "Hz")
      .def_readonly("robot", &Scenario::robot, "the robot (link radii without the margin)")
      .def_readonly("robot_margin", &Scenario::robot_margin_m, "m added to every link radius in the robot's sweep")
      .def_property_readonly("settings", [](const Scenario& s) { return s.monitor; }, "the monitor's settings (a copy)")
      .def_readonly("t_begin", &Scenario::t_begin, "first camera frame, s")
      .def_readonly("t_end", &Scenario::t_end, "last camera frame + prediction shift, s")
      .def_property_readonly(
          "schedule",
          [](const Scenario& s) {
            py::list l;
            for (const RobotTask& t : s.schedule) l.append(schedule_entry(t));
            return l;
          },
          "the robot's tasks on the scenario clock: [{name, start, end, trajectory}], holds filling the gaps")
      .def(
          "robot_sweep", [](const Scenario& s, const std::optional<std::filesystem::path>& cache, double merge_gap) {
            return std::const_pointer_cast<SweptVolume>(schedule_sweep(s, cache, merge_gap));
          },
          "cache"_a = py::none(), "merge_gap"_a = 0.1,
          "The robot's sweep of the whole schedule, radii grown by the margin, on the monitor's grid. cache=PATH as "
          "`sweepwatch run --robot-sweep PATH`: loaded when it matches, written when absent, refused (InputError) otherwise.")
      .def(
          "ground_truth",
          [](const Scenario& s, double step) {
            if (!(step > 0.0 && step <= 0.002)) throw py::value_error("step must lie in (0, 0.002] s");
            GroundTruth g;
            {
              py::gil_scoped_release release;
              g = scenario_ground_truth(s, step);
            }
            py::list contacts;
            for (const ContactInterval& c : g.contacts)
              contacts.append(py::dict("begin"_a = c.begin_s, "end"_a = c.end_s,
                                       "body_part"_a = py::handle(body_part_name_object(static_cast<std::uint32_t>(c.body_part))),
                                       "link"_a = c.link + 1));
            return py::dict("contacts"_a = contacts, "min_distance"_a = g.min_distance_m, "min_distance_time"_a = g.min_distance_time_s,
                            "step"_a = g.step_s, "body_model"_a = std::string(to_string(g.body_model)));
          },
          "step"_a = 0.002,
          "The independent ground truth (capsules every `step` s, `sweepwatch truth`): {contacts: [{begin, end, body_part, "
          "link}], min_distance, min_distance_time, step, body_model ('whole body': every bone of a BVH source; else "
          "'18 points')}.")
      .def(
          "distance",
          [](const Scenario& s, const std::vector<double>& times) {
            for (double t : times)
              if (!std::isfinite(t)) throw py::value_error("times must be finite");
            std::vector<double> d(times.size());
            {
              py::gil_scoped_release release;
              const bool whole_body = scenario_truth_model(s) == TruthBodyModel::WholeBody;
              const std::vector<BoneCapsule> bones = whole_body ? bone_capsules(s.human_hierarchy) : std::vector<BoneCapsule>{};
              std::array<Eigen::Vector3d, kJointCount> p;
              std::vector<Eigen::Vector3d> points;
              RobotPose pose;
              for (std::size_t i = 0; i < times.size(); ++i) {
                forward_kinematics(s.robot, joints_at(s.schedule, times[i]), pose);
                if (whole_body) {
                  hierarchy_positions_at(s.human_hierarchy, times[i], points);
                  d[i] = bones_robot_distance(bones, points, s.robot, pose);
                } else {
                  joint_positions_at(s.human, times[i], p);
                  d[i] = human_robot_distance(p, s.robot, pose, {});
                }
              }
            }
            return py::array_t<double>(static_cast<py::ssize_t>(d.size()), d.data());
          },
          "times"_a,
          "The ground truth's surface distance between the person's capsules (the body model of ground_truth()) and the "
          "robot's links (without the margin) at each time, m (negative: interpenetration).")
      .def("__repr__", [](const Scenario& s) { return "Scenario('" + s.name + "')"; });
  m.def(
      "load_scenario",
      [](const std::filesystem::path& path) {
        py::gil_scoped_release release;
        return std::make_shared<Scenario>(load_scenario(path));
      },
      "path"_a, "Reads and prepares a scenario (YAML). Raises sweepwatch.InputError naming file, line and field.");

  py::class_<PyMonitor> monitor(m, "Monitor",
                                "The per-frame watchdog. Monitor(scenario) sweeps the scenario's robot schedule and "
                                "tells the monitor where the robot is on it at every call, as `run` does; "
                                "Monitor(scenario, robot_sweep) uses the given robot Sweep (on the same grid and clock), "
                                "which it keeps alive; Monitor(settings, robot_sweep) knows no robot state (the reaction "
                                "follows the time to contact alone).");
  monitor.def(py::init([](const py::object& what, std::shared_ptr<SweptVolume> robot_sweep) {
                auto pm = std::make_unique<PyMonitor>();
                MonitorSettings s;
                if (py::isinstance<Scenario>(what)) {
                  pm->scenario = what.cast<std::shared_ptr<Scenario>>();
                  const Scenario& scenario = *pm->scenario;
                  s = scenario.monitor;
                  pm->robot = robot_sweep ? std::shared_ptr<const SweptVolume>(robot_sweep) : schedule_sweep(scenario, std::nullopt, 0.1);
                } else if (py::isinstance<MonitorSettings>(what)) {
                  if (!robot_sweep) throw py::value_error("Monitor(settings, robot_sweep): a robot Sweep is needed with settings");
                  s = what.cast<MonitorSettings>();
                  pm->robot = robot_sweep;
                } else {
                  throw py::type_error("Monitor(scenario_or_settings, robot_sweep=None) takes a Scenario or a Settings");
                }
                py::gil_scoped_release release;
                pm->monitor = std::make_unique<Monitor>(s, *pm->robot, pm->scenario ? &pm->scenario->robot : nullptr);
                return pm;
              }),
              "scenario_or_settings"_a, "robot_sweep"_a = py::none());
  add_raw_method(monitor, &g_process_def);
  add_raw_method(monitor, &g_tick_def);
  monitor
      .def_property_readonly("settings",
                             [](PyMonitor& pm) {
                               const Busy busy(pm);
                               return pm.monitor->settings();
                             })
      .def_property_readonly("robot_sweep", [](PyMonitor& pm) { return std::const_pointer_cast<SweptVolume>(pm.robot); })
      .def_property_readonly("last_event",
                             [](PyMonitor& pm) {
                               const Busy busy(pm);
                               return event_object(pm.monitor->last_event());
                             })
      .def(
          "human_sweep",
          [](PyMonitor& pm) {
            const Busy busy(pm);
            auto out = std::make_shared<SweptVolume>(pm.monitor->settings().grid_spacing_m);
            if (pm.monitor->full_human_sweep(*out) != SweepStatus::Ok) throw std::runtime_error("the last window does not sweep");
            return out;
          },
          "The whole human sweep of the last accepted frame's window (computed now; the monitor's own check sweeps only "
          "the part near the robot).")
      .def(
          "newest_curves",
          [](PyMonitor& pm) {
            const Busy busy(pm);
            return Curves{pm.monitor->newest_curves(), std::nullopt};
          },
          "Boundary curves of the last accepted frame.")
      .def(
          "predicted_curves",
          [](PyMonitor& pm) -> py::object {
            const Busy busy(pm);
            const CurveSet* c = pm.monitor->predicted_curves();
            return c != nullptr ? py::cast(Curves{*c, std::nullopt}) : py::none();
          },
          "constant-velocity: the curves of the predicted pose the last sweep ran to; None otherwise.");

  m.def(
      "run",
      [](const Scenario& scenario, std::shared_ptr<SweptVolume> robot_sweep, const std::optional<MonitorSettings>& settings) {
        std::shared_ptr<const SweptVolume> robot =
            robot_sweep ? std::shared_ptr<const SweptVolume>(robot_sweep) : schedule_sweep(scenario, std::nullopt, 0.1);
        std::vector<MonitorEvent> events;
        {
          py::gil_scoped_release release;
          std::optional<Scenario> changed;
          if (settings) {
            changed = scenario;
            changed->monitor = *settings;
          }
          ReplayOptions o;
          o.on_event = [&](const MonitorEvent& e, const Monitor&, const SkeletonFrame*) { events.push_back(e); };
          replay(changed ? *changed : scenario, *robot, o);
        }
        return event_list(events);
      },
      "scenario"_a, "robot_sweep"_a = py::none(), "settings"_a = py::none(),
      "Replays the scenario's camera frames through a monitor, with clock ticks across gaps, as `sweepwatch run`: "
      "returns every Event (their to_dict() is the --events JSONL).");

  m.def(
      "_time_process",
      [](const Scenario& scenario, const SweptVolume& robot) {
        std::vector<double> ns;
        {
          py::gil_scoped_release release;
          ns.reserve(scenario.camera.frames.size());
          Monitor mon(scenario.monitor, robot);
          for (const SkeletonFrame& f : scenario.camera.frames) {
            const auto t0 = std::chrono::steady_clock::now();
            const MonitorEvent& e = mon.process(f);
            const auto t1 = std::chrono::steady_clock::now();
            ns.push_back(std::chrono::duration<double, std::nano>(t1 - t0).count());
            (void)e;
          }
        }
        return py::array_t<double>(static_cast<py::ssize_t>(ns.size()), ns.data());
      },
      "scenario"_a, "robot_sweep"_a,
      "Benchmark helper (python/bench/bench_process.py): the wall time of Monitor::process per camera frame of the "
      "scenario, in a C++ loop, nanoseconds.");
}

}  // namespace sweepwatch::python
