// The `sweepwatch` Python module (issue 17): the library's readers, stages, monitor and
// evaluation over NumPy arrays. It sits above every module of the library, like apps/
// (docs/DESIGN.md, "Python bindings"); each area is bound in its own file.

#include "binding.hpp"

PYBIND11_MODULE(sweepwatch, m) {
  namespace swp = sweepwatch::python;
  m.doc() =
      "sweepwatch: predictive spatio-temporal collision watchdog for human-robot collaboration.\n\n"
      "Readers (read, write, Recording, Frame), the pipeline's stages (filter, repair, boundary_curves, sweep, check), the "
      "robot (robot, Robot, Trajectory, read_trajectory, robot_sweep), the monitor (load_scenario, Scenario, Settings, "
      "Monitor, Event, run) and the evaluation (evaluate). Units SI, world frame z up, COCO-18 joints (JOINTS).";
  m.attr("__version__") = SWEEPWATCH_VERSION;
  swp::bind_errors(m);
  swp::bind_frames(m);
  swp::bind_stages(m);
  swp::bind_robot(m);
  swp::bind_events(m);
  swp::bind_monitor(m);
  swp::bind_eval(m);
}
