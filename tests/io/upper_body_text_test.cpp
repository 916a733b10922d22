#include "sweepwatch/io/upper_body_text.hpp"

#include <gtest/gtest.h>

#include "sweepwatch/core/input_error.hpp"
#include "test_support.hpp"

namespace sweepwatch {
namespace {

const char* kTrial = "skeleton/openpose_realsense_assembly/Task1/Human1/trial1.txt";

TEST(UpperBodyText, RealTrialHasConstantBoneLengthsPerColumnMapping) {
  // The data set was post-processed to constant bone lengths: only the right column mapping
  // gives constant shoulder–elbow and elbow–wrist distances.
  const Recording r = read_upper_body_text(test::data_file(kTrial), {30.0, 0});
  ASSERT_EQ(r.frames.size(), 925U);
  const SkeletonFrame& f0 = r.frames.front();
  const auto len = [](const SkeletonFrame& f, Joint a, Joint b) { return (f[a].position - f[b].position).norm(); };
  for (auto [a, b] : {std::pair{Joint::LShoulder, Joint::LElbow}, std::pair{Joint::LElbow, Joint::LWrist},
                      std::pair{Joint::RShoulder, Joint::RElbow}, std::pair{Joint::RElbow, Joint::RWrist}}) {
    const double l0 = len(f0, a, b);
    EXPECT_GT(l0, 0.15);
    EXPECT_LT(l0, 0.45);
    for (const SkeletonFrame& f : r.frames) ASSERT_NEAR(len(f, a, b), l0, 1e-3) << joint_name(b);
  }
  EXPECT_EQ(f0.count(JointStatus::Observed), 7U);  // six joints and the synthesised neck
  EXPECT_TRUE(f0[Joint::Neck].position.isApprox(0.5 * (f0[Joint::LShoulder].position + f0[Joint::RShoulder].position)));
  EXPECT_TRUE(f0[Joint::RHip].missing());
  EXPECT_DOUBLE_EQ(r.frames[30].timestamp, 1.0);
}

std::string upper_body_error(const std::string& text, double rate = 30.0) {
  test::TempDir dir;
  test::write_file(dir / "t.txt", text);
  try {
    read_upper_body_text(dir / "t.txt", {rate, 0});
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(UpperBodyText, BadInputNamesLineAndField) {
  const std::string row = "1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18\n";
  EXPECT_NE(upper_body_error(row + "1 2 3 4 5\n").find("t.txt:2: expected 18 values, found 5 (truncated line?)"), std::string::npos);
  EXPECT_NE(upper_body_error(row + "1 2 3 4 nan 6 7 8 9 10 11 12 13 14 15 16 17 18\n").find("t.txt:2: r_wrist.y: column 5: 'nan' is not a finite number"), std::string::npos)
      << upper_body_error(row + "1 2 3 4 nan 6 7 8 9 10 11 12 13 14 15 16 17 18\n");
  EXPECT_NE(upper_body_error("1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 x\n").find("t.txt:1: r_shoulder.z: column 18: 'x' is not a finite number"), std::string::npos);
  EXPECT_NE(upper_body_error(row + row.substr(0, row.size() - 1) + " 19\n").find("more than 18 values"), std::string::npos);
  EXPECT_NE(upper_body_error("").find("empty: no frames"), std::string::npos);
  EXPECT_NE(upper_body_error(row, 0.0).find("--rate HZ"), std::string::npos);
}

TEST(UpperBodyText, LastNumberCutWithoutFinalNewlineIsRefused) {
  // "... 17 4.9170" cut to "... 17 4.91": 18 values that parse, one of them wrong.
  const std::string row = "1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 4.9170\n";
  const std::string cut = row.substr(0, row.size() - 3);
  ASSERT_EQ(cut.substr(cut.size() - 4), "4.91");
  EXPECT_EQ(upper_body_error(row + row), "");
  EXPECT_NE(upper_body_error(row + cut).find("t.txt:2: last line has no final newline: file cut short?"), std::string::npos)
      << upper_body_error(row + cut);
  EXPECT_NE(upper_body_error(row + "\n" + cut).find("t.txt:3: last line has no final newline"), std::string::npos);
}

}  // namespace
}  // namespace sweepwatch
