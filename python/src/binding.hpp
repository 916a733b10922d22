#pragma once
// What the files of the `sweepwatch` Python module share: the bind_* function of each area and
// the conversions between NumPy arrays and the library's types (docs/DESIGN.md, "Python
// bindings"). Every conversion checks shapes and values and throws pybind11::value_error /
// type_error with a message naming the argument; nothing here is called with the GIL released.

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include <array>
#include <cstdint>
#include <optional>
#include <string>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "sweepwatch/human/boundary_curves.hpp"
#include "sweepwatch/monitor/monitor.hpp"
#include "sweepwatch/skeleton/skeleton_frame.hpp"

namespace sweepwatch::python {

namespace py = pybind11;

// One function per area, each in its own file, called in this order by module.cpp.
void bind_errors(py::module_& m);    // errors.cpp: InputError and the exception translation
void bind_frames(py::module_& m);    // frames.cpp: Frame, Recording, Profile, read, write
void bind_stages(py::module_& m);    // stages.cpp: filter, repair, boundary curves, Sweep, sweep, check
void bind_robot(py::module_& m);     // robot.cpp: Robot, Trajectory, robot_sweep
void bind_events(py::module_& m);    // event.cpp: the Event type (CPython, no pybind11 instance)
void bind_monitor(py::module_& m);   // monitor.cpp: Settings, Scenario, Monitor, run
void bind_eval(py::module_& m);      // eval.cpp: evaluate

/// sweepwatch.Curves: the boundary curves of one pose and, for a human pose, the frames they were
/// built in (stages.cpp binds it; the monitor returns its newest and predicted curves as one).
struct Curves {
  CurveSet set;
  std::optional<HumanCurveFrames> frames;
};

// --- errors (errors.cpp) ------------------------------------------------------------------------

/// Sets the Python error for the exception in flight (InputError → sweepwatch.InputError with
/// file, line, field; std::invalid_argument → ValueError; pybind11's own; others RuntimeError).
/// For the raw CPython methods (Monitor.process, tick), which pybind11's dispatcher does not wrap.
void set_python_error_from_current_exception() noexcept;

// --- frames (convert.cpp) ------------------------------------------------------------------------

/// A joint given as an index (0–17) or a COCO-18 name ("r_wrist").
Joint joint_arg(const py::handle& j);

/// Fills `out` from a time, an (18, 3) array of positions in metres (a row of NaN: missing) and an
/// optional (18,) confidence in [0, 1] (None: 1 for every present joint). Throws value_error or
/// type_error naming `what` for a wrong shape, a non-finite time, a row partly NaN or infinite, a
/// confidence outside [0, 1]. Allocates nothing on the C++ side when the arrays are already
/// float64 (joints) / float32 or float64 (confidence): NumPy converts anything else, once.
void frame_from_arrays(double t, const py::handle& joints, const py::handle& confidence, SkeletonFrame& out,
                       const char* what = "joints");

/// {repaired joint: the joint it was mapped to} by name.
py::dict mapping_of(const SkeletonFrame& f);

/// (rows, cols) float64 array copied from a matrix.
py::array_t<double> to_array(const Eigen::Isometry3d& T);
py::array_t<double> to_array(const Eigen::Vector3d& v);

/// A 4×4 rigid transform from an array-like; value_error when it is not 4×4, finite, with a
/// rotation block (orthonormal, det +1) and bottom row 0 0 0 1.
Eigen::Isometry3d isometry_arg(const py::handle& a, const char* what);

/// The names of `sweepwatch.JOINTS`, `SEGMENTS`, `BODY_PARTS` as interned Python strings, made once
/// at import (the per-frame Event reads them without allocating).
PyObject* joint_name_object(Joint j) noexcept;
PyObject* body_part_name_object(std::uint32_t part) noexcept;
void make_name_objects(py::module_& m);

/// "accepted", "segment out of tolerance", "non-finite position".
const char* filter_status_name(FilterStatus s) noexcept;

// --- events (event.cpp) -------------------------------------------------------------------------

/// A new sweepwatch.Event holding a copy of `e` (Python's allocator: no C++ heap). Null with a
/// Python error set when out of memory. Needs the GIL.
PyObject* make_event(const MonitorEvent& e) noexcept;

}  // namespace sweepwatch::python
