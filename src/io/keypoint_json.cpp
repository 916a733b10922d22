#include "sweepwatch/io/keypoint_json.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <fstream>
#include <iterator>
#include <optional>
#include <string>

#include <nlohmann/json.hpp>

#include "io/json_reader.hpp"
#include "sweepwatch/core/input_error.hpp"

namespace sweepwatch {
namespace {

using nlohmann::json;

constexpr double kMidHipTolerance_m = 0.05;

// BODY_25 index → COCO-18 joint (MidHip and the six foot points have no COCO-18 counterpart).
constexpr std::array<std::optional<Joint>, 25> kBody25ToCoco18 = {
    Joint::Nose,   Joint::Neck,      Joint::RShoulder, Joint::RElbow, Joint::RWrist, Joint::LShoulder, Joint::LElbow,
    Joint::LWrist, std::nullopt,     Joint::RHip,      Joint::RKnee,  Joint::RAnkle, Joint::LHip,      Joint::LKnee,
    Joint::LAnkle, Joint::REye,      Joint::LEye,      Joint::REar,   Joint::LEar,   std::nullopt,     std::nullopt,
    std::nullopt,  std::nullopt,     std::nullopt,     std::nullopt};
constexpr std::size_t kBody25MidHip = 8;

// COCO-17 index → COCO-18 joint.
constexpr std::array<Joint, 17> kCoco17ToCoco18 = {
    Joint::Nose,   Joint::LEye,   Joint::REye,  Joint::LEar,  Joint::REar,  Joint::LShoulder,
    Joint::RShoulder, Joint::LElbow, Joint::RElbow, Joint::LWrist, Joint::RWrist, Joint::LHip,
    Joint::RHip,   Joint::LKnee,  Joint::RKnee, Joint::LAnkle, Joint::RAnkle};

json parse_file(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path.string(), 0, "", "cannot open");
  const std::string text{std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
  json doc;
  detail::JsonError e;
  if (!detail::parse_json(text, doc, e))
    throw InputError(path.string(), e.line, e.key, "column " + std::to_string(e.column) + ": " + e.message);
  return doc;
}

double finite_number(const json& v, const std::string& file, std::size_t frame, const std::string& field) {
  if (!v.is_number()) throw InputError(file, frame, field, "not a number");
  const double x = v.get<double>();
  if (!std::isfinite(x)) throw InputError(file, frame, field, "not finite");
  return x;
}

void check_options(const KeypointReadOptions& o, const std::string& file) {
  if (!(o.rate_hz > 0.0) || !std::isfinite(o.rate_hz))
    throw InputError(file, 0, "rate", "this format carries no timestamps: give the frame rate (--rate HZ)");
  if (!(o.unit_m > 0.0) || !std::isfinite(o.unit_m)) throw InputError(file, 0, "unit", "must be > 0");
}

// Reads one OpenPose person into `out`. `frame_no` is the 1-based frame for messages.
void read_openpose_person(const json& person, const std::string& file, std::size_t frame_no, const std::string& base,
                          const KeypointReadOptions& o, SkeletonFrame& out, ReadStats& stats) {
  const auto kp = person.find("pose_keypoints_3d");
  if (kp == person.end() || !kp->is_array())
    throw InputError(file, frame_no, base + ".pose_keypoints_3d", "missing (sweepwatch needs 3-D keypoints)");
  const std::size_t n = kp->size();
  if (n != 18 * 4 && n != 25 * 4)
    throw InputError(file, frame_no, base + ".pose_keypoints_3d",
                     "unknown layout: " + std::to_string(n) + " numbers (COCO-18 has 72, BODY_25 has 100)");
  const bool body25 = n == 100;
  Eigen::Vector3d mid_hip = Eigen::Vector3d::Constant(std::nan(""));
  for (std::size_t i = 0; i < n / 4; ++i) {
    double v[4];
    for (std::size_t k = 0; k < 4; ++k)
      v[k] = finite_number((*kp)[4 * i + k], file, frame_no, base + ".pose_keypoints_3d[" + std::to_string(4 * i + k) + "]");
    const bool present = v[3] > 0.0;
    if (v[3] > 1.0 + 1e-6)
      throw InputError(file, frame_no, base + ".pose_keypoints_3d[" + std::to_string(4 * i + 3) + "]", "confidence above 1");
    const Eigen::Vector3d p = o.unit_m * Eigen::Vector3d(v[0], v[1], v[2]);
    if (body25 && i == kBody25MidHip) {
      if (present) mid_hip = p;
      continue;
    }
    const std::optional<Joint> j = body25 ? kBody25ToCoco18[i] : std::optional<Joint>(static_cast<Joint>(i));
    if (!j) continue;
    if (present) out.observe(*j, p, static_cast<float>(v[3]));
  }
  if (body25 && mid_hip.allFinite() && out[Joint::RHip].observed() && out[Joint::LHip].observed()) {
    const Eigen::Vector3d mid = 0.5 * (out[Joint::RHip].position + out[Joint::LHip].position);
    if ((mid - mid_hip).norm() > kMidHipTolerance_m) {
      out.clear(Joint::RHip);
      out.clear(Joint::LHip);
      stats.warn("hips more than 5 cm from BODY_25 MidHip: hips marked missing");
    }
  }
}

}  // namespace

Recording read_openpose_json(const std::filesystem::path& path, const KeypointReadOptions& o) {
  check_options(o, path.string());
  std::vector<std::filesystem::path> files;
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec)) {
    for (const auto& entry : std::filesystem::directory_iterator(path))
      if (entry.is_regular_file() && entry.path().extension() == ".json") files.push_back(entry.path());
    std::sort(files.begin(), files.end());
    if (files.empty()) throw InputError(path.string(), 0, "", "folder holds no .json files");
  } else {
    files.push_back(path);
  }
  Recording rec;
  rec.source = path.string();
  rec.format = "openpose-json";
  rec.nominal_rate_hz = o.rate_hz;
  for (std::size_t fi = 0; fi < files.size(); ++fi) {
    const std::string file = files[fi].string();
    const json doc = parse_file(files[fi]);
    const auto people = doc.find("people");
    if (!doc.is_object() || people == doc.end() || !people->is_array())
      throw InputError(file, 0, "people", "missing: not an OpenPose keypoint file");
    if (people->empty()) {
      ++rec.stats.frames_without_person;
      continue;
    }
    const double t = static_cast<double>(fi) / o.rate_hz;
    bool all_tracked = true;
    for (const json& person : *people) {
      const auto id = person.find("person_id");
      long long pid = -1;
      if (id != person.end()) {
        const json& v = id->is_array() && !id->empty() ? (*id)[0] : *id;
        if (v.is_number_integer()) pid = v.get<long long>();
      }
      if (pid < 0) all_tracked = false;
    }
    if (!all_tracked && people->size() > 1) rec.stats.warn("several untracked people (person_id -1): kept the first");
    const std::size_t count = all_tracked ? people->size() : 1;
    for (std::size_t pi = 0; pi < count; ++pi) {
      const json& person = (*people)[pi];
      SkeletonFrame f;
      f.timestamp = t;
      f.camera_id = o.camera_id;
      if (all_tracked) {
        const auto& id = person["person_id"];
        f.person_id = static_cast<std::uint32_t>((id.is_array() ? id[0] : id).get<long long>());
      }
      read_openpose_person(person, file, 1, "people[" + std::to_string(pi) + "]", o, f, rec.stats);
      rec.frames.push_back(f);
    }
  }
  if (rec.frames.empty()) throw InputError(path.string(), 0, "", "no person in any frame");
  return rec;
}

