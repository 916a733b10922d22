/// \file
/// Writes the seeds of the harnesses whose formats have no file in the repository's data: a robot
/// sweep cache (saved with the harness's key), a body profile, a URDF of the UR5, OpenPose and
/// COCO-17 keypoint JSON and a JSONL recording, the last three made from the first frames of a
/// bundled CMU recording. Run at build time (fuzz/CMakeLists.txt):
///   fuzz_make_seeds OUT_DIR DATA_DIR   → OUT_DIR/<harness>/...

#include <array>
#include <cstdio>
#include <exception>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include <nlohmann/json.hpp>

#include "fuzz_cache_key.hpp"
#include "sweepwatch/io/bvh.hpp"
#include "sweepwatch/io/recording_jsonl.hpp"
#include "sweepwatch/robot/robot_model.hpp"
#include "sweepwatch/skeleton/body_profile.hpp"
#include "sweepwatch/sweep/swept_volume.hpp"
#include "sweepwatch/sweep/voxel_grid.hpp"

namespace {

using namespace sweepwatch;
using nlohmann::json;

void write_text(const std::filesystem::path& path, const std::string& text) {
  std::ofstream out(path, std::ios::binary);
  out << text;
}

// The chain of `m` as URDF, written from its joint origins (as tests/robot/robot_model_test.cpp).
std::string urdf_of(const RobotModel& m) {
  std::ostringstream s;
  s.precision(17);
  s << "<robot name=\"ur5_copy\">\n<link name=\"base\"/>\n";
  auto origin = [&s](const Eigen::Isometry3d& T) {
    const Eigen::Vector3d ypr = T.linear().eulerAngles(2, 1, 0);
    s << "<origin xyz=\"" << T.translation().x() << " " << T.translation().y() << " " << T.translation().z() << "\" rpy=\""
      << ypr[2] << " " << ypr[1] << " " << ypr[0] << "\"/>";
  };
  for (std::size_t i = 0; i < kRobotDof; ++i) {
    s << "<link name=\"l" << i << "\"><collision><geometry><cylinder radius=\"0.05\" length=\"0.1\"/></geometry></collision></link>\n";
    s << "<joint name=\"j" << i << "\" type=\"" << (i == 5 ? "continuous" : "revolute") << "\"><parent link=\""
      << (i == 0 ? std::string("base") : "l" + std::to_string(i - 1)) << "\"/><child link=\"l" << i << "\"/>";
    origin(m.joints[i].origin);
    s << "<axis xyz=\"0 0 1\"/><limit lower=\"-6.28\" upper=\"6.28\" effort=\"1\" velocity=\"1\"/></joint>\n";
  }
  s << "<link name=\"flange\"><collision><geometry><sphere radius=\"0.04\"/></geometry></collision></link>"
    << "<joint name=\"tool\" type=\"fixed\"><parent link=\"l5\"/><child link=\"flange\"/>";
  origin(m.tip);
  s << "</joint>\n</robot>\n";
  return s.str();
}

json openpose_frame(const SkeletonFrame& f, int person_id) {
  json kp = json::array();
  for (Joint j : kAllJoints) {
    const bool hide = j == Joint::LWrist;  // one missing joint: OpenPose writes zeros
    kp.push_back(hide ? 0.0 : f[j].position.x());
    kp.push_back(hide ? 0.0 : f[j].position.y());
    kp.push_back(hide ? 0.0 : f[j].position.z());
    kp.push_back(hide ? 0.0 : 0.9);
  }
  return json{{"version", 1.3},
              {"people", json::array({json{{"person_id", json::array({person_id})}, {"pose_keypoints_2d", json::array()},
                                          {"pose_keypoints_3d", kp}}})}};
}

json coco17_frame(const SkeletonFrame& f, int frame_id) {
  const std::array<Joint, 17> order = {Joint::Nose,   Joint::LEye,   Joint::REye,   Joint::LEar,   Joint::REar,   Joint::LShoulder,
                                       Joint::RShoulder, Joint::LElbow, Joint::RElbow, Joint::LWrist, Joint::RWrist, Joint::LHip,
                                       Joint::RHip,   Joint::LKnee,  Joint::RKnee,  Joint::LAnkle, Joint::RAnkle};
  json kps = json::array();
  json scores = json::array();
  for (Joint j : order) {
    kps.push_back({f[j].position.x(), f[j].position.y(), f[j].position.z()});
    scores.push_back(j == Joint::RWrist ? 0.0 : 0.95);
  }
  return json{{"frame_id", frame_id}, {"instances", json::array({json{{"keypoints", kps}, {"keypoint_scores", scores}}})}};
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 3) {
    std::fprintf(stderr, "usage: fuzz_make_seeds OUT_DIR DATA_DIR\n");
    return 2;
  }
  try {
    const std::filesystem::path out = argv[1];
    const std::filesystem::path data = argv[2];
    for (const char* h : {"robot_sweep_cache", "body_profile", "urdf", "keypoint_json", "recording_jsonl"})
      std::filesystem::create_directories(out / h);

    SweptVolume volume(0.05, 0.1);
    volume.append_interval(pack_voxel(0, 0, 16), {1.0, 1.5, 0});
    volume.append_interval(pack_voxel(0, 0, 16), {2.0, 2.25, 1});
    volume.append_interval(pack_voxel(-3, 4, 20), {1.25, 3.0, 5});
    save_robot_sweep(out / "robot_sweep_cache" / "small.sweep", fuzz::cache_key(), volume);

    save_body_profile(default_adult_profile(), out / "body_profile" / "default_adult.yaml");
    write_text(out / "urdf" / "ur5.urdf", urdf_of(ur5()));

    Recording walk = read_bvh(data / "mocap" / "cmu" / "07_01.bvh");
    walk.frames.resize(6);
    write_recording_jsonl(walk, out / "recording_jsonl" / "cmu_07_01_first_frames.jsonl");
    write_text(out / "keypoint_json" / "openpose.json", openpose_frame(walk.frames[0], 0).dump());
    write_text(out / "keypoint_json" / "coco17.json",
               json::array({coco17_frame(walk.frames[1], 0), coco17_frame(walk.frames[2], 1)}).dump());
  } catch (const std::exception& e) {
    std::fprintf(stderr, "fuzz_make_seeds: %s\n", e.what());
    return 1;
  }
  return 0;
}
