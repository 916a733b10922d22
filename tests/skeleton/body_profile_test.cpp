#include "sweepwatch/skeleton/body_profile.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <string>
#include <utility>
#include <vector>

#include "sweepwatch/core/input_error.hpp"
#include "test_support.hpp"

namespace sweepwatch {
namespace {

TEST(BodyProfile, SaveLoadRoundTrip) {
  test::TempDir dir;
  BodyProfile p = default_adult_profile();
  p.name = "alice";
  p[Segment::LShin].nominal_m = 0.4321;
  p[Segment::LShin].stddev_m = 0.0123;
  p[Segment::LShin].samples = 77;
  p.dimensions.arm_half_width_m = 0.061;
  p.dimensions.crotch_torso = Eigen::Vector3d(0.55, 0.01, -0.02);
  save_body_profile(p, dir / "p.yaml");
  const BodyProfile q = load_body_profile(dir / "p.yaml");
  EXPECT_EQ(q.name, "alice");
  for (Segment s : kAllSegments) {
    EXPECT_NEAR(q[s].nominal_m, p[s].nominal_m, 1e-6);
    EXPECT_NEAR(q[s].tolerance_m, p[s].tolerance_m, 1e-6);
    EXPECT_EQ(q[s].samples, p[s].samples);
  }
  EXPECT_NEAR(q.dimensions.arm_half_width_m, 0.061, 1e-9);
  EXPECT_TRUE(q.dimensions.crotch_torso.isApprox(p.dimensions.crotch_torso, 1e-6));
}

// Loads `text` and returns the error message (empty when it loaded).
std::string load_error(const std::string& text) {
  test::TempDir dir;
  test::write_file(dir / "p.yaml", text);
  try {
    load_body_profile(dir / "p.yaml");
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

std::string valid_profile_text() {
  test::TempDir dir;
  save_body_profile(default_adult_profile(), dir / "p.yaml");
  return test::read_file(dir / "p.yaml");
}

TEST(BodyProfile, MissingFieldIsNamed) {
  std::string text = valid_profile_text();
  const auto at = text.find("  r_thigh:");
  text.erase(at, text.find('\n', at) - at + 1);
  EXPECT_NE(load_error(text).find("segments.r_thigh: missing"), std::string::npos) << load_error(text);
}

TEST(BodyProfile, NegativeToleranceNamesLineAndField) {
  std::string text = valid_profile_text();
  const auto at = text.find("tolerance", text.find("l_shin:"));
  text.replace(at, std::string("tolerance: 0.15").size(), "tolerance: -1");
  const std::string e = load_error(text);
  EXPECT_NE(e.find("segments.l_shin.tolerance: must be > 0"), std::string::npos) << e;
  EXPECT_NE(e.find("p.yaml:"), std::string::npos) << e;
}

TEST(BodyProfile, UnknownSegmentVersionAndSyntaxAreRefused) {
  std::string unknown = valid_profile_text();
  unknown.insert(unknown.find("  neck:"), "  tail: {nominal: 1, tolerance: 1}\n");
  EXPECT_NE(load_error(unknown).find("segments.tail: unknown segment"), std::string::npos) << load_error(unknown);
  std::string version = valid_profile_text();
  version.replace(version.find("sweepwatch_body_profile: 1"), 26, "sweepwatch_body_profile: 9");
  EXPECT_NE(load_error(version).find("unsupported version"), std::string::npos);
  EXPECT_NE(load_error("segments: [1, 2\n").find("p.yaml:"), std::string::npos);
  EXPECT_NE(load_error("").find("expected a YAML mapping"), std::string::npos) << load_error("");
}

TEST(BodyProfile, WrongKindsOfNodeNameTheirField) {
  // yaml-cpp's own exceptions (BadSubscript, TypedBadConversion) never escape.
  std::string scalar_segment = valid_profile_text();
  const auto at = scalar_segment.find("  r_thigh:");
  scalar_segment.replace(at, scalar_segment.find('\n', at) - at, "  r_thigh: 0.42");
  EXPECT_NE(load_error(scalar_segment).find("segments.r_thigh: expected a mapping"), std::string::npos) << load_error(scalar_segment);
  std::string list_name = valid_profile_text();
  list_name.replace(list_name.find("name: "), 6, "name: [a, b]\nx: ");  // line 3, after the comment and the version
  EXPECT_NE(load_error(list_name).find("p.yaml:3: name: expected a string"), std::string::npos) << load_error(list_name);
  EXPECT_NE(load_error("sweepwatch_body_profile: 1\nsegments: 5\n").find("p.yaml:2: segments: expected a mapping"), std::string::npos)
      << load_error("sweepwatch_body_profile: 1\nsegments: 5\n");
}

TEST(BodyProfile, SamplesMustBeAWholeNumberAtLeastZero) {
  const std::string text = valid_profile_text();
  const std::string good = "samples: 0";
  ASSERT_NE(text.find(good, text.find("l_shin:")), std::string::npos) << text;
  for (const char* bad : {"samples: -1", "samples: 2.5", "samples: 1e300", "samples: many"}) {
    std::string t = text;
    t.replace(t.find(good, t.find("l_shin:")), good.size(), bad);
    const std::string e = load_error(t);
    const std::string line = std::to_string(1 + std::count(t.begin(), t.begin() + static_cast<std::ptrdiff_t>(t.find(bad)), '\n'));
    EXPECT_NE(e.find("p.yaml:" + line + ": segments.l_shin.samples: "), std::string::npos) << bad << ": " << e;
  }
  std::string many = text;
  many.replace(many.find(good, many.find("l_shin:")), good.size(), "samples: 12");
  EXPECT_EQ(load_error(many), "");
}

TEST(BodyProfile, EveryMalformedShapeIsAnInputErrorWithItsField) {
  // Each a node of the wrong kind where the loader looks: only InputError may come out (load_error
  // lets anything else escape and fail the test), naming the file and a field.
  const std::string v = "sweepwatch_body_profile: 1\n";
  const std::vector<std::pair<std::string, std::string>> cases = {
      {v + "segments: [1, 2]\n", "p.yaml:2: segments: expected a mapping"},
      {v + "segments:\n", "segments.neck: missing"},
      {v + "segments: {neck: [1, 2]}\n", "p.yaml:2: segments.neck: expected a mapping"},
      {v + "segments: {neck: {nominal: {a: 1}, tolerance: 1}}\n", "segments.neck.nominal: expected a number"},
      {v + "segments: {neck: {nominal: [1], tolerance: 1}}\n", "segments.neck.nominal: expected a number"},
      {"sweepwatch_body_profile: [1]\n", "sweepwatch_body_profile: expected a number"},
      {"sweepwatch_body_profile: {a: 1}\n", "sweepwatch_body_profile: expected a number"},
  };
  for (const auto& [text, expected] : cases) EXPECT_NE(load_error(text).find(expected), std::string::npos) << text << load_error(text);
  std::string dims = valid_profile_text();
  const auto at = dims.find("dimensions:");
  dims.replace(at, dims.size() - at, "dimensions: 5\n");
  EXPECT_NE(load_error(dims).find(": dimensions: expected a mapping"), std::string::npos) << load_error(dims);
  std::string dim_list = valid_profile_text();
  dim_list.replace(dim_list.find("arm_half_width: "), 16, "arm_half_width: [1, 2]\n  x: ");
  EXPECT_NE(load_error(dim_list).find("dimensions.arm_half_width: expected a number"), std::string::npos) << load_error(dim_list);
  std::string key_list = valid_profile_text();
  key_list.insert(key_list.find("  neck:"), "  ? [a, b]\n  : 1\n");
  EXPECT_NE(load_error(key_list).find("segments: expected a segment name"), std::string::npos) << load_error(key_list);
}

TEST(BodyProfile, ASegmentGivenTwiceIsRefused) {
  std::string text = valid_profile_text();
  const auto at = text.find("  l_shin:");
  const std::string entry = text.substr(at, text.find('\n', at) - at + 1);
  text.insert(text.find("  neck:"), entry);
  const std::string line = std::to_string(1 + std::count(text.begin(), text.begin() + static_cast<std::ptrdiff_t>(text.find("  l_shin:", text.find("  l_shin:") + 1)), '\n'));
  const std::string e = load_error(text);
  EXPECT_NE(e.find("p.yaml:" + line + ": segments.l_shin: duplicate key (first at line "), std::string::npos) << e;
}

}  // namespace
}  // namespace sweepwatch