Recording read_coco17_json(const std::filesystem::path& path, const KeypointReadOptions& o) {
  const std::string file = path.string();
  check_options(o, file);
  const json doc = parse_file(path);
  const json* frames = &doc;
  if (doc.is_object()) {
    const auto it = doc.find("instance_info");
    if (it == doc.end()) throw InputError(file, 0, "instance_info", "missing: expected a list of frames or an MMPose prediction file");
    frames = &*it;
  }
  if (!frames->is_array()) throw InputError(file, 0, "", "expected a list of frames");
  if (frames->empty()) throw InputError(file, 0, "", "empty: no frames");
  Recording rec;
  rec.source = file;
  rec.format = "coco17-json";
  rec.nominal_rate_hz = o.rate_hz;
  long long last_id = -1;
  for (std::size_t fi = 0; fi < frames->size(); ++fi) {
    const json& fr = (*frames)[fi];
    const std::size_t frame_no = fi + 1;
    if (!fr.is_object()) throw InputError(file, frame_no, "", "expected a frame object");
    long long frame_id = static_cast<long long>(fi);
    if (const auto id = fr.find("frame_id"); id != fr.end()) {
      if (!id->is_number_integer()) throw InputError(file, frame_no, "frame_id", "expected an integer");
      frame_id = id->get<long long>();
    }
    if (frame_id <= last_id)
      throw InputError(file, frame_no, "frame_id", "goes backwards or repeats (" + std::to_string(frame_id) + " after " + std::to_string(last_id) + ")");
    last_id = frame_id;
    const auto inst = fr.find("instances");
    if (inst == fr.end() || !inst->is_array()) throw InputError(file, frame_no, "instances", "missing");
    if (inst->empty()) {
      ++rec.stats.frames_without_person;
      continue;
    }
    if (inst->size() > 1) rec.stats.warn("several people in a frame: kept the first");
    const json& person = (*inst)[0];
    const auto kps = person.find("keypoints");
    if (kps == person.end() || !kps->is_array()) throw InputError(file, frame_no, "instances[0].keypoints", "missing");
    if (kps->size() != 17)
      throw InputError(file, frame_no, "instances[0].keypoints", "expected 17 keypoints (COCO-17), got " + std::to_string(kps->size()));
    const auto scores = person.find("keypoint_scores");
    if (scores != person.end() && (!scores->is_array() || scores->size() != 17))
      throw InputError(file, frame_no, "instances[0].keypoint_scores", "expected 17 scores");
    SkeletonFrame f;
    f.timestamp = static_cast<double>(frame_id) / o.rate_hz;
    f.camera_id = o.camera_id;
    for (std::size_t i = 0; i < 17; ++i) {
      const std::string field = "instances[0].keypoints[" + std::to_string(i) + "]";
      const json& k = (*kps)[i];
      if (!k.is_array()) throw InputError(file, frame_no, field, "expected [x, y, z]");
      if (k.size() == 2) throw InputError(file, frame_no, field, "2-D keypoint: sweepwatch needs 3-D keypoints [x, y, z]");
      if (k.size() != 3) throw InputError(file, frame_no, field, "expected [x, y, z]");
      Eigen::Vector3d p;
      for (std::size_t c = 0; c < 3; ++c) p[static_cast<Eigen::Index>(c)] = finite_number(k[c], file, frame_no, field);
      double score = 1.0;
      if (scores != person.end())
        score = finite_number((*scores)[i], file, frame_no, "instances[0].keypoint_scores[" + std::to_string(i) + "]");
      if (score < 0.0 || score > 1.0 + 1e-6)
        throw InputError(file, frame_no, "instances[0].keypoint_scores[" + std::to_string(i) + "]", "outside [0, 1]");
      if (score > 0.0) f.observe(kCoco17ToCoco18[i], o.unit_m * p, static_cast<float>(score));
    }
    const JointState& rs = f[Joint::RShoulder];
    const JointState& ls = f[Joint::LShoulder];
    if (rs.observed() && ls.observed())
      f.observe(Joint::Neck, 0.5 * (rs.position + ls.position), std::min(rs.confidence, ls.confidence));
    rec.frames.push_back(f);
  }
  if (rec.frames.empty()) throw InputError(file, 0, "", "no person in any frame");
  return rec;
}

}  // namespace sweepwatch
