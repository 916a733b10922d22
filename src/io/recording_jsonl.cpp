#include "sweepwatch/io/recording_jsonl.hpp"

#include <array>
#include <charconv>
#include <cmath>
#include <fstream>
#include <map>
#include <utility>

#include <nlohmann/json.hpp>

#include "core/text_reader.hpp"
#include "io/json_reader.hpp"
#include "io/recording_record.hpp"
#include "sweepwatch/core/input_error.hpp"

namespace sweepwatch {
namespace {

using nlohmann::json;

bool fail(LineError& e, std::string field, std::string message) {
  e.field = std::move(field);
  e.message = std::move(message);
  return false;
}

bool read_index(const json& doc, const char* key, std::uint32_t& out, LineError& e) {
  const auto it = doc.find(key);
  if (it == doc.end()) {
    out = 0;
    return true;
  }
  if (!it->is_number_unsigned() || it->get<std::uint64_t>() > 0xFFFFFFFFULL)
    return fail(e, key, "expected a non-negative integer");
  out = static_cast<std::uint32_t>(it->get<std::uint64_t>());
  return true;
}

// A confidence (a float) as the double of its shortest decimal form, so that 0.9f is written
// "0.9" and reads back as 0.9f, not as 0.89999997615814209.
double shortest_decimal(float v) {
  char buf[32];
  const auto written = std::to_chars(buf, buf + sizeof buf, v);
  double d = 0.0;
  std::from_chars(buf, written.ptr, d);
  return d;
}

}  // namespace

namespace detail {

bool read_recording_record(const json& doc, SkeletonFrame& out, LineError& e, RecordProblem* problem) {
  const auto fail_as = [&](RecordProblem kind, std::string field, std::string message) {
    if (problem != nullptr) *problem = kind;
    return fail(e, std::move(field), std::move(message));
  };
  if (problem != nullptr) *problem = RecordProblem::Field;
  if (!doc.is_object()) return fail(e, "", "expected a JSON object");
  const auto t = doc.find("t");
  if (t == doc.end()) return fail(e, "t", "missing");
  if (!t->is_number()) return fail(e, "t", "expected a number (seconds)");
  const double ts = t->get<double>();
  if (!std::isfinite(ts)) return fail_as(RecordProblem::NotFinite, "t", "not finite");
  SkeletonFrame f;
  f.timestamp = ts;
  if (!read_index(doc, "camera", f.camera_id, e) || !read_index(doc, "person", f.person_id, e)) return false;
  const auto joints = doc.find("joints");
  if (joints == doc.end()) return fail(e, "joints", "missing");
  if (!joints->is_array()) return fail(e, "joints", "expected an array of 18 joints");
  if (joints->size() != kJointCount)
    return fail_as(RecordProblem::JointCount, "joints", "expected 18 joints (COCO-18), got " + std::to_string(joints->size()));
  for (Joint j : kAllJoints) {
    const json& v = (*joints)[index(j)];
    if (v.is_null()) {
      f.clear(j);
      continue;
    }
    const auto field = [&] { return "joints[" + std::to_string(index(j)) + "] (" + std::string(joint_name(j)) + ")"; };
    if (!v.is_array() || v.size() != 4) return fail_as(RecordProblem::JointCount, field(), "expected null or [x, y, z, confidence]");
    double x[4];
    for (std::size_t k = 0; k < 4; ++k) {
      if (!v[k].is_number()) return fail(e, field(), "value " + std::to_string(k) + " is not a number");
      x[k] = v[k].get<double>();
      if (!std::isfinite(x[k])) return fail_as(RecordProblem::NotFinite, field(), "value " + std::to_string(k) + " is not finite");
    }
    if (x[3] < 0.0 || x[3] > 1.0) return fail(e, field(), "confidence outside [0, 1]");
    f.observe(j, Eigen::Vector3d(x[0], x[1], x[2]), static_cast<float>(x[3]));
  }
  out = f;
  return true;
}

nlohmann::ordered_json recording_record(const SkeletonFrame& f) {
  nlohmann::ordered_json record;
  HeldJoints held;
  write_recording_record(f, record, held);
  return record;
}

void write_recording_record(const SkeletonFrame& f, nlohmann::ordered_json& record, HeldJoints& held) {
  record["t"] = f.timestamp;
  record["camera"] = f.camera_id;
  record["person"] = f.person_id;
  nlohmann::ordered_json& joints = record["joints"];
  if (!joints.is_array()) joints = nlohmann::ordered_json::array();
  while (joints.size() < kJointCount) joints.push_back(nullptr);
  for (Joint j : kAllJoints) {
    const JointState& js = f[j];
    nlohmann::ordered_json& slot = joints[index(j)];
    nlohmann::ordered_json& hold = held[index(j)];
    if (js.missing()) {
      if (slot.is_array()) slot.swap(hold);  // its numbers held for when it is seen again
      slot = nullptr;
      continue;
    }
    if (!slot.is_array() && hold.is_array()) slot.swap(hold);
    const std::array<double, 4> values = {js.position.x(), js.position.y(), js.position.z(), shortest_decimal(js.confidence)};
    if (!slot.is_array()) slot = {values[0], values[1], values[2], values[3]};
    for (std::size_t k = 0; k < values.size(); ++k) slot[k] = values[k];  // in place: no allocation
  }
}

}  // namespace detail

bool parse_recording_line(std::string_view line, SkeletonFrame& out, LineError& e) {
  json doc;
  detail::JsonError je;
  if (!detail::parse_json(line, doc, je)) {
    e.column = je.column;  // a line is one record: its line within the record is always 1
    return fail(e, je.key, je.message);
  }
  e.column = 0;
  return detail::read_recording_record(doc, out, e);
}

Recording read_recording_jsonl(const std::filesystem::path& path, ReadPolicy policy) {
  const std::string file = path.string();
  // A record is self-delimiting (one cut anywhere is not valid JSON): a last line without a
  // final newline is read as it stands.
  detail::LineReader in(path, detail::LineReader::Blank::Skip, detail::LineReader::LastLine::Accept);
  Recording rec;
  rec.source = file;
  rec.format = "sweepwatch-jsonl";
  std::map<std::pair<std::uint32_t, std::uint32_t>, double> last_time;
  while (in.next()) {
    SkeletonFrame f;
    LineError err;
    bool ok = parse_recording_line(in.text(), f, err);
    if (ok) {
      const auto key = std::make_pair(f.camera_id, f.person_id);
      const auto it = last_time.find(key);
      if (it != last_time.end() && !(f.timestamp > it->second)) {
        ok = false;
        err = {"t", "timestamp " + std::to_string(f.timestamp) + " s does not increase (previous " +
                        std::to_string(it->second) + " s for camera " + std::to_string(f.camera_id) + ", person " +
                        std::to_string(f.person_id) + ")"};
      } else {
        last_time[key] = f.timestamp;
      }
    }
    if (!ok) {
      if (policy == ReadPolicy::Strict)
        throw InputError(file, in.number(), err.field,
                         err.column > 0 ? "column " + std::to_string(err.column) + ": " + err.message : err.message);
      rec.stats.reject((err.field.empty() ? "" : err.field + ": ") + err.message);
      continue;
    }
    rec.frames.push_back(f);
  }
  if (rec.frames.empty() && rec.stats.rejected() == 0) throw InputError(file, 0, "", "empty: no frames");
  return rec;
}

std::string format_recording_line(const SkeletonFrame& f) { return detail::recording_record(f).dump(); }

void write_recording_jsonl(const Recording& recording, const std::filesystem::path& path) {
  std::ofstream out(path, std::ios::binary);
  if (!out) throw InputError(path.string(), 0, "", "cannot open for writing");
  for (const SkeletonFrame& f : recording.frames) out << format_recording_line(f) << '\n';
  if (!out) throw InputError(path.string(), 0, "", "write failed");
}

}  // namespace sweepwatch
