// The pipeline's stages as functions on frames and arrays: the filter (§3.2) with its reason,
// repair (§3.4) with its mapping, the boundary curves (§3.3), the sweep of a pose sequence (§3.5)
// into a sweepwatch.Sweep, and the spatio-temporal check (§4).

#include <pybind11/stl.h>
#include <pybind11/stl/filesystem.h>

#include <algorithm>
#include <filesystem>
#include <limits>
#include <memory>
#include <optional>
#include <tuple>
#include <utility>
#include <vector>

#include "binding.hpp"
#include "sweepwatch/collision/collision_check.hpp"
#include "sweepwatch/human/boundary_curves.hpp"
#include "sweepwatch/io/ply.hpp"
#include "sweepwatch/scenario/replay.hpp"
#include "sweepwatch/skeleton/frame_cleaning.hpp"
#include "sweepwatch/sweep/sweep.hpp"

namespace sweepwatch::python {

/// A row of Sweep.intervals: the voxel (index into Sweep.centres), its occupancy and label.
struct IntervalRow {
  std::int64_t voxel;
  double t_begin;
  double t_end;
  std::uint32_t label;
};

namespace {

using namespace pybind11::literals;

const BodyProfile& profile_or_default(const BodyProfile* p) {
  static const BodyProfile adult = default_adult_profile();
  return p != nullptr ? *p : adult;
}

struct Repaired {
  RepairResult result;
  SkeletonFrame frame;
};

struct Collision {
  CollisionResult result;
  std::vector<VoxelKey> colliding;
  double spacing = 0.0;
};

Curves human_curves(const SkeletonFrame& f, const BodyProfile& profile, const char* what) {
  Curves c{make_human_curve_set(), HumanCurveFrames{}};
  switch (build_human_curves(f, profile, c.set, &*c.frames)) {
    case CurveStatus::Ok: return c;
    case CurveStatus::NotRepaired:
      throw py::value_error(std::string(what) + ": a joint is missing; boundary curves need a repaired frame (sweepwatch.repair)");
    case CurveStatus::NonFinite: throw py::value_error(std::string(what) + ": a joint position is not finite");
  }
  throw py::value_error(std::string(what) + ": boundary curves failed");
}

// The voxels of a volume sorted by key, so that every array of a Sweep comes out in one
// deterministic order whatever the hash table's.
std::vector<std::pair<VoxelKey, std::uint32_t>> sorted_voxels(const SweptVolume& v) {
  std::vector<std::pair<VoxelKey, std::uint32_t>> out;
  out.reserve(v.voxel_count());
  v.for_each_voxel([&](VoxelKey k, std::uint32_t head) { out.emplace_back(k, head); });
  std::sort(out.begin(), out.end());
  return out;
}

py::array_t<double> centres_of(const std::vector<VoxelKey>& keys, double h) {
  py::array_t<double> a({static_cast<py::ssize_t>(keys.size()), py::ssize_t{3}});
  auto m = a.mutable_unchecked<2>();
  for (std::size_t i = 0; i < keys.size(); ++i) {
    const Eigen::Vector3d c = voxel_center(keys[i], h);
    for (int k = 0; k < 3; ++k) m(static_cast<py::ssize_t>(i), k) = c[k];
  }
  return a;
}

std::vector<VoxelKey> keys_of(const SweptVolume& v) {
  std::vector<VoxelKey> keys;
  for (const auto& [k, head] : sorted_voxels(v)) keys.push_back(k);
  return keys;
}

py::object optional_float(bool present, double v) { return present ? py::object(py::float_(v)) : py::object(py::none()); }

}  // namespace

void bind_stages(py::module_& m) {
  PYBIND11_NUMPY_DTYPE(IntervalRow, voxel, t_begin, t_end, label);

  py::class_<FilterResult>(m, "FilterResult", "The plausibility filter's verdict on one frame (§3.2) and, when rejected, why.")
      .def_property_readonly("accepted", &FilterResult::accepted)
      .def("__bool__", &FilterResult::accepted)
      .def_property_readonly("status", [](const FilterResult& r) { return filter_status_name(r.status); },
                             "'accepted', 'segment out of tolerance' or 'non-finite position'")
      .def_property_readonly(
          "segment",
          [](const FilterResult& r) {
            return r.status == FilterStatus::SegmentOutOfTolerance ? py::object(py::str(std::string(segment_name(r.segment)))) : py::none();
          },
          "the segment furthest outside its tolerance (None unless rejected for a length)")
      .def_property_readonly(
          "joint",
          [](const FilterResult& r) {
            return r.status == FilterStatus::NonFinitePosition ? py::reinterpret_borrow<py::object>(joint_name_object(r.joint)) : py::none();
          },
          "the joint with a non-finite position (None unless rejected for one)")
      .def_property_readonly("measured", [](const FilterResult& r) { return optional_float(r.status == FilterStatus::SegmentOutOfTolerance, r.measured_m); })
      .def_property_readonly("nominal", [](const FilterResult& r) { return optional_float(r.status == FilterStatus::SegmentOutOfTolerance, r.nominal_m); })
      .def_property_readonly("tolerance", [](const FilterResult& r) { return optional_float(r.status == FilterStatus::SegmentOutOfTolerance, r.tolerance_m); })
      .def_readonly("segments_checked", &FilterResult::segments_checked, "segments with both ends observed")
      .def_property_readonly("reason", [](const FilterResult& r) { return rejection_reason(CleanResult{r, {}}); },
                             "short reason for counting, e.g. 'r_forearm out of tolerance' ('' when accepted)")
      .def_property_readonly("detail", [](const FilterResult& r) { return rejection_detail(CleanResult{r, {}}); },
                             "reason with the figures, e.g. 'r_forearm 0.612 m, nominal 0.250 ± 0.150 m'")
      .def("__repr__", [](const FilterResult& r) {
        return std::string("FilterResult(") + (r.accepted() ? "accepted" : "'" + rejection_detail(CleanResult{r, {}}) + "'") + ")";
      });
  m.def(
      "filter", [](const SkeletonFrame& f, const BodyProfile* profile) { return check_plausibility(f, profile_or_default(profile)); },
      "frame"_a, "profile"_a = py::none(),
      "The plausibility filter of §3.2: judges the segments whose two ends are observed against the profile "
      "(default: the built-in adult one). Returns a FilterResult.");

  py::class_<Repaired>(m, "RepairResult", "Repair's outcome (§3.4): the repaired frame and what each joint was mapped to.")
      .def_property_readonly("ok", [](const Repaired& r) { return r.result.ok(); })
      .def("__bool__", [](const Repaired& r) { return r.result.ok(); })
      .def_property_readonly("status", [](const Repaired& r) { return to_string(r.result.status); },
                             "'repaired', 'neck missing', 'r_hip missing' or 'l_hip missing'")
      .def_property_readonly("joints_repaired", [](const Repaired& r) { return r.result.joints_repaired; })
      .def_readonly("frame", &Repaired::frame, "the repaired frame (unchanged when not ok)")
      .def_property_readonly("mapping", [](const Repaired& r) { return mapping_of(r.frame); },
                             "{repaired joint: the joint it was mapped to}, e.g. {'r_wrist': 'r_elbow'}")
      .def("__repr__", [](const Repaired& r) {
        return std::string("RepairResult('") + to_string(r.result.status) + "', joints_repaired=" +
               std::to_string(r.result.joints_repaired) + ")";
      });
  m.def(
      "repair",
      [](const SkeletonFrame& f, const BodyProfile* profile) {
        Repaired r{{}, f};
        r.result = repair(r.frame, profile_or_default(profile));
        return r;
      },
      "frame"_a, "profile"_a = py::none(),
      "Occlusion repair of §3.4 on a copy of the frame: a missing joint takes its nearest present ancestor's position, "
      "the nose is approximated. Needs the neck and both hips. Returns a RepairResult (frame, mapping).");

  py::class_<Curves>(m, "Curves", "Boundary curves of one pose (§3.3): points with a label each, grouped into curves.")
      .def_property_readonly(
          "points",
          [](const Curves& c) {
            py::array_t<double> a({static_cast<py::ssize_t>(c.set.points.size()), py::ssize_t{3}});
            auto v = a.mutable_unchecked<2>();
            for (std::size_t i = 0; i < c.set.points.size(); ++i)
              for (int k = 0; k < 3; ++k) v(static_cast<py::ssize_t>(i), k) = c.set.points[i][k];
            return a;
          },
          "(N, 3) float64, metres (world)")
      .def_property_readonly("labels", [](const Curves& c) { return py::array_t<std::uint32_t>(static_cast<py::ssize_t>(c.set.labels.size()), c.set.labels.data()); },
                             "(N,) uint32: the label of the segment starting at each point (curve << 16 | segment << 8 | body part)")
      .def_property_readonly(
          "body_part",
          [](const Curves& c) {
            py::array_t<std::uint8_t> a(static_cast<py::ssize_t>(c.set.labels.size()));
            for (std::size_t i = 0; i < c.set.labels.size(); ++i)
              a.mutable_at(static_cast<py::ssize_t>(i)) = static_cast<std::uint8_t>(label_body_part(c.set.labels[i]));
            return a;
          },
          "(N,) uint8 index into sweepwatch.BODY_PARTS")
      .def_property_readonly(
          "curves",
          [](const Curves& c) {
            py::list l;
            for (const Curve& k : c.set.curves) l.append(py::make_tuple(k.first, k.count, k.closed));
            return l;
          },
          "[(first point, point count, closed)]: primary curve, then the side profiles")
      .def_property_readonly("torso_frame", [](const Curves& c) { return c.frames ? py::object(to_array(c.frames->torso.T)) : py::none(); },
                             "4x4 T_world_torso (eqs 1-7): columns u_x, u_y, u_z, origin at the neck")
      .def_property_readonly("head_frame", [](const Curves& c) { return c.frames ? py::object(to_array(c.frames->head.T)) : py::none(); },
                             "4x4 T_world_head (eqs 11-17): columns h_x, h_y, h_z, origin at the nose")
      .def("__len__", [](const Curves& c) { return c.set.points.size(); })
      .def("__repr__", [](const Curves& c) {
        return "Curves(" + std::to_string(c.set.curves.size()) + " curves, " + std::to_string(c.set.points.size()) + " points)";
      });
  m.def(
      "boundary_curves",
      [](const SkeletonFrame& f, const BodyProfile* profile) { return human_curves(f, profile_or_default(profile), "frame"); },
      "frame"_a, "profile"_a = py::none(),
      "The human boundary curves of §3.3 for a repaired frame: the 27-point primary curve and five side profiles.");

  py::class_<SweptVolume, std::shared_ptr<SweptVolume>>(
      m, "Sweep",
      "A swept volume (§3.5): occupied voxels of the grid, each with the time intervals in which it is occupied and "
      "the label of what occupied it. Voxels come in ascending key order.")
      .def_property_readonly("spacing", &SweptVolume::spacing, "grid spacing, m")
      .def_property_readonly("merge_gap", &SweptVolume::merge_gap, "intervals of a voxel closer than this were merged, s")
      .def("__len__", &SweptVolume::voxel_count)
      .def_property_readonly("voxel_count", &SweptVolume::voxel_count)
      .def_property_readonly("interval_count", &SweptVolume::interval_count)
      .def_property_readonly("t_min", &SweptVolume::t_min, "earliest occupancy, s")
      .def_property_readonly("t_max", &SweptVolume::t_max, "latest occupancy, s")
      .def_property_readonly("samples", &SweptVolume::samples, "surface samples added")
      .def_property_readonly("memory_bytes", &SweptVolume::memory_bytes)
      .def_property_readonly(
          "keys",
          [](const SweptVolume& v) {
            const std::vector<VoxelKey> k = keys_of(v);
            return py::array_t<std::uint64_t>(static_cast<py::ssize_t>(k.size()), k.data());
          },
          "(N,) uint64 packed voxel keys")
      .def_property_readonly(
          "indices",
          [](const SweptVolume& v) {
            const std::vector<VoxelKey> k = keys_of(v);
            py::array_t<std::int32_t> a({static_cast<py::ssize_t>(k.size()), py::ssize_t{3}});
            auto out = a.mutable_unchecked<2>();
            for (std::size_t i = 0; i < k.size(); ++i) {
              const Eigen::Vector3i idx = unpack_voxel(k[i]);
              for (int c = 0; c < 3; ++c) out(static_cast<py::ssize_t>(i), c) = idx[c];
            }
            return a;
          },
          "(N, 3) int32 voxel indices: voxel (i, j, k) covers [i h, (i+1) h) x ... in the world frame")
      .def_property_readonly("centres", [](const SweptVolume& v) { return centres_of(keys_of(v), v.spacing()); },
                             "(N, 3) float64 voxel centres, metres (world)")
      .def_property_readonly(
          "intervals",
          [](const SweptVolume& v) {
            std::vector<IntervalRow> rows;
            rows.reserve(v.interval_count());
            std::int64_t i = 0;
            for (const auto& [key, head] : sorted_voxels(v)) {
              const std::size_t first = rows.size();
              for (auto n = head; n != SweptVolume::kNone; n = v.node(n).next) {
                const OccupancyInterval& iv = v.node(n).interval;
                rows.push_back({i, iv.t_begin, iv.t_end, iv.label});
              }
              // A voxel's list order depends on how it was filled (merged or loaded): by time instead.
              std::sort(rows.begin() + static_cast<std::ptrdiff_t>(first), rows.end(), [](const IntervalRow& a, const IntervalRow& b) {
                return std::tie(a.t_begin, a.t_end, a.label) < std::tie(b.t_begin, b.t_end, b.label);
              });
              ++i;
            }
            return py::array_t<IntervalRow>(static_cast<py::ssize_t>(rows.size()), rows.data());
          },
          "(M,) structured array, by voxel then time: voxel (row of centres), t_begin, t_end (s), label (human: curve << 16 | segment << 8 | "
          "body part; robot: 0-based link)")
      .def(
          "slice",
          [](const SweptVolume& v, double t0, double t1) { return std::make_shared<SweptVolume>(slice_in_time(v, t0, t1)); },
          "t0"_a, "t1"_a, "The voxels occupied at some time in [t0, t1], with those intervals.")
      .def(
          "write_ply", [](const SweptVolume& v, const std::filesystem::path& path) { write_sweep_ply(path, v); }, "path"_a,
          "Writes the sweep as a PLY point cloud (colour and the scalar 'time' by occupancy time).")
      .def("__repr__", [](const SweptVolume& v) {
        return "Sweep(" + std::to_string(v.voxel_count()) + " voxels, " + std::to_string(v.interval_count()) + " intervals, " +
               std::to_string(v.spacing()) + " m grid)";
      });

  m.def(
      "sweep",
      [](const py::sequence& poses, const std::vector<double>& times, double grid, bool interior, double merge_gap,
         const BodyProfile* profile, std::uint32_t max_samples_per_primitive) {
        if (poses.size() != times.size())
          throw py::value_error("poses and times differ in length: " + std::to_string(poses.size()) + " and " +
                                std::to_string(times.size()));
        if (poses.size() == 0) throw py::value_error("sweep needs at least one pose");
        std::vector<CurveSet> sets;
        for (std::size_t k = 0; k < poses.size(); ++k) {
          const py::object p = poses[k];
          const std::string what = "poses[" + std::to_string(k) + "]";
          if (py::isinstance<Curves>(p))
            sets.push_back(p.cast<const Curves&>().set);
          else if (py::isinstance<SkeletonFrame>(p))
            sets.push_back(human_curves(p.cast<const SkeletonFrame&>(), profile_or_default(profile), what.c_str()).set);
          else
            throw py::type_error(what + " is neither a Frame nor Curves");
        }
        auto out = std::make_shared<SweptVolume>(grid, merge_gap);
        SweepOptions o;
        o.interior = interior;
        o.max_samples_per_primitive = max_samples_per_primitive;
        SweepStatus s;
        {
          py::gil_scoped_release release;
          s = sweep_sequence(sets, times, o, *out);
        }
        if (s != SweepStatus::Ok) throw py::value_error(std::string("sweep failed: ") + to_string(s));
        return out;
      },
      "poses"_a, "times"_a, "grid"_a = kDefaultGridSpacing_m, "interior"_a = true, "merge_gap"_a = 0.0, "profile"_a = py::none(),
      "max_samples_per_primitive"_a = SweepOptions{}.max_samples_per_primitive,
      "The sweep of §3.5 over a pose sequence: poses are repaired Frames (their boundary curves are built) or Curves, "
      "at increasing times (s); patches between consecutive poses and, with interior, each closed curve's solid moving "
      "with it. Returns a Sweep.");

  py::class_<Collision>(m, "Collision", "The spatio-temporal check's answer (§4): the earliest contact, if any.")
      .def_property_readonly("collision", [](const Collision& c) { return c.result.collision; })
      .def("__bool__", [](const Collision& c) { return c.result.collision; })
      .def_property_readonly("t", [](const Collision& c) { return optional_float(c.result.collision, c.result.time); },
                             "earliest time both occupy a colliding place, s (None: no collision)")
      .def_property_readonly("location", [](const Collision& c) { return c.result.collision ? py::object(to_array(c.result.location)) : py::none(); },
                             "centre of that human voxel, m (world)")
      .def_property_readonly("body_part",
                             [](const Collision& c) {
                               return c.result.collision ? py::reinterpret_borrow<py::object>(body_part_name_object(static_cast<std::uint32_t>(label_body_part(c.result.human_label)))) : py::none();
                             })
      .def_property_readonly("curve", [](const Collision& c) { return c.result.collision ? py::object(py::int_(label_curve(c.result.human_label))) : py::none(); })
      .def_property_readonly("segment", [](const Collision& c) { return c.result.collision ? py::object(py::int_(label_segment(c.result.human_label))) : py::none(); })
      .def_property_readonly("link", [](const Collision& c) { return c.result.collision ? py::object(py::int_(c.result.robot_label + 1)) : py::none(); },
                             "robot link 1-6, as in the events")
      .def_property_readonly("voxels", [](const Collision& c) { return c.result.colliding_voxels; }, "colliding human voxels")
      .def_property_readonly(
          "colliding",
          [](const Collision& c) {
            std::vector<VoxelKey> k = c.colliding;
            std::sort(k.begin(), k.end());
            return centres_of(k, c.spacing);
          },
          "(K, 3) centres of the colliding human voxels, m")
      .def("__repr__", [](const Collision& c) {
        if (!c.result.collision) return std::string("Collision(None)");
        return "Collision(t=" + std::to_string(c.result.time) + ", " +
               std::string(body_part_name(label_body_part(c.result.human_label))) + ", link " + std::to_string(c.result.robot_label + 1) +
               ", " + std::to_string(c.result.colliding_voxels) + " voxels)";
      });
  m.def(
      "check",
      [](const SweptVolume& human, const SweptVolume& robot, double safety_margin, double time_tolerance) {
        if (!(safety_margin >= 0.0) || !(time_tolerance >= 0.0)) throw py::value_error("safety_margin and time_tolerance must be >= 0");
        Collision c;
        c.spacing = human.spacing();
        c.colliding.reserve(human.voxel_count());
        CheckStatus s;
        {
          py::gil_scoped_release release;
          const CollisionChecker checker(human.spacing(), {safety_margin, time_tolerance});
          s = checker.check(human, robot, c.result, &c.colliding);
        }
        if (s == CheckStatus::GridMismatch)
          throw py::value_error("the sweeps do not share one grid: " + std::to_string(human.spacing()) + " m and " +
                                std::to_string(robot.spacing()) + " m");
        return c;
      },
      "human"_a, "robot"_a, "safety_margin"_a = 0.0, "time_tolerance"_a = 0.0,
      "The spatio-temporal check of §4: a human voxel and a robot voxel (the same, or within safety_margin) occupied at "
      "overlapping times (within time_tolerance). Returns a Collision.");
}

}  // namespace sweepwatch::python
