#include "sweepwatch/skeleton/calibration.hpp"

#include <cmath>
#include <numeric>

#include <gtest/gtest.h>

#include "test_support.hpp"

namespace sweepwatch {
namespace {

// Frames in which only the right forearm is observed, with the given lengths.
std::vector<SkeletonFrame> forearm_frames(const std::vector<double>& lengths) {
  std::vector<SkeletonFrame> frames;
  for (double len : lengths) {
    SkeletonFrame f;
    f.observe(Joint::RElbow, Eigen::Vector3d(0.3, 0.1, 1.2));
    f.observe(Joint::RWrist, Eigen::Vector3d(0.3, 0.1, 1.2) + len * Eigen::Vector3d(0.6, 0.0, 0.8));
    frames.push_back(f);
  }
  return frames;
}

TEST(Calibration, MeanAndSampleStandardDeviation) {
  const std::vector<double> lengths = {0.24, 0.26, 0.25, 0.27, 0.23};
  const Calibration c = calibrate(forearm_frames(lengths), default_adult_profile(), {3.0, 0.02, 0.15, 10});
  const SegmentLimits& l = c.profile[Segment::RForearm];
  EXPECT_EQ(l.samples, 5U);
  EXPECT_NEAR(l.nominal_m, 0.25, 1e-12);
  const double sd = std::sqrt((0.01 * 0.01 * 2 + 0.02 * 0.02 * 2) / 4.0);
  EXPECT_NEAR(l.stddev_m, sd, 1e-12);
  EXPECT_NEAR(l.tolerance_m, 3.0 * sd, 1e-12);
  const SegmentHistogram& h = c.histograms[index(Segment::RForearm)];
  EXPECT_EQ(std::accumulate(h.counts.begin(), h.counts.end(), std::size_t{0}), 5U);
  EXPECT_NEAR(h.min_m, 0.23, 1e-12);
}

TEST(Calibration, ToleranceIsClampedToFloorAndCeiling) {
  const Calibration tight = calibrate(forearm_frames({0.25, 0.25, 0.25}), default_adult_profile());
  EXPECT_DOUBLE_EQ(tight.profile[Segment::RForearm].tolerance_m, 0.02);
  const Calibration loose = calibrate(forearm_frames({0.1, 0.5, 0.1, 0.5}), default_adult_profile());
  EXPECT_DOUBLE_EQ(loose.profile[Segment::RForearm].tolerance_m, 0.15);
}

TEST(Calibration, UnmeasuredSegmentsKeepTheBaseProfile) {
  const BodyProfile base = default_adult_profile();
  const Calibration c = calibrate(forearm_frames({0.25}), base);
  EXPECT_EQ(c.profile[Segment::LThigh].samples, 0U);
  EXPECT_DOUBLE_EQ(c.profile[Segment::LThigh].nominal_m, base[Segment::LThigh].nominal_m);
  EXPECT_TRUE(c.histograms[index(Segment::LThigh)].counts.empty());
}

TEST(Calibration, RejectsBadOptions) {
  EXPECT_THROW(calibrate({}, default_adult_profile(), {0.0, 0.02, 0.15, 10}), std::invalid_argument);
  EXPECT_THROW(calibrate({}, default_adult_profile(), {3.0, 0.2, 0.15, 10}), std::invalid_argument);
  EXPECT_THROW(calibrate({}, default_adult_profile(), {3.0, 0.02, 0.15, 0}), std::invalid_argument);
}

TEST(Calibration, RealClipGivesRigidBoneStatistics) {
  // Mocap bones are rigid: every limb segment's deviation is ~0 and its length an adult's.
  const Calibration c = calibrate(test::cmu_walk().frames, default_adult_profile());
  for (Segment s : {Segment::RThigh, Segment::LThigh, Segment::RShin, Segment::LUpperArm}) {
    EXPECT_EQ(c.profile[s].samples, test::cmu_walk().frames.size());
    EXPECT_LT(c.profile[s].stddev_m, 1e-9);
    EXPECT_GT(c.profile[s].nominal_m, 0.25);
    EXPECT_LT(c.profile[s].nominal_m, 0.55);
  }
}

TEST(Calibration, HistogramFilesListEveryMeasuredSegment) {
  test::TempDir dir;
  const Calibration c = calibrate(test::cmu_walk().frames, default_adult_profile(), {3.0, 0.02, 0.15, 12});
  write_histograms_csv(c, dir / "h.csv");
  write_histograms_svg(c, dir / "h.svg");
  const std::string csv = test::read_file(dir / "h.csv");
  EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), 1 + 12 * static_cast<long>(kSegmentCount));
  EXPECT_EQ(csv.rfind("segment,bin_low_m,bin_high_m,count\n", 0), 0U);
  const std::string svg = test::read_file(dir / "h.svg");
  EXPECT_NE(svg.find("<svg"), std::string::npos);
  EXPECT_NE(svg.find("</svg>"), std::string::npos);
  for (Segment s : kAllSegments) EXPECT_NE(svg.find(std::string(segment_name(s)) + ":"), std::string::npos);
}

}  // namespace
}  // namespace sweepwatch
