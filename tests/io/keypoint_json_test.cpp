#include "sweepwatch/io/keypoint_json.hpp"

#include <nlohmann/json.hpp>

#include <gtest/gtest.h>

#include "sweepwatch/core/input_error.hpp"
#include "test_support.hpp"

namespace sweepwatch {
namespace {

using nlohmann::json;

// OpenPose's own layouts, written from a real mocap frame: what OpenPose's 3-D module would have
// written for that pose (the shared data has no OpenPose JSON files of its own).
json openpose_people_entry(const SkeletonFrame& f, bool body25, int person_id = -1) {
  json kp = json::array();
  auto push = [&kp](const JointState* s) {
    if (s == nullptr || s->missing()) {
      for (int k = 0; k < 4; ++k) kp.push_back(0.0);
      return;
    }
    kp.push_back(s->position.x());
    kp.push_back(s->position.y());
    kp.push_back(s->position.z());
    kp.push_back(0.9);
  };
  if (!body25) {
    for (Joint j : kAllJoints) push(&f[j]);
  } else {
    const Joint order[] = {Joint::Nose, Joint::Neck, Joint::RShoulder, Joint::RElbow, Joint::RWrist, Joint::LShoulder,
                           Joint::LElbow, Joint::LWrist};
    for (Joint j : order) push(&f[j]);
    JointState mid;
    mid.status = JointStatus::Observed;
    mid.position = 0.5 * (f[Joint::RHip].position + f[Joint::LHip].position);
    push(&mid);
    const Joint rest[] = {Joint::RHip, Joint::RKnee, Joint::RAnkle, Joint::LHip, Joint::LKnee, Joint::LAnkle,
                          Joint::REye, Joint::LEye, Joint::REar, Joint::LEar};
    for (Joint j : rest) push(&f[j]);
    for (int k = 0; k < 6; ++k) push(nullptr);  // feet
  }
  return json{{"person_id", json::array({person_id})}, {"pose_keypoints_2d", json::array()}, {"pose_keypoints_3d", kp}};
}

void write_openpose(const std::filesystem::path& p, const std::vector<json>& people) {
  test::write_file(p, json{{"version", 1.3}, {"people", people}}.dump());
}

std::string error_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

const KeypointReadOptions k30Hz{30.0, 1.0, 2};

TEST(OpenPoseJson, FolderOfCoco18FramesInNameOrder) {
  test::TempDir dir;
  const Recording& walk = test::cmu_walk();
  SkeletonFrame with_gap = walk.frames[20];
  with_gap.clear(Joint::LWrist);
  write_openpose(dir / "000_keypoints.json", {openpose_people_entry(walk.frames[10], false)});
  write_openpose(dir / "001_keypoints.json", {openpose_people_entry(with_gap, false)});
  write_openpose(dir / "002_keypoints.json", {openpose_people_entry(walk.frames[30], false)});
  test::write_file(dir / "notes.txt", "not a frame");
  const Recording r = read_openpose_json(dir.path(), k30Hz);
  ASSERT_EQ(r.frames.size(), 3U);
  EXPECT_DOUBLE_EQ(r.frames[2].timestamp, 2.0 / 30.0);
  EXPECT_EQ(r.frames[0].camera_id, 2U);
  for (Joint j : kAllJoints) EXPECT_TRUE(r.frames[0][j].position.isApprox(walk.frames[10][j].position)) << joint_name(j);
  EXPECT_TRUE(r.frames[1][Joint::LWrist].missing());  // 0,0,0,0
  EXPECT_FLOAT_EQ(r.frames[1][Joint::Neck].confidence, 0.9F);
}

TEST(OpenPoseJson, Body25IsMappedToCoco18) {
  test::TempDir dir;
  const SkeletonFrame& f = test::cmu_walk().frames[40];
  write_openpose(dir / "f.json", {openpose_people_entry(f, true)});
  const Recording r = read_openpose_json(dir / "f.json", k30Hz);
  ASSERT_EQ(r.frames.size(), 1U);
  for (Joint j : kAllJoints) EXPECT_TRUE(r.frames[0][j].position.isApprox(f[j].position)) << joint_name(j);
}

TEST(OpenPoseJson, Body25MidHipDisagreeingWithHipsMarksHipsMissing) {
  test::TempDir dir;
  json person = openpose_people_entry(test::cmu_walk().frames[40], true);
  person["pose_keypoints_3d"][8 * 4 + 2] = person["pose_keypoints_3d"][8 * 4 + 2].get<double>() + 0.3;
  write_openpose(dir / "f.json", {person});
  const Recording r = read_openpose_json(dir / "f.json", k30Hz);
  EXPECT_TRUE(r.frames[0][Joint::RHip].missing());
  EXPECT_TRUE(r.frames[0][Joint::LHip].missing());
  EXPECT_EQ(r.stats.warnings.size(), 1U);
}

TEST(OpenPoseJson, SeveralPeople) {
  test::TempDir dir;
  const Recording& walk = test::cmu_walk();
  write_openpose(dir / "tracked.json", {openpose_people_entry(walk.frames[1], false, 4), openpose_people_entry(walk.frames[2], false, 7)});
  const Recording tracked = read_openpose_json(dir / "tracked.json", k30Hz);
  ASSERT_EQ(tracked.frames.size(), 2U);
  EXPECT_EQ(tracked.frames[0].person_id, 4U);
  EXPECT_EQ(tracked.frames[1].person_id, 7U);
  EXPECT_TRUE(tracked.stats.warnings.empty());

  write_openpose(dir / "untracked.json", {openpose_people_entry(walk.frames[1], false), openpose_people_entry(walk.frames[2], false)});
  const Recording untracked = read_openpose_json(dir / "untracked.json", k30Hz);
  ASSERT_EQ(untracked.frames.size(), 1U);
  EXPECT_TRUE(untracked.frames[0][Joint::Neck].position.isApprox(walk.frames[1][Joint::Neck].position));
  EXPECT_EQ(untracked.stats.warnings.begin()->first, "several untracked people (person_id -1): kept the first");
}

TEST(OpenPoseJson, BadInputNamesFileAndField) {
  test::TempDir dir;
  json person = openpose_people_entry(test::cmu_walk().frames[0], false);
  person["pose_keypoints_3d"].erase(person["pose_keypoints_3d"].begin());
  write_openpose(dir / "len.json", {person});
  EXPECT_NE(error_of([&] { read_openpose_json(dir / "len.json", k30Hz); }).find("unknown layout: 71 numbers"), std::string::npos);
  json text = openpose_people_entry(test::cmu_walk().frames[0], false);
  text["pose_keypoints_3d"][5] = "x";
  write_openpose(dir / "text.json", {text});
  EXPECT_NE(error_of([&] { read_openpose_json(dir / "text.json", k30Hz); }).find("people[0].pose_keypoints_3d[5]: not a number"),
            std::string::npos);
  test::write_file(dir / "cut.json", R"({"version":1.3,"people":[{"pose_keypoints_3d":[0.1,)");
  const std::string cut = error_of([&] { read_openpose_json(dir / "cut.json", k30Hz); });
  EXPECT_NE(cut.find("cut.json:1: column 52: not valid JSON: "), std::string::npos) << cut;  // one past its 51 bytes
  EXPECT_NE(cut.find("unexpected end of input"), std::string::npos) << cut;
  EXPECT_NE(error_of([&] { read_openpose_json(dir / "text.json", {}); }).find("--rate HZ"), std::string::npos);
  std::filesystem::create_directory(dir / "empty");
  EXPECT_NE(error_of([&] { read_openpose_json(dir / "empty", k30Hz); }).find("folder holds no .json files"), std::string::npos);
}

TEST(OpenPoseJson, ErrorsAndDuplicateKeysGiveLineAndColumn) {
  test::TempDir dir;
  // A pretty-printed file: line 3 holds the error.
  test::write_file(dir / "bad.json", "{\n  \"version\": 1.3,\n  \"people\": [1,, 2]\n}\n");
  const std::string bad = error_of([&] { read_openpose_json(dir / "bad.json", k30Hz); });
  EXPECT_NE(bad.find("bad.json:3: column 16: not valid JSON: "), std::string::npos) << bad;
  // A second "people" (nlohmann keeps one silently): refused at the second key.
  test::write_file(dir / "twice.json", "{\n  \"people\": [],\n  \"version\": 1.3,\n  \"people\": []\n}\n");
  const std::string twice = error_of([&] { read_openpose_json(dir / "twice.json", k30Hz); });
  EXPECT_NE(twice.find("twice.json:4: people: column 3: duplicate key"), std::string::npos) << twice;
}

// MMPose-style COCO-17 prediction entry from a real frame.
json coco17_frame(const SkeletonFrame& f, int frame_id, double r_shoulder_score = 0.95) {
  const Joint order[17] = {Joint::Nose,   Joint::LEye,   Joint::REye,   Joint::LEar,  Joint::REar,  Joint::LShoulder,
                           Joint::RShoulder, Joint::LElbow, Joint::RElbow, Joint::LWrist, Joint::RWrist, Joint::LHip,
                           Joint::RHip,   Joint::LKnee,  Joint::RKnee,  Joint::LAnkle, Joint::RAnkle};
  json kps = json::array();
  json scores = json::array();
  for (Joint j : order) {
    kps.push_back({f[j].position.x(), f[j].position.y(), f[j].position.z()});
    scores.push_back(j == Joint::RShoulder ? r_shoulder_score : 0.95);
  }
  return json{{"frame_id", frame_id}, {"instances", json::array({json{{"keypoints", kps}, {"keypoint_scores", scores}}})}};
}

TEST(Coco17Json, MappedToCoco18WithSynthesisedNeck) {
  test::TempDir dir;
  const Recording& walk = test::cmu_walk();
  test::write_file(dir / "p.json", json::array({coco17_frame(walk.frames[5], 0), coco17_frame(walk.frames[6], 2, 0.0)}).dump());
  const Recording r = read_coco17_json(dir / "p.json", k30Hz);
  ASSERT_EQ(r.frames.size(), 2U);
  for (Joint j : kAllJoints) {
    if (j == Joint::Neck) continue;
    EXPECT_TRUE(r.frames[0][j].position.isApprox(walk.frames[5][j].position)) << joint_name(j);
  }
  const Eigen::Vector3d mid = 0.5 * (walk.frames[5][Joint::RShoulder].position + walk.frames[5][Joint::LShoulder].position);
  EXPECT_TRUE(r.frames[0][Joint::Neck].position.isApprox(mid));
  // Second frame: right shoulder not seen (score 0) → no neck either.
  EXPECT_TRUE(r.frames[1][Joint::RShoulder].missing());
  EXPECT_TRUE(r.frames[1][Joint::Neck].missing());
  EXPECT_DOUBLE_EQ(r.frames[1].timestamp, 2.0 / 30.0);
}

TEST(Coco17Json, MmposeInstanceInfoWrapperIsAccepted) {
  test::TempDir dir;
  test::write_file(dir / "p.json", json{{"meta_info", json::object()}, {"instance_info", json::array({coco17_frame(test::cmu_walk().frames[5], 0)})}}.dump());
  EXPECT_EQ(read_coco17_json(dir / "p.json", k30Hz).frames.size(), 1U);
}

TEST(Coco17Json, BadInput) {
  test::TempDir dir;
  json two_d = coco17_frame(test::cmu_walk().frames[5], 0);
  two_d["instances"][0]["keypoints"][3] = {0.1, 0.2};
  test::write_file(dir / "2d.json", json::array({two_d}).dump());
  EXPECT_NE(error_of([&] { read_coco17_json(dir / "2d.json", k30Hz); }).find("2d.json:1: instances[0].keypoints[3]: 2-D keypoint"),
            std::string::npos);
  test::write_file(dir / "back.json", json::array({coco17_frame(test::cmu_walk().frames[5], 3), coco17_frame(test::cmu_walk().frames[6], 1)}).dump());
  EXPECT_NE(error_of([&] { read_coco17_json(dir / "back.json", k30Hz); }).find("back.json:2: frame_id: goes backwards"), std::string::npos);
  json short_list = coco17_frame(test::cmu_walk().frames[5], 0);
  short_list["instances"][0]["keypoints"].erase(0);
  test::write_file(dir / "16.json", json::array({short_list}).dump());
  EXPECT_NE(error_of([&] { read_coco17_json(dir / "16.json", k30Hz); }).find("expected 17 keypoints (COCO-17), got 16"), std::string::npos);
  test::write_file(dir / "empty.json", "[]");
  EXPECT_NE(error_of([&] { read_coco17_json(dir / "empty.json", k30Hz); }).find("empty: no frames"), std::string::npos);
}

}  // namespace
}  // namespace sweepwatch
