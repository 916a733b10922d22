// Conversions between NumPy arrays and the library's types, with the checks that turn bad input
// into a Python exception naming the argument, never into a crash or a silent zero.

#include <cmath>
#include <cstdio>
#include <string>

#include "binding.hpp"
#include "sweepwatch/human/body_part.hpp"
#include "sweepwatch/skeleton/plausibility_filter.hpp"

namespace sweepwatch::python {
namespace {

std::array<PyObject*, kJointCount> g_joint_names{};
std::array<PyObject*, kBodyPartCount> g_body_part_names{};

std::string number_text(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%g", v);
  return buf;
}

template <typename T>
void read_confidence(const py::array_t<T, py::array::forcecast>& c, SkeletonFrame& out) {
  if (c.ndim() != 1 || c.shape(0) != static_cast<py::ssize_t>(kJointCount))
    throw py::value_error("confidence must have shape (18,), one value per COCO-18 joint");
  const auto v = c.template unchecked<1>();
  for (Joint j : kAllJoints) {
    JointState& s = out[j];
    if (!s.present()) continue;
    const double x = static_cast<double>(v(static_cast<py::ssize_t>(index(j))));
    if (!(x >= 0.0 && x <= 1.0))
      throw py::value_error("confidence[" + std::to_string(index(j)) + "] = " + number_text(x) + " (" +
                            std::string(joint_name(j)) + "): must lie in [0, 1]");
    s.confidence = static_cast<float>(x);
  }
}

}  // namespace

Joint joint_arg(const py::handle& j) {
  if (py::isinstance<py::str>(j)) {
    const std::string name = j.cast<std::string>();
    if (const auto joint = joint_from_name(name)) return *joint;
    throw py::value_error("unknown joint '" + name + "' (COCO-18 names: sweepwatch.JOINTS)");
  }
  if (py::isinstance<py::int_>(j)) {
    const long i = j.cast<long>();
    if (i < 0 || i >= static_cast<long>(kJointCount)) throw py::value_error("joint index " + std::to_string(i) + " outside 0-17");
    return static_cast<Joint>(i);
  }
  throw py::type_error("a joint is an index 0-17 or a name such as 'r_wrist'");
}

void frame_from_arrays(double t, const py::handle& joints, const py::handle& confidence, SkeletonFrame& out, const char* what) {
  if (!std::isfinite(t)) throw py::value_error(std::string("frame time must be finite, got ") + number_text(t));
  const auto p = py::array_t<double, py::array::forcecast>::ensure(joints);
  if (!p) throw py::type_error(std::string(what) + " must be an array of shape (18, 3), metres (NaN rows: missing joints)");
  if (p.ndim() != 2 || p.shape(0) != static_cast<py::ssize_t>(kJointCount) || p.shape(1) != 3) {
    std::string shape = "(";
    for (py::ssize_t d = 0; d < p.ndim(); ++d) shape += (d ? ", " : "") + std::to_string(p.shape(d));
    throw py::value_error(std::string(what) + " must have shape (18, 3), one row per COCO-18 joint; got " + shape +
                          (p.ndim() == 1 ? ",)" : ")"));
  }
  const auto a = p.unchecked<2>();
  out.timestamp = t;
  for (Joint j : kAllJoints) {
    const auto r = static_cast<py::ssize_t>(index(j));
    const Eigen::Vector3d x(a(r, 0), a(r, 1), a(r, 2));
    const int nan = std::isnan(x.x()) + std::isnan(x.y()) + std::isnan(x.z());
    if (nan == 3) {
      out.clear(j);
    } else if (nan == 0 && x.allFinite()) {
      out.observe(j, x, 1.0F);
    } else {
      throw py::value_error(std::string(what) + "[" + std::to_string(r) + "] (" + std::string(joint_name(j)) + ") = (" +
                            number_text(x.x()) + ", " + number_text(x.y()) + ", " + number_text(x.z()) +
                            "): a missing joint is a row of three NaN; anything else must be finite");
    }
  }
  if (confidence.is_none()) return;
  if (py::isinstance<py::array_t<float>>(confidence)) {
    read_confidence(py::array_t<float, py::array::forcecast>::ensure(confidence), out);
    return;
  }
  const auto c = py::array_t<double, py::array::forcecast>::ensure(confidence);
  if (!c) throw py::type_error("confidence must be an array of shape (18,) in [0, 1], or None");
  read_confidence(c, out);
}

py::array_t<double> to_array(const Eigen::Isometry3d& T) {
  py::array_t<double> a({4, 4});
  auto m = a.mutable_unchecked<2>();
  for (int r = 0; r < 4; ++r)
    for (int c = 0; c < 4; ++c) m(r, c) = T.matrix()(r, c);
  return a;
}

py::array_t<double> to_array(const Eigen::Vector3d& v) {
  py::array_t<double> a(3);
  auto m = a.mutable_unchecked<1>();
  for (int i = 0; i < 3; ++i) m(i) = v[i];
  return a;
}

Eigen::Isometry3d isometry_arg(const py::handle& h, const char* what) {
  const auto a = py::array_t<double, py::array::forcecast>::ensure(h);
  if (!a || a.ndim() != 2 || a.shape(0) != 4 || a.shape(1) != 4)
    throw py::value_error(std::string(what) + " must be a 4x4 rigid transform (rotation and translation, metres)");
  const auto v = a.unchecked<2>();
  Eigen::Matrix4d M;
  for (int r = 0; r < 4; ++r)
    for (int c = 0; c < 4; ++c) M(r, c) = v(r, c);
  const Eigen::Matrix3d R = M.topLeftCorner<3, 3>();
  if (!M.allFinite() || (R.transpose() * R - Eigen::Matrix3d::Identity()).norm() > 1e-6 || R.determinant() < 0.0 ||
      (M.row(3) - Eigen::RowVector4d(0, 0, 0, 1)).norm() > 1e-12)
    throw py::value_error(std::string(what) +
                          " must be a rigid transform: finite, an orthonormal rotation (det +1), bottom row 0 0 0 1");
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear() = R;
  T.translation() = M.topRightCorner<3, 1>();
  return T;
}

py::dict mapping_of(const SkeletonFrame& f) {
  py::dict d;
  for (Joint j : kAllJoints)
    if (f[j].repaired()) d[py::handle(joint_name_object(j))] = py::handle(joint_name_object(f[j].mapped_to));
  return d;
}

PyObject* joint_name_object(Joint j) noexcept { return g_joint_names[index(j)]; }

PyObject* body_part_name_object(std::uint32_t part) noexcept {
  return part < kBodyPartCount ? g_body_part_names[part] : Py_None;
}

void make_name_objects(py::module_& m) {
  py::tuple joints(kJointCount);
  for (Joint j : kAllJoints) {
    g_joint_names[index(j)] = PyUnicode_InternFromString(std::string(joint_name(j)).c_str());
    if (g_joint_names[index(j)] == nullptr) throw py::error_already_set();
    joints[index(j)] = py::reinterpret_borrow<py::str>(g_joint_names[index(j)]);  // the tuple keeps it alive too
  }
  py::tuple parts(kBodyPartCount);
  for (std::size_t p = 0; p < kBodyPartCount; ++p) {
    g_body_part_names[p] = PyUnicode_InternFromString(std::string(body_part_name(static_cast<BodyPart>(p))).c_str());
    if (g_body_part_names[p] == nullptr) throw py::error_already_set();
    parts[p] = py::reinterpret_borrow<py::str>(g_body_part_names[p]);
  }
  py::tuple segments(kSegmentCount);
  for (Segment s : kAllSegments) segments[index(s)] = py::str(std::string(segment_name(s)));
  m.attr("JOINTS") = joints;
  m.attr("SEGMENTS") = segments;
  m.attr("BODY_PARTS") = parts;
}

const char* filter_status_name(FilterStatus s) noexcept {
  switch (s) {
    case FilterStatus::Accepted: return "accepted";
    case FilterStatus::SegmentOutOfTolerance: return "segment out of tolerance";
    case FilterStatus::NonFinitePosition: return "non-finite position";
  }
  return "unknown";
}

}  // namespace sweepwatch::python
