// sweepwatch.Event: what Monitor.process and Monitor.tick return, one per frame. A CPython type,
// not a pybind11 class, because creating a pybind11 instance allocates on the C++ heap (its entry
// in pybind11's instance registry) and the per-frame call must not (docs/DESIGN.md, "Python
// bindings"). The object is a Python object holding a copy of the MonitorEvent, allocated by
// Python's allocator; every attribute is computed when it is read, from that copy.

#include <cmath>
#include <cstdio>
#include <new>
#include <string>

#include "binding.hpp"
#include "sweepwatch/human/body_part.hpp"

namespace sweepwatch::python {
namespace {

struct EventObject {
  PyObject_HEAD
  MonitorEvent event;
};

PyTypeObject* g_event_type = nullptr;
PyObject* g_kind[2] = {nullptr, nullptr};  // "tick", "frame"
PyObject* g_verdict[kVerdictCount] = {};
PyObject* g_reason[kVerdictReasonCount] = {};

const MonitorEvent& ev(PyObject* self) { return reinterpret_cast<EventObject*>(self)->event; }

PyObject* new_ref(PyObject* o) {
  Py_INCREF(o);
  return o;
}

PyObject* float_or_none(double v) { return std::isfinite(v) ? PyFloat_FromDouble(v) : new_ref(Py_None); }

bool has_collision(const MonitorEvent& e) { return e.reason == VerdictReason::CollisionPredicted && e.collision.collision; }

bool has_rejection(const MonitorEvent& e) {
  return e.has_frame && !e.clean.accepted() && e.reason != VerdictReason::TimeNotIncreasing;
}

// Sets d[key] = value and drops the reference to value; false (error set) when value is null.
bool put(PyObject* d, const char* key, PyObject* value) {
  if (value == nullptr) return false;
  const int rc = PyDict_SetItemString(d, key, value);
  Py_DECREF(value);
  return rc == 0;
}

PyObject* collision_dict(const MonitorEvent& e) {
  if (!has_collision(e)) return new_ref(Py_None);
  const CollisionResult& c = e.collision;
  PyObject* d = PyDict_New();
  if (d == nullptr) return nullptr;
  const bool ok = put(d, "t", PyFloat_FromDouble(c.time)) && put(d, "time_to_contact", PyFloat_FromDouble(e.time_to_contact_s)) &&
                  put(d, "location", Py_BuildValue("[ddd]", c.location.x(), c.location.y(), c.location.z())) &&
                  put(d, "body_part", new_ref(body_part_name_object(static_cast<std::uint32_t>(label_body_part(c.human_label))))) &&
                  put(d, "curve", PyLong_FromUnsignedLong(label_curve(c.human_label))) &&
                  put(d, "segment", PyLong_FromUnsignedLong(label_segment(c.human_label))) &&
                  put(d, "link", PyLong_FromUnsignedLong(c.robot_label + 1));
  if (!ok) Py_CLEAR(d);
  return d;
}

// The reaction to a predicted contact (README.md, "Events": "reaction"); None without one.
PyObject* reaction_dict(const MonitorEvent& e) {
  if (!has_collision(e)) return new_ref(Py_None);
  PyObject* d = PyDict_New();
  if (d == nullptr) return nullptr;
  const bool ok = put(d, "demand", PyFloat_FromDouble(e.demand.speed_scale)) &&
                  put(d, "stopping_time", PyFloat_FromDouble(e.demand.stopping_time_s)) &&
                  put(d, "scale_by_time", PyFloat_FromDouble(e.demand.scale_by_time)) &&
                  put(d, "scale_by_separation", PyFloat_FromDouble(e.demand.scale_by_separation)) &&
                  put(d, "human_speed", PyFloat_FromDouble(e.human_speed_mps)) &&
                  put(d, "robot_speed", PyFloat_FromDouble(e.robot_speed_mps)) && put(d, "separation", float_or_none(e.separation_m));
  if (!ok) Py_CLEAR(d);
  return d;
}

PyObject* rejection_text(const MonitorEvent& e) {
  if (!has_rejection(e)) return new_ref(Py_None);
  try {
    const std::string s = rejection_detail(e.clean);
    return PyUnicode_FromStringAndSize(s.data(), static_cast<Py_ssize_t>(s.size()));
  } catch (...) {
    set_python_error_from_current_exception();
    return nullptr;
  }
}

PyObject* window_tuple(const MonitorEvent& e) {
  if (!e.frame_accepted) return new_ref(Py_None);
  return Py_BuildValue("(dd)", e.window_begin_s, e.window_end_s);
}

// The JSONL form: "r_wrist->r_elbow" for every repaired joint, in joint order.
PyObject* repaired_list(const MonitorEvent& e) {
  PyObject* l = PyList_New(0);
  if (l == nullptr) return nullptr;
  for (Joint j : kAllJoints) {
    if (!e.repaired[j].repaired()) continue;
    PyObject* s = PyUnicode_FromFormat("%U->%U", joint_name_object(j), joint_name_object(e.repaired[j].mapped_to));
    if (s == nullptr || PyList_Append(l, s) != 0) {
      Py_XDECREF(s);
      Py_DECREF(l);
      return nullptr;
    }
    Py_DECREF(s);
  }
  return l;
}

PyObject* get_seq(PyObject* self, void*) { return PyLong_FromUnsignedLongLong(ev(self).sequence); }
PyObject* get_t(PyObject* self, void*) { return PyFloat_FromDouble(ev(self).time); }
PyObject* get_kind(PyObject* self, void*) { return new_ref(g_kind[ev(self).has_frame ? 1 : 0]); }
PyObject* get_camera(PyObject* self, void*) { return PyLong_FromUnsignedLong(ev(self).camera_id); }
PyObject* get_verdict(PyObject* self, void*) { return new_ref(g_verdict[static_cast<int>(ev(self).verdict)]); }
PyObject* get_speed_scale(PyObject* self, void*) { return PyFloat_FromDouble(ev(self).speed_scale); }
PyObject* get_reaction(PyObject* self, void*) { return reaction_dict(ev(self)); }
PyObject* get_reason(PyObject* self, void*) { return new_ref(g_reason[static_cast<int>(ev(self).reason)]); }
PyObject* get_accepted(PyObject* self, void*) { return PyBool_FromLong(ev(self).frame_accepted); }
PyObject* get_since_accepted(PyObject* self, void*) { return PyFloat_FromDouble(ev(self).since_accepted_s); }
PyObject* get_time_to_contact(PyObject* self, void*) {
  return has_collision(ev(self)) ? PyFloat_FromDouble(ev(self).time_to_contact_s) : new_ref(Py_None);
}
PyObject* get_window(PyObject* self, void*) { return window_tuple(ev(self)); }
PyObject* get_collision(PyObject* self, void*) { return collision_dict(ev(self)); }
PyObject* get_rejection(PyObject* self, void*) { return rejection_text(ev(self)); }
PyObject* get_repaired(PyObject* self, void*) {
  try {
    return mapping_of(ev(self).repaired).release().ptr();
  } catch (...) {
    set_python_error_from_current_exception();
    return nullptr;
  }
}
PyObject* get_frame(PyObject* self, void*) {
  try {
    return py::cast(ev(self).repaired).release().ptr();
  } catch (...) {
    set_python_error_from_current_exception();
    return nullptr;
  }
}
PyObject* get_timing(PyObject* self, void*) {
  const FrameTiming& t = ev(self).timing;
  return Py_BuildValue("{s:d,s:d,s:d,s:d,s:d}", "filter_repair_ms", t.filter_repair_ms, "curves_ms", t.curves_ms, "sweep_ms",
                       t.sweep_ms, "check_ms", t.check_ms, "total_ms", t.total_ms);
}

// Exactly the keys and values of the event's line in `sweepwatch run --events` (README.md,
// "Events"): non-finite numbers as None, "rejection" only for a rejected frame, "repaired" and
// "window" only for an accepted one.
PyObject* to_dict(PyObject* self, PyObject*) {
  const MonitorEvent& e = ev(self);
  PyObject* d = PyDict_New();
  if (d == nullptr) return nullptr;
  bool ok = put(d, "seq", get_seq(self, nullptr)) && put(d, "t", float_or_none(e.time)) && put(d, "kind", get_kind(self, nullptr)) &&
            put(d, "camera", get_camera(self, nullptr)) && put(d, "verdict", get_verdict(self, nullptr)) &&
            put(d, "speed_scale", get_speed_scale(self, nullptr)) && put(d, "reason", get_reason(self, nullptr)) && put(d, "accepted", get_accepted(self, nullptr)) &&
            put(d, "since_accepted", float_or_none(e.since_accepted_s));
  if (ok && has_rejection(e)) ok = put(d, "rejection", rejection_text(e));
  if (ok && e.frame_accepted)
    ok = put(d, "repaired", repaired_list(e)) &&
         put(d, "window", Py_BuildValue("[dd]", e.window_begin_s, e.window_end_s));
  if (ok) ok = put(d, "collision", collision_dict(e));
  if (ok && has_collision(e)) ok = put(d, "reaction", reaction_dict(e));
  if (!ok) Py_CLEAR(d);
  return d;
}

PyObject* repr(PyObject* self) {
  const MonitorEvent& e = ev(self);
  char buf[256];
  if (has_collision(e))
    std::snprintf(buf, sizeof buf, "Event(seq=%llu, t=%.4f, %s, %s, %s: %s, link %u, in %.3f s)",
                  static_cast<unsigned long long>(e.sequence), e.time, e.has_frame ? "frame" : "tick", to_string(e.verdict),
                  to_string(e.reason), std::string(body_part_name(label_body_part(e.collision.human_label))).c_str(),
                  e.collision.robot_label + 1, e.time_to_contact_s);
  else
    std::snprintf(buf, sizeof buf, "Event(seq=%llu, t=%.4f, %s, %s, %s)", static_cast<unsigned long long>(e.sequence), e.time,
                  e.has_frame ? "frame" : "tick", to_string(e.verdict), to_string(e.reason));
  return PyUnicode_FromString(buf);
}

void dealloc(PyObject* self) {
  PyTypeObject* type = Py_TYPE(self);
  reinterpret_cast<EventObject*>(self)->event.~MonitorEvent();
  type->tp_free(self);
  Py_DECREF(type);  // instances of a heap type hold a reference to it
}

PyGetSetDef g_getset[] = {
    {"seq", get_seq, nullptr, "0, 1, 2, ... over all events of the monitor", nullptr},
    {"t", get_t, nullptr, "frame (or tick) time, s", nullptr},
    {"kind", get_kind, nullptr, "'frame' or 'tick' (a clock tick without a frame)", nullptr},
    {"camera", get_camera, nullptr, "camera id of the frame", nullptr},
    {"verdict", get_verdict, nullptr, "'clear', 'slow' or 'stop'", nullptr},
    {"speed_scale", get_speed_scale, nullptr, "the commanded speed scale: 0 with stop, (0, 1) with slow, 1 with clear", nullptr},
    {"reason", get_reason, nullptr,
     "'no collision predicted', 'collision predicted', 'no data', 'frame rejected, previous verdict held', "
     "'frame time not increasing, dropped', 'sweep failed', 'frames cannot be one body', 'resuming', 'no robot state', 'robot off schedule' or 'too many people'",
     nullptr},
    {"accepted", get_accepted, nullptr, "the frame passed filter and repair", nullptr},
    {"since_accepted", get_since_accepted, nullptr, "age of the last accepted frame, s (inf: none yet)", nullptr},
    {"time_to_contact", get_time_to_contact, nullptr, "s until the predicted contact (None: no collision predicted)", nullptr},
    {"window", get_window, nullptr, "(begin, end) time span the human sweep covers, s (None: frame not accepted)", nullptr},
    {"collision", get_collision, nullptr,
     "None, or the earliest predicted contact: {t, time_to_contact, location [x, y, z], body_part, curve, segment, link "
     "(1-6)}",
     nullptr},
    {"reaction", get_reaction, nullptr,
     "None, or how the predicted contact became the speed scale: {demand, stopping_time, scale_by_time, "
     "scale_by_separation, human_speed, robot_speed, separation}",
     nullptr},
    {"rejection", get_rejection, nullptr, "why the frame was rejected, with the figures (None unless rejected)", nullptr},
    {"repaired", get_repaired, nullptr, "{repaired joint: the joint it was mapped to}", nullptr},
    {"frame", get_frame, nullptr, "the frame after repair (a Frame)", nullptr},
    {"timing", get_timing, nullptr, "milliseconds per submodule: filter_repair_ms, curves_ms, sweep_ms, check_ms, total_ms", nullptr},
    {nullptr, nullptr, nullptr, nullptr, nullptr},
};

PyMethodDef g_methods[] = {
    {"to_dict", to_dict, METH_NOARGS, "The event as `sweepwatch run --events` writes it (one JSON object), as a dict."},
    {nullptr, nullptr, 0, nullptr},
};

PyObject* intern(const char* s) {
  PyObject* o = PyUnicode_InternFromString(s);
  if (o == nullptr) throw py::error_already_set();
  return o;
}

}  // namespace

PyObject* make_event(const MonitorEvent& e) noexcept {
  auto* o = PyObject_New(EventObject, g_event_type);
  if (o == nullptr) return nullptr;
  new (&o->event) MonitorEvent(e);
  return reinterpret_cast<PyObject*>(o);
}

void bind_events(py::module_& m) {
  static PyType_Slot slots[] = {
      {Py_tp_dealloc, reinterpret_cast<void*>(&dealloc)},
      {Py_tp_repr, reinterpret_cast<void*>(&repr)},
      {Py_tp_getset, g_getset},
      {Py_tp_methods, g_methods},
      {Py_tp_doc, const_cast<char*>("What the monitor says about one frame or tick (Monitor.process, Monitor.tick, "
                                    "sweepwatch.run). Read-only; to_dict() gives the JSONL event.")},
      {0, nullptr},
  };
  static PyType_Spec spec = {"sweepwatch.Event", static_cast<int>(sizeof(EventObject)), 0,
                             Py_TPFLAGS_DEFAULT | Py_TPFLAGS_DISALLOW_INSTANTIATION | Py_TPFLAGS_IMMUTABLETYPE, slots};
  g_event_type = reinterpret_cast<PyTypeObject*>(PyType_FromSpec(&spec));
  if (g_event_type == nullptr) throw py::error_already_set();
  m.add_object("Event", py::handle(reinterpret_cast<PyObject*>(g_event_type)));
  g_kind[0] = intern("tick");
  g_kind[1] = intern("frame");
  for (int v = 0; v < kVerdictCount; ++v) g_verdict[v] = intern(to_string(static_cast<Verdict>(v)));
  for (int r = 0; r < kVerdictReasonCount; ++r) g_reason[r] = intern(to_string(static_cast<VerdictReason>(r)));
}

}  // namespace sweepwatch::python
