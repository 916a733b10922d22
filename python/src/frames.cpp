// Frames and recordings: sweepwatch.Frame (one SkeletonFrame), sweepwatch.Recording (the frames of
// one source, as NumPy arrays on demand), the body profile, and the readers and writer.

#include <pybind11/stl.h>
#include <pybind11/stl/filesystem.h>

#include <cmath>
#include <filesystem>
#include <map>
#include <memory>
#include <optional>
#include <utility>

#include "binding.hpp"
#include "sweepwatch/io/recording_jsonl.hpp"
#include "sweepwatch/io/source.hpp"
#include "sweepwatch/skeleton/body_profile.hpp"

namespace sweepwatch::python {
namespace {

using namespace pybind11::literals;

py::array_t<double> joints_array(const SkeletonFrame& f) {
  py::array_t<double> a({static_cast<py::ssize_t>(kJointCount), py::ssize_t{3}});
  auto m = a.mutable_unchecked<2>();
  for (Joint j : kAllJoints)
    for (int k = 0; k < 3; ++k) m(static_cast<py::ssize_t>(index(j)), k) = f[j].position[k];
  return a;
}

// One value per joint of a frame.
template <typename T, typename F>
py::array_t<T> per_joint(const SkeletonFrame& f, F&& value) {
  py::array_t<T> a(static_cast<py::ssize_t>(kJointCount));
  for (Joint j : kAllJoints) a.mutable_at(static_cast<py::ssize_t>(index(j))) = value(f[j]);
  return a;
}

// Per-frame arrays of a recording: one column of every frame.
template <typename T, typename F>
py::array_t<T> per_joint(const Recording& r, F&& value) {
  py::array_t<T> a({static_cast<py::ssize_t>(r.frames.size()), static_cast<py::ssize_t>(kJointCount)});
  auto m = a.template mutable_unchecked<2>();
  for (std::size_t i = 0; i < r.frames.size(); ++i)
    for (Joint j : kAllJoints) m(static_cast<py::ssize_t>(i), static_cast<py::ssize_t>(index(j))) = value(r.frames[i][j]);
  return a;
}

template <typename T, typename F>
py::array_t<T> per_frame(const Recording& r, F&& value) {
  py::array_t<T> a(static_cast<py::ssize_t>(r.frames.size()));
  auto m = a.template mutable_unchecked<1>();
  for (std::size_t i = 0; i < r.frames.size(); ++i) m(static_cast<py::ssize_t>(i)) = value(r.frames[i]);
  return a;
}

// Times must increase per (camera, person), as every reader guarantees (README.md, recording).
void check_time_order(const std::vector<SkeletonFrame>& frames) {
  std::map<std::pair<std::uint32_t, std::uint32_t>, std::pair<double, std::size_t>> last;
  for (std::size_t i = 0; i < frames.size(); ++i) {
    const SkeletonFrame& f = frames[i];
    const auto [it, fresh] = last.try_emplace({f.camera_id, f.person_id}, f.timestamp, i);
    if (!fresh) {
      if (!(f.timestamp > it->second.first))
        throw py::value_error("frame " + std::to_string(i) + ": time " + std::to_string(f.timestamp) + " s is not after frame " +
                              std::to_string(it->second.second) + " (" + std::to_string(it->second.first) +
                              " s) of the same camera and person");
      it->second = {f.timestamp, i};
    }
  }
}

std::size_t frame_index(const Recording& r, py::ssize_t i) {
  const auto n = static_cast<py::ssize_t>(r.frames.size());
  if (i < 0) i += n;
  if (i < 0 || i >= n) throw py::index_error("frame index out of range (the recording has " + std::to_string(n) + " frames)");
  return static_cast<std::size_t>(i);
}

py::dict segments_of(const BodyProfile& p) {
  py::dict d;
  for (Segment s : kAllSegments) {
    const SegmentLimits& l = p[s];
    d[py::str(std::string(segment_name(s)))] =
        py::dict("nominal"_a = l.nominal_m, "tolerance"_a = l.tolerance_m, "stddev"_a = l.stddev_m, "samples"_a = l.samples);
  }
  return d;
}

}  // namespace

void bind_frames(py::module_& m) {
  make_name_objects(m);
  m.attr("MISSING") = static_cast<int>(JointStatus::Missing);
  m.attr("OBSERVED") = static_cast<int>(JointStatus::Observed);
  m.attr("REPAIRED") = static_cast<int>(JointStatus::Repaired);

  py::class_<SkeletonFrame>(m, "Frame",
                            "One skeleton: 18 COCO-18 joints (sweepwatch.JOINTS), positions in metres, NaN for a missing "
                            "joint.\n\nFrame(t, joints, confidence=None, camera=0, person=0): joints an (18, 3) array "
                            "(a row of three NaN: missing), confidence (18,) in [0, 1] (None: 1 for present joints).")
      .def(py::init([](double t, const py::object& joints, const py::object& confidence, std::uint32_t camera, std::uint32_t person) {
             SkeletonFrame f;
             f.camera_id = camera;
             f.person_id = person;
             frame_from_arrays(t, joints, confidence, f);
             return f;
           }),
           "t"_a, "joints"_a, "confidence"_a = py::none(), "camera"_a = 0, "person"_a = 0)
      .def_property(
          "t", [](const SkeletonFrame& f) { return f.timestamp; },
          [](SkeletonFrame& f, double t) {
            if (!std::isfinite(t)) throw py::value_error("frame time must be finite");
            f.timestamp = t;
          },
          "time, s")
      .def_readwrite("camera", &SkeletonFrame::camera_id)
      .def_readwrite("person", &SkeletonFrame::person_id)
      .def_property_readonly("joints", &joints_array, "(18, 3) float64 positions, metres; NaN rows for missing joints (a copy)")
      .def_property_readonly(
          "confidence", [](const SkeletonFrame& f) { return per_joint<float>(f, [](const JointState& s) { return s.confidence; }); },
          "(18,) float32 in [0, 1]; 0 for missing and repaired joints")
      .def_property_readonly(
          "status",
          [](const SkeletonFrame& f) {
            return per_joint<std::uint8_t>(f, [](const JointState& s) { return static_cast<std::uint8_t>(s.status); });
          },
          "(18,) uint8: sweepwatch.MISSING, OBSERVED or REPAIRED")
      .def_property_readonly(
          "mapped_to",
          [](const SkeletonFrame& f) {
            return per_joint<std::uint8_t>(f, [](const JointState& s) { return static_cast<std::uint8_t>(s.mapped_to); });
          },
          "(18,) uint8: the joint each repaired joint was given the position (or rule) of; itself otherwise")
      .def_property_readonly("mapping", &mapping_of, "{repaired joint: the joint it was mapped to}, e.g. {'r_wrist': 'r_elbow'}")
      .def(
          "observe",
          [](SkeletonFrame& f, const py::handle& joint, const py::handle& xyz, float confidence) {
            const auto a = py::array_t<double, py::array::forcecast>::ensure(xyz);
            if (!a || a.ndim() != 1 || a.shape(0) != 3) throw py::value_error("position must be 3 numbers, metres");
            const Eigen::Vector3d p(a.at(0), a.at(1), a.at(2));
            if (!p.allFinite()) throw py::value_error("position must be finite (clear() marks a joint missing)");
            if (!(confidence >= 0.0F && confidence <= 1.0F)) throw py::value_error("confidence must lie in [0, 1]");
            f.observe(joint_arg(joint), p, confidence);
          },
          "joint"_a, "xyz"_a, "confidence"_a = 1.0F, "Marks a joint (index or name) observed at xyz (metres).")
      .def(
          "clear", [](SkeletonFrame& f, const py::handle& joint) { f.clear(joint_arg(joint)); }, "joint"_a,
          "Marks a joint (index or name) missing: position NaN, confidence 0.")
      .def("copy", [](const SkeletonFrame& f) { return f; })
      .def("__copy__", [](const SkeletonFrame& f) { return f; })
      .def("__deepcopy__", [](const SkeletonFrame& f, const py::object&) { return f; }, "memo"_a)
      .def("__repr__", [](const SkeletonFrame& f) {
        return "Frame(t=" + std::to_string(f.timestamp) + ", camera=" + std::to_string(f.camera_id) + ", person=" +
               std::to_string(f.person_id) + ", observed=" + std::to_string(f.count(JointStatus::Observed)) + ", missing=" +
               std::to_string(f.count(JointStatus::Missing)) + ", repaired=" + std::to_string(f.count(JointStatus::Repaired)) + ")";
      });

  py::class_<Recording, std::shared_ptr<Recording>>(
      m, "Recording",
      "The frames of one source, in time order per (camera, person). Indexing gives a Frame (a copy); the "
      "properties t, joints, confidence, status, camera, person give every frame at once as NumPy arrays.")
      .def(py::init([](const std::vector<SkeletonFrame>& frames, const std::string& source, double rate) {
             if (!(rate >= 0.0)) throw py::value_error("rate must be >= 0 Hz (0: unknown)");
             check_time_order(frames);
             auto r = std::make_shared<Recording>();
             r->source = source;
             r->format = "python";
             r->nominal_rate_hz = rate;
             r->frames = frames;
             return r;
           }),
           "frames"_a = std::vector<SkeletonFrame>{}, "source"_a = "python", "rate"_a = 0.0)
      .def_static(
          "from_arrays",
          [](const py::handle& t, const py::handle& joints, const py::handle& confidence, double rate, const std::string& source,
             std::uint32_t camera) {
            const auto ta = py::array_t<double, py::array::forcecast>::ensure(t);
            const auto ja = py::array_t<double, py::array::forcecast>::ensure(joints);
            if (!ta || ta.ndim() != 1) throw py::value_error("t must be a 1-D array of times, s");
            const py::ssize_t n = ta.shape(0);
            if (!ja || ja.ndim() != 3 || ja.shape(0) != n || ja.shape(1) != static_cast<py::ssize_t>(kJointCount) || ja.shape(2) != 3)
              throw py::value_error("joints must have shape (N, 18, 3) with N = len(t) = " + std::to_string(n));
            std::optional<py::array_t<double>> ca;
            if (!confidence.is_none()) {
              ca = py::array_t<double, py::array::forcecast>::ensure(confidence);
              if (!*ca || ca->ndim() != 2 || ca->shape(0) != n || ca->shape(1) != static_cast<py::ssize_t>(kJointCount))
                throw py::value_error("confidence must have shape (N, 18) with N = len(t) = " + std::to_string(n));
            }
            if (!(rate >= 0.0)) throw py::value_error("rate must be >= 0 Hz (0: unknown)");
            auto r = std::make_shared<Recording>();
            r->source = source;
            r->format = "python";
            r->nominal_rate_hz = rate;
            r->frames.resize(static_cast<std::size_t>(n));
            for (py::ssize_t i = 0; i < n; ++i) {
              SkeletonFrame& f = r->frames[static_cast<std::size_t>(i)];
              f.camera_id = camera;
              const std::string what = "joints[" + std::to_string(i) + "]";
              frame_from_arrays(ta.at(i), ja[py::int_(i)], ca ? py::object((*ca)[py::int_(i)]) : py::object(py::none()), f,
                                what.c_str());
            }
            check_time_order(r->frames);
            return r;
          },
          "t"_a, "joints"_a, "confidence"_a = py::none(), "rate"_a = 0.0, "source"_a = "arrays", "camera"_a = 0,
          "A recording from arrays: t (N,), joints (N, 18, 3) with NaN rows for missing joints, confidence (N, 18) or None.")
      .def_readonly("source", &Recording::source)
      .def_readonly("format", &Recording::format)
      .def_readonly("rate", &Recording::nominal_rate_hz, "frame rate stated by the file or the caller, Hz (0: unknown)")
      .def("__len__", [](const Recording& r) { return r.frames.size(); })
      .def("__getitem__", [](const Recording& r, py::ssize_t i) { return r.frames[frame_index(r, i)]; })
      .def(
          "__iter__",
          [](const Recording& r) { return py::make_iterator<py::return_value_policy::copy>(r.frames.begin(), r.frames.end()); },
          py::keep_alive<0, 1>())
      .def_property_readonly(
          "t", [](const Recording& r) { return per_frame<double>(r, [](const SkeletonFrame& f) { return f.timestamp; }); },
          "(N,) float64 frame times, s")
      .def_property_readonly(
          "camera", [](const Recording& r) { return per_frame<std::uint32_t>(r, [](const SkeletonFrame& f) { return f.camera_id; }); })
      .def_property_readonly(
          "person", [](const Recording& r) { return per_frame<std::uint32_t>(r, [](const SkeletonFrame& f) { return f.person_id; }); })
      .def_property_readonly(
          "joints",
          [](const Recording& r) {
            py::array_t<double> a({static_cast<py::ssize_t>(r.frames.size()), static_cast<py::ssize_t>(kJointCount), py::ssize_t{3}});
            auto v = a.mutable_unchecked<3>();
            for (std::size_t i = 0; i < r.frames.size(); ++i)
              for (Joint j : kAllJoints)
                for (int k = 0; k < 3; ++k)
                  v(static_cast<py::ssize_t>(i), static_cast<py::ssize_t>(index(j)), k) = r.frames[i][j].position[k];
            return a;
          },
          "(N, 18, 3) float64 positions, metres; NaN for missing joints")
      .def_property_readonly(
          "confidence", [](const Recording& r) { return per_joint<float>(r, [](const JointState& s) { return s.confidence; }); },
          "(N, 18) float32 in [0, 1]")
      .def_property_readonly(
          "status",
          [](const Recording& r) {
            return per_joint<std::uint8_t>(r, [](const JointState& s) { return static_cast<std::uint8_t>(s.status); });
          },
          "(N, 18) uint8: sweepwatch.MISSING, OBSERVED or REPAIRED")
      .def_property_readonly(
          "stats",
          [](const Recording& r) {
            return py::dict("rejected_by_reason"_a = r.stats.rejected_by_reason, "warnings"_a = r.stats.warnings,
                            "frames_without_person"_a = r.stats.frames_without_person);
          },
          "what the reader noticed: lines dropped by reason (lenient readers), warnings, frames without a person")
      .def("__repr__", [](const Recording& r) {
        return "Recording('" + r.source + "', format='" + r.format + "', frames=" + std::to_string(r.frames.size()) + ")";
      });

  m.def(
      "read",
      [](const std::filesystem::path& path, std::optional<double> rate, std::optional<double> unit, std::optional<double> bvh_scale,
         std::optional<bool> bvh_drop_first, const py::object& placement, std::uint32_t camera) {
        SourceOptions o;
        if (rate && !(*rate > 0.0)) throw py::value_error("rate must be > 0 Hz");
        if (unit && !(*unit > 0.0)) throw py::value_error("unit must be > 0 (metres per file unit)");
        if (bvh_scale && !(*bvh_scale > 0.0)) throw py::value_error("bvh_scale must be > 0 (metres per BVH unit)");
        o.rate_hz = rate;
        o.unit_m = unit.value_or(1.0);
        o.bvh_scale = bvh_scale;
        o.bvh_drop_first_frame = bvh_drop_first;
        if (!placement.is_none()) o.T_world_source = isometry_arg(placement, "placement");
        o.camera_id = camera;
        auto r = std::make_shared<Recording>();
        {
          py::gil_scoped_release release;
          *r = read_source(path, o);
        }
        return r;
      },
      "path"_a, "rate"_a = py::none(), "unit"_a = py::none(), "bvh_scale"_a = py::none(), "bvh_drop_first"_a = py::none(),
      "placement"_a = py::none(), "camera"_a = 0,
      "Reads any supported source (README.md, input formats): .jsonl, .bvh, OpenPose .json or a folder of them, COCO-17 "
      ".json, upper-body .txt. rate (Hz) is required by the formats without time; unit is metres per unit (OpenPose, "
      "COCO-17); placement a 4x4 transform of the source into the cell. Raises sweepwatch.InputError (file, line, field).");

  m.def(
      "write",
      [](const Recording& r, const std::filesystem::path& path) {
        py::gil_scoped_release release;
        write_recording_jsonl(r, path);
      },
      "recording"_a, "path"_a,
      "Writes a recording as a sweepwatch recording (.jsonl): the same frames always give the same bytes.");

  py::class_<BodyProfile>(m, "Profile",
                          "A body profile: the filter's nominal segment lengths and tolerances (§3.2) and the curves' "
                          "body dimensions (§3.3). Profile() is the built-in adult one.")
      .def(py::init([] { return default_adult_profile(); }))
      .def_readwrite("name", &BodyProfile::name)
      .def_property_readonly("segments", &segments_of,
                             "{segment: {nominal, tolerance, stddev, samples}}, metres (sweepwatch.SEGMENTS)")
      .def(
          "set_segment",
          [](BodyProfile& p, const std::string& name, std::optional<double> nominal, std::optional<double> tolerance) {
            const auto s = segment_from_name(name);
            if (!s) throw py::value_error("unknown segment '" + name + "' (sweepwatch.SEGMENTS)");
            if (nominal && !(*nominal > 0.0)) throw py::value_error("nominal length must be > 0 m");
            if (tolerance && !(*tolerance > 0.0)) throw py::value_error("tolerance must be > 0 m");
            if (nominal) p[*s].nominal_m = *nominal;
            if (tolerance) p[*s].tolerance_m = *tolerance;
          },
          "segment"_a, "nominal"_a = py::none(), "tolerance"_a = py::none())
      .def("save", [](const BodyProfile& p, const std::filesystem::path& path) { save_body_profile(p, path); }, "path"_a,
           "Writes the profile as YAML (README.md, body profile).")
      .def("__repr__", [](const BodyProfile& p) { return "Profile('" + p.name + "')"; });
  m.def("load_profile", &load_body_profile, "path"_a,
        "Reads a body profile (YAML, as `sweepwatch calibrate` writes). Raises sweepwatch.InputError.");
}

}  // namespace sweepwatch::python
