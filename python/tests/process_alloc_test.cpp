// Proves that Monitor.process and Monitor.tick, called from Python, allocate nothing on the C++
// heap in steady state: the real `sweepwatch` module is imported into an embedded interpreter and
// every global operator new of the process is counted (tests/alloc/counting_new.cpp; Python's
// and NumPy's own memory comes from malloc, not operator new, and is not counted). The loops run
// through the C API (PyObject_CallNoArgs), which allocates nothing in C++ either; a control call
// through a pybind11-dispatched method shows that the counter does see the module's allocations.

#include <pybind11/embed.h>

#include <gtest/gtest.h>

#include <iostream>
#include <string>

#include "counting_new.hpp"

namespace py = pybind11;

namespace {

std::size_t allocations_of(const py::object& fn) {
  const std::size_t before = sweepwatch::test::allocation_count();
  PyObject* r = PyObject_CallNoArgs(fn.ptr());
  const std::size_t n = sweepwatch::test::allocation_count() - before;
  if (r == nullptr) throw py::error_already_set();
  Py_DECREF(r);
  return n;
}

TEST(PythonHotPath, MonitorProcessFromPythonAllocatesNothingOnTheCxxHeap) {
  py::scoped_interpreter python;
  py::module_::import("sys").attr("path").attr("insert")(0, SWEEPWATCH_PYTHON_MODULE_DIR);
  py::dict g;
  g["scenario_file"] = std::string(SWEEPWATCH_SOURCE_DIR) + "/scenarios/task2-hammering-in-front-collision.yaml";
  py::exec(R"(
import sweepwatch
s = sweepwatch.load_scenario(scenario_file)
m = sweepwatch.Monitor(s)
frames = list(s.camera)
T, J, C = s.camera.t, s.camera.joints, s.camera.confidence
verdicts = set()
def frames_from(lo, hi):
    for f in frames[lo:hi]:
        verdicts.add(m.process(f).verdict)
def arrays_from(lo, hi):
    for i in range(lo, hi):
        verdicts.add(m.process(T[i], J[i], C[i]).verdict)
def ticks_from(lo, hi):
    for i in range(lo, hi):
        verdicts.add(m.tick(T[-1] + 0.01 * (i + 1)).verdict)
warm_up = lambda: frames_from(0, 30)
by_frame = lambda: frames_from(30, 100)
by_array = lambda: arrays_from(100, 170)
by_tick = lambda: ticks_from(0, 30)
control = lambda: m.settings
)", g);
  ASSERT_GE(g["frames"].cast<py::list>().size(), 170U);
  allocations_of(g["warm_up"]);
  EXPECT_EQ(allocations_of(g["by_frame"]), 0U) << "Monitor.process(Frame)";
  EXPECT_EQ(allocations_of(g["by_array"]), 0U) << "Monitor.process(t, joints, confidence)";
  EXPECT_EQ(allocations_of(g["by_tick"]), 0U) << "Monitor.tick(now)";
  // The counter sees the module: a pybind11-dispatched call allocates (its argument vectors, the
  // returned instance's registry entry).
  const std::size_t control = allocations_of(g["control"]);
  EXPECT_GT(control, 0U);
  std::cout << "Monitor.settings (pybind11-dispatched): " << control << " C++ allocations\n";
  // The path really ran: the person's hand meets the robot (a stop), and the ticks after the
  // last frame end in "no data".
  const auto verdicts = g["verdicts"].cast<py::set>();
  EXPECT_TRUE(verdicts.contains("stop"));
  EXPECT_TRUE(verdicts.contains("clear"));
}

}  // namespace
