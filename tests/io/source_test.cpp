#include "sweepwatch/io/source.hpp"

#include <gtest/gtest.h>

#include "sweepwatch/core/input_error.hpp"
#include "sweepwatch/io/recording_jsonl.hpp"
#include "test_support.hpp"

namespace sweepwatch {
namespace {

TEST(Source, DispatchesByTypeAndPlacesCameraFrames) {
  SourceOptions o;
  o.rate_hz = 15.0;
  o.T_world_source = Eigen::Translation3d(0.0, 0.0, 1.0) * Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitX());
  const Recording text = read_source(test::data_file("skeleton/openpose_realsense_assembly/Task2/Human1/trial1.txt"), o);
  EXPECT_EQ(text.format, "upper-body-text");
  SourceOptions camera_frame;
  camera_frame.rate_hz = 15.0;
  const Recording raw = read_source(test::data_file("skeleton/openpose_realsense_assembly/Task2/Human1/trial1.txt"), camera_frame);
  EXPECT_TRUE(text.frames[7][Joint::LWrist].position.isApprox(o.T_world_source * raw.frames[7][Joint::LWrist].position));
  EXPECT_TRUE(text.frames[7][Joint::RHip].missing());
  EXPECT_EQ(read_source(test::data_file("mocap/cmu/79_13.bvh")).format, "bvh");
}

TEST(Source, RecordingRoundTripThroughConvert) {
  test::TempDir dir;
  const Recording bvh = read_source(test::data_file("mocap/bvh11/scaled_131_01.bvh"));
  write_recording_jsonl(bvh, dir / "r.jsonl");
  const Recording back = read_source(dir / "r.jsonl");
  EXPECT_EQ(back.format, "sweepwatch-jsonl");
  ASSERT_EQ(back.frames.size(), bvh.frames.size());
  EXPECT_EQ(back.frames.back()[Joint::RAnkle].position, bvh.frames.back()[Joint::RAnkle].position);
}

TEST(Source, UnknownOrAbsentSourceIsAnError) {
  test::TempDir dir;
  test::write_file(dir / "x.csv", "1,2,3\n");
  EXPECT_THROW(read_source(dir / "x.csv"), InputError);
  EXPECT_THROW(read_source(dir / "nothing.jsonl"), InputError);
}

}  // namespace
}  // namespace sweepwatch
