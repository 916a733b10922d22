#include "sweepwatch/io/bvh.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <string>

#include "sweepwatch/core/input_error.hpp"
#include "test_support.hpp"

namespace sweepwatch {
namespace {

double length(const SkeletonFrame& f, Joint a, Joint b) { return (f[a].position - f[b].position).norm(); }

std::string bvh_error(const std::string& text, const BvhImportOptions& o = {}) {
  test::TempDir dir;
  test::write_file(dir / "clip.bvh", text);
  try {
    read_bvh(dir / "clip.bvh", o);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

const std::string& walk_text() {
  static const std::string t = test::read_file(test::data_file("mocap/cmu/07_01.bvh"));
  return t;
}

TEST(Bvh, CmuWalkHasRigidAdultBones) {
  const Recording& r = test::cmu_walk();
  ASSERT_EQ(r.frames.size(), 316U);  // 317 frames less the added T-pose
  EXPECT_NEAR(r.nominal_rate_hz, 120.0, 0.01);
  const SkeletonFrame& first = r.frames.front();
  // Limb bones and face points each span one rigid BVH segment: constant to round-off.
  const Bone rigid[] = {{Joint::RShoulder, Joint::RElbow}, {Joint::RElbow, Joint::RWrist}, {Joint::LShoulder, Joint::LElbow},
                        {Joint::LElbow, Joint::LWrist},    {Joint::RHip, Joint::RKnee},     {Joint::RKnee, Joint::RAnkle},
                        {Joint::LHip, Joint::LKnee},       {Joint::LKnee, Joint::LAnkle},   {Joint::Nose, Joint::REye},
                        {Joint::Nose, Joint::LEar},        {Joint::RHip, Joint::LHip}};
  for (const Bone& b : rigid) {
    const double l0 = length(first, b.from, b.to);
    for (const SkeletonFrame& f : r.frames) ASSERT_NEAR(length(f, b.from, b.to), l0, 1e-9) << joint_name(b.to);
  }
  for (auto [a, b] : {std::pair{Joint::RHip, Joint::RKnee}, std::pair{Joint::LHip, Joint::LKnee}}) {
    EXPECT_GT(length(first, a, b), 0.35);
    EXPECT_LT(length(first, a, b), 0.55);
  }
  EXPECT_GT(length(first, Joint::RShoulder, Joint::RElbow), 0.22);
  EXPECT_LT(length(first, Joint::RShoulder, Joint::RElbow), 0.38);
}

TEST(Bvh, ZIsUpAndLeftIsLeft) {
  for (const char* clip : {"mocap/cmu/07_01.bvh", "mocap/bvh11/scaled_131_01.bvh"}) {
    const Recording r = read_bvh(test::data_file(clip));
    for (const SkeletonFrame& f : r.frames) {
      ASSERT_GT(f[Joint::Nose].position.z(), f[Joint::Neck].position.z() - 0.05) << clip;
      ASSERT_GT(f[Joint::Neck].position.z(), f[Joint::RHip].position.z() + 0.3) << clip;
      ASSERT_GT(f[Joint::RHip].position.z(), f[Joint::RAnkle].position.z() + 0.15) << clip;  // even mid-swing
      // Facing direction from the torso: the left hip is to the left of the right hip.
      const Eigen::Vector3d face = (f[Joint::Nose].position - f[Joint::Neck].position);
      const Eigen::Vector3d right_to_left = f[Joint::LHip].position - f[Joint::RHip].position;
      const Eigen::Vector3d up = Eigen::Vector3d::UnitZ();
      ASSERT_GT(up.cross(face).dot(right_to_left), 0.0) << clip;  // left = up × forward
    }
  }
}

TEST(Bvh, Bvh11NamingIsInMetresAndKeepsFirstFrame) {
  const Recording r = read_bvh(test::data_file("mocap/bvh11/scaled_131_01.bvh"));
  EXPECT_EQ(r.frames.size(), 995U);
  const double thigh = length(r.frames[0], Joint::LHip, Joint::LKnee);
  EXPECT_NEAR(thigh, std::hypot(0.140731, 0.386656), 1e-6);  // the file's own LeftKnee OFFSET
}

TEST(Bvh, SameClipReadTwiceIsIdentical) {
  const Recording a = read_bvh(test::data_file("mocap/cmu/62_08.bvh"));
  const Recording b = read_bvh(test::data_file("mocap/cmu/62_08.bvh"));
  ASSERT_EQ(a.frames.size(), b.frames.size());
  for (std::size_t i = 0; i < a.frames.size(); ++i) {
    ASSERT_EQ(a.frames[i].timestamp, b.frames[i].timestamp);
    for (Joint j : kAllJoints) ASSERT_EQ(a.frames[i][j].position, b.frames[i][j].position);
  }
}

TEST(Bvh, PlacementIsARigidMotionOfTheClip) {
  BvhImportOptions o;
  o.T_world_mocap = Eigen::Translation3d(1.0, -2.0, 0.5) * Eigen::AngleAxisd(0.7, Eigen::Vector3d::UnitZ());
  const Recording moved = read_bvh(test::data_file("mocap/cmu/07_01.bvh"), o);
  const Recording& base = test::cmu_walk();
  for (std::size_t i = 0; i < base.frames.size(); i += 50)
    for (Joint j : kAllJoints)
      EXPECT_TRUE(moved.frames[i][j].position.isApprox(o.T_world_mocap * base.frames[i][j].position, 1e-12));
}

TEST(Bvh, TruncatedLastLineNamesTheLine) {
  std::string t = walk_text();
  t.resize(t.size() - 200);
  const std::string e = bvh_error(t);
  EXPECT_NE(e.find("clip.bvh:504: last line has no final newline: file cut short?"), std::string::npos) << e;
}

TEST(Bvh, ShortLineInsideTheFileNamesTheLine) {
  std::string t = walk_text();
  const auto space = t.rfind(' ', t.size() - 2);  // before the last value of the last line (504)
  t.erase(space, t.size() - 1 - space);           // that value removed, the final newline kept
  const std::string e = bvh_error(t);
  EXPECT_NE(e.find("clip.bvh:504: expected 96 channel values, found 95 (truncated line?)"), std::string::npos) << e;
}

TEST(Bvh, LastNumberCutWithoutFinalNewlineIsRefused) {
  std::string t = walk_text();
  ASSERT_EQ(t.back(), '\n');
  const auto lines = static_cast<std::size_t>(std::count(t.begin(), t.end(), '\n'));  // the last line's number
  t.pop_back();
  if (t.back() == '\r') t.pop_back();  // the CMU file has CRLF line ends
  // Cut two characters off the last number: it still parses, as a different number.
  const std::string last_value = t.substr(t.rfind(' ') + 1);
  ASSERT_GE(last_value.size(), 4U) << last_value;
  t.resize(t.size() - 2);
  const std::string e = bvh_error(t);
  EXPECT_NE(e.find("clip.bvh:" + std::to_string(lines) + ": last line has no final newline: file cut short?"), std::string::npos)
      << e;
  // Without the final newline alone (nothing cut), it is refused the same way.
  std::string whole = walk_text();
  whole.pop_back();
  EXPECT_NE(bvh_error(whole).find("clip.bvh:" + std::to_string(lines) + ": last line has no final newline"), std::string::npos);
}

// HIERARCHY, then a chain of `depth` joints (the root, J1..J{depth-1}, 4 lines each), then one frame.
std::string nested_bvh(std::size_t depth) {
  std::string t = "HIERARCHY\nROOT Hips\n{\nOFFSET 0 0 0\nCHANNELS 1 Xposition\n";  // lines 1-5
  for (std::size_t k = 1; k < depth; ++k) t += "JOINT J" + std::to_string(k) + "\n{\nOFFSET 0 0 1\nCHANNELS 0\n";
  for (std::size_t k = 0; k < depth; ++k) t += "}\n";
  return t + "MOTION\nFrames: 1\nFrame Time: 0.01\n0\n";
}

TEST(Bvh, DeepNestingIsRefusedWithTheLineNotACrash) {
  // 50,000 levels overflowed the stack of the recursive parser. The root is depth 1, so joint
  // J256 is depth 257, the first one refused; J_k's name is on line 6 + 4 (k - 1).
  const std::string e = bvh_error(nested_bvh(50000));
  EXPECT_NE(e.find("clip.bvh:1026: J256: joints nested deeper than 256 levels"), std::string::npos) << e.substr(0, 300);
  // 256 levels are read (and refused later, for what they are: not a human skeleton).
  const std::string ok_depth = bvh_error(nested_bvh(256));
  EXPECT_EQ(ok_depth.find("nested"), std::string::npos) << ok_depth;
  EXPECT_NE(ok_depth.find("unknown joint naming"), std::string::npos) << ok_depth;
}

TEST(Bvh, HugeFrameCountIsRefusedBeforeAnyAllocation) {
  std::string t = walk_text();
  const auto at = t.find("Frames:");
  t.replace(at, t.find('\n', at) - at, "Frames: 100000000000000");
  const std::string e = bvh_error(t);
  EXPECT_NE(e.find("Frames: says 100000000000000 frames, the file has only"), std::string::npos) << e;
}

TEST(Bvh, FrameCountMismatchIsReported) {
  std::string t = walk_text();
  t.resize(t.rfind('\n', t.size() - 2) + 1);  // drop the last motion line whole
  const std::string e = bvh_error(t);
  EXPECT_NE(e.find("Frames: says 317 frames, the file has 316"), std::string::npos) << e;
}

TEST(Bvh, NonFiniteValueNamesLineAndField) {
  std::string t = walk_text();
  const auto motion = t.find("Frame Time");
  const auto line = t.find('\n', motion) + 1;  // first motion line (line 188)
  t.replace(line, t.find(' ', line) - line, "nan");
  const std::string e = bvh_error(t);
  EXPECT_NE(e.find("clip.bvh:188: Hips.Xposition: column 1: 'nan' is not a finite number"), std::string::npos) << e;
}

TEST(Bvh, UnknownNamingEmptyFileAndBadScaleAreRefused) {
  std::string t = walk_text();
  for (auto p = t.find("LeftForeArm"); p != std::string::npos; p = t.find("LeftForeArm")) t.replace(p, 11, "LeftLowArm");
  EXPECT_NE(bvh_error(t).find("unknown joint naming"), std::string::npos);
  EXPECT_NE(bvh_error("").find("empty file"), std::string::npos);
  EXPECT_NE(bvh_error("HIERARCHY\nROOT Hips\n{\n").find("clip.bvh:3: MOTION: missing"), std::string::npos);
  EXPECT_NE(bvh_error("HIERARCHY\nROOT Hips\n{\nMOTION\n").find("clip.bvh:4: hierarchy ends early"), std::string::npos)
      << bvh_error("HIERARCHY\nROOT Hips\n{\nMOTION\n");
  EXPECT_NE(bvh_error("HIERARCHY\nROOT Hips\n{\nOFFSET 0 0 0\nCHANNELS 1 Wrotation\n}\nMOTION\n").find("unknown channel 'Wrotation'"),
            std::string::npos);
  BvhImportOptions o;
  o.scale = 1.0;  // CMU units taken as metres: a 7 m thigh
  EXPECT_NE(bvh_error(walk_text(), o).find("is not an adult's"), std::string::npos);
}

}  // namespace
}  // namespace sweepwatch
