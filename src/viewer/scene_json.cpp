#include "sweepwatch/viewer/scene_json.hpp"

#include <cmath>

#include <nlohmann/json.hpp>

#include "sweepwatch/human/body_part.hpp"
#include "sweepwatch/skeleton/joint.hpp"

namespace sweepwatch::viewer {
namespace {

using nlohmann::json;

// Rounded to 0.1 mm / 0.1 ms: the page needs no more, and the JSON is half the size.
json rounded(double v) {
  if (!std::isfinite(v)) return nullptr;
  return std::round(v * 1e4) / 1e4;
}

json point(const Eigen::Vector3f& p) {
  if (!p.allFinite()) return nullptr;
  return json::array({rounded(p.x()), rounded(p.y()), rounded(p.z())});
}

// Cells as a flat array of integers, five per cell: i, j, k, then begin and end in milliseconds
// after t0 (whole milliseconds are plenty to colour by, and keep a report a third the size).
json cloud(const DisplayCloud& c, double t0) {
  json cells = json::array();
  const auto ms = [t0](float t) { return static_cast<std::int64_t>(std::lround((static_cast<double>(t) - t0) * 1e3)); };
  for (const DisplayCell& d : c.cells) {
    cells.push_back(d.i);
    cells.push_back(d.j);
    cells.push_back(d.k);
    cells.push_back(ms(d.t_begin));
    cells.push_back(ms(d.t_end));
  }
  return {{"cell_m", c.cell_m}, {"stride", 5}, {"t0", t0}, {"cells", std::move(cells)}, {"source_voxels", c.source_voxels},
          {"truncated", c.truncated}};
}

json curves(const CurveSet& set) {
  json out = json::array();
  for (const Curve& c : set.curves) {
    json pts = json::array();
    for (std::uint32_t n = 0; n < c.count; ++n) {
      const Eigen::Vector3d& p = set.points[c.first + n];
      pts.push_back(rounded(p.x()));
      pts.push_back(rounded(p.y()));
      pts.push_back(rounded(p.z()));
    }
    out.push_back({{"closed", c.closed}, {"points", std::move(pts)}});
  }
  return out;
}

const char* status_name(JointStatus s) {
  switch (s) {
    case JointStatus::Observed:
      return "observed";
    case JointStatus::Repaired:
      return "repaired";
    case JointStatus::Missing:
      break;
  }
  return "missing";
}

json timing(const FrameTiming& t) {
  return {{"filter_repair", t.filter_repair_ms}, {"curves", t.curves_ms}, {"sweep", t.sweep_ms}, {"check", t.check_ms}, {"total", t.total_ms}};
}

}  // namespace

std::string scene_json(const SceneInfo& s) {
  json joints = json::array();
  for (Joint j : kAllJoints) joints.push_back(std::string(joint_name(j)));
  json bone_list = json::array();
  for (const Bone& b : bones()) bone_list.push_back({index(b.from), index(b.to)});
  const json j = {{"scenario", s.scenario},
                  {"run", s.run_id},
                  {"grid_spacing_m", s.grid_spacing_m},
                  {"camera_rate_hz", s.camera_rate_hz},
                  {"t_begin", s.t_begin_s},
                  {"t_end", s.t_end_s},
                  {"reaction_time_s", s.reaction_time_s},
                  {"stopping_time_s", s.stopping_time_s},
                  {"resume_after_s", s.resume_after_s},
                  {"prediction", s.prediction},
                  {"prediction_shift_s", s.prediction_shift_s},
                  {"robot", s.robot},
                  {"link_radius_m", s.link_radius_m},
                  {"robot_margin_m", s.robot_margin_m},
                  {"joints", std::move(joints)},
                  {"bones", std::move(bone_list)},
                  {"robot_sweep", cloud(s.robot_sweep, s.t_begin_s)}};
  return j.dump();
}

namespace {

// The frame's verdict and its context: one person's, or (several people) the cell's.
json verdict_fields(const FrameSnapshot& f) {
  return {{"t", f.time},
          {"has_frame", f.has_frame},
          {"accepted", f.accepted},
          {"verdict", to_string(f.verdict)},
          {"speed_scale", f.speed_scale},
          {"reason", to_string(f.reason)},
          {"time_to_contact", rounded(f.time_to_contact_s)},
          {"window", {f.window_begin_s, f.window_end_s}},
          {"timing", timing(f.timing)}};
}

// What the frame shows of one person (at the top with one person, in "people" with several).
json person_fields(const FrameSnapshot& f) {
  json joints = json::array();
  for (const JointView& v : f.joints)
    joints.push_back({{"sensed", point(v.sensed)},
                      {"position", point(v.position)},
                      {"status", status_name(v.status)},
                      {"mapped_to", std::string(joint_name(v.mapped_to))}});
  json collision = nullptr;
  if (f.reason == VerdictReason::CollisionPredicted && f.collision.collision) {
    json pts = json::array();
    for (const Eigen::Vector3f& p : f.collision_points) {
      pts.push_back(rounded(p.x()));
      pts.push_back(rounded(p.y()));
      pts.push_back(rounded(p.z()));
    }
    collision = {{"t", f.collision.time},
                 {"location", point(f.collision.location.cast<float>())},
                 {"body_part", std::string(body_part_name(label_body_part(f.collision.human_label)))},
                 {"link", f.collision.robot_label + 1},
                 {"voxels", f.collision.colliding_voxels},
                 {"points", std::move(pts)}};
  }
  json out = verdict_fields(f);
  out["joints"] = std::move(joints);
  out["curves"] = curves(f.curves);
  out["predicted_curves"] = curves(f.predicted_curves);
  out["human_sweep"] = cloud(f.human_sweep, f.window_begin_s);
  out["collision"] = std::move(collision);
  return out;
}

json robot_segments(const FrameSnapshot& f) {
  json robot = json::array();
  for (const RobotSegment& r : f.robot) robot.push_back({{"a", point(r.a)}, {"b", point(r.b)}, {"link", r.link + 1}});
  return robot;
}

json person_or_null(std::int32_t person) { return person < 0 ? json(nullptr) : json(person); }

}  // namespace

std::string snapshot_json(const FrameSnapshot& f, std::uint64_t version, std::uint64_t run_id) {
  json j;
  if (f.people.empty()) {
    j = person_fields(f);
  } else {
    json people = json::array();
    for (std::size_t p = 0; p < f.people.size(); ++p) {
      if (!f.people[p].shown) continue;
      json person = person_fields(f.people[p]);
      person["person"] = p;
      people.push_back(std::move(person));
    }
    j = verdict_fields(f);  // the cell's
    j["schema"] = 2;
    j["person"] = person_or_null(f.cell.person);
    j["people_expected"] = f.cell.people;
    j["overflow"] = f.cell.overflow;
    j["unassociable"] = f.cell.unassociable;
    j["people"] = std::move(people);
  }
  j["version"] = version;
  j["run"] = run_id;
  j["seq"] = f.sequence;
  j["robot"] = robot_segments(f);
  j["frames"] = f.frames;
  j["frames_rejected"] = f.frames_rejected;
  return j.dump();
}

std::string history_json(std::span<const HistoryRecord> rows) {
  json seq = json::array(), t = json::array(), fr = json::array(), cu = json::array(), sw = json::array(), ch = json::array(),
       total = json::array(), verdict = json::array(), scale = json::array(), reason = json::array(), ttc = json::array(), rejected = json::array(),
       accepted = json::array();
  for (const HistoryRecord& r : rows) {
    seq.push_back(r.sequence);
    t.push_back(r.time);
    fr.push_back(r.timing.filter_repair_ms);
    cu.push_back(r.timing.curves_ms);
    sw.push_back(r.timing.sweep_ms);
    ch.push_back(r.timing.check_ms);
    total.push_back(r.timing.total_ms);
    verdict.push_back(to_string(r.verdict));
    scale.push_back(r.speed_scale);
    reason.push_back(to_string(r.reason));
    ttc.push_back(rounded(r.time_to_contact_s));
    rejected.push_back(r.frames_rejected);
    accepted.push_back(r.accepted);
  }
  const json j = {{"seq", std::move(seq)},         {"t", std::move(t)},         {"filter_repair", std::move(fr)},
                  {"curves", std::move(cu)},       {"sweep", std::move(sw)},    {"check", std::move(ch)},
                  {"total", std::move(total)},     {"verdict", std::move(verdict)}, {"speed_scale", std::move(scale)}, {"reason", std::move(reason)},
                  {"time_to_contact", std::move(ttc)}, {"frames_rejected", std::move(rejected)}, {"accepted", std::move(accepted)}};
  return j.dump();
}

}  // namespace sweepwatch::viewer
