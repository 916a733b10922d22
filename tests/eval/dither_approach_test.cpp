// Where the dither test's hand starts (`dither.approach_from`): the suite reads it and refuses a
// start outside its range, and the approach then starts there. Oracle of the second test: the
// wrist starts `approach_from` from each point, and the hand is the ground truth's sphere of
// 0.06 m at the wrist, so no frame of an approach can be farther from a robot that contains the
// point than approach_from − 0.06 m; the joint points (origins on the link paths) are inside it.

#include <algorithm>
#include <filesystem>
#include <stdexcept>
#include <string>

#include <gtest/gtest.h>

#include "sweepwatch/core/input_error.hpp"
#include "sweepwatch/eval/evaluation.hpp"
#include "sweepwatch/io/bvh.hpp"
#include "sweepwatch/scenario/scenario.hpp"
#include "sweepwatch/sim/ground_truth.hpp"
#include "sanitized_scale.hpp"
#include "test_support.hpp"

namespace sweepwatch {
namespace {

const std::filesystem::path kRepository(SWEEPWATCH_SOURCE_DIR);

std::string suite_with_dither(const std::string& dither) {
  return "sweepwatch_suite: 1\nname: t\nscenarios: [" + (kRepository / "scenarios" / "fig7-still-robot-touched.yaml").string() +
         "]\ntrackers:\n  - {name: clean}\ndither:\n" + dither;
}

TEST(DitherApproach, TheSuiteReadsWhereTheHandStartsAndRefusesAStartOutsideItsRange) {
  test::TempDir dir;
  test::write_file(dir / "default.yaml", suite_with_dither("  runs: 1\n"));
  EXPECT_DOUBLE_EQ(load_suite(dir / "default.yaml").dither_approach_from_m, 0.40);
  test::write_file(dir / "far.yaml", suite_with_dither("  runs: 1\n  approach_from: 0.6\n"));
  EXPECT_DOUBLE_EQ(load_suite(dir / "far.yaml").dither_approach_from_m, 0.6);
  for (const char* bad : {"1.5", "0.1", "-0.4", ".nan", "far"}) {
    test::write_file(dir / "bad.yaml", suite_with_dither(std::string("  runs: 1\n  approach_from: ") + bad + "\n"));
    try {
      (void)load_suite(dir / "bad.yaml");
      ADD_FAILURE() << bad << " was taken";
    } catch (const InputError& e) {
      EXPECT_EQ(e.field(), "dither.approach_from") << bad;
      EXPECT_EQ(e.line(), 8U) << bad << ": " << e.what();
    }
  }
}

// EVALUATION.md's 50-seed figures come from these suites: the default suite's dither test (its
// variants' camera counts, its start, 0.40 m; and 0.60 m) with 50 seeds a location.
TEST(DitherApproach, TheFiftySeedSuitesAreTheDitherTestWithFiftySeeds) {
  const Suite near = load_suite(kRepository / "evaluation" / "dither-50-seeds.yaml");
  const Suite far = load_suite(kRepository / "evaluation" / "dither-50-seeds-060.yaml");
  const Suite base = load_suite(kRepository / "evaluation" / "suite.yaml");
  EXPECT_EQ(near.dither_runs, 50U);
  EXPECT_EQ(far.dither_runs, 50U);
  EXPECT_DOUBLE_EQ(near.dither_approach_from_m, base.dither_approach_from_m);
  EXPECT_DOUBLE_EQ(far.dither_approach_from_m, 0.60);
  ASSERT_EQ(near.dither_variants.size(), 2U);
  ASSERT_EQ(far.dither_variants.size(), 1U);
  EXPECT_EQ(near.dither_variants[0].cameras, 1U);
  EXPECT_EQ(near.dither_variants[1].cameras, 2U);
  EXPECT_EQ(far.dither_variants[0].cameras, 2U);
  EXPECT_EQ(near.runs.front().scenario, base.runs.front().scenario);
  EXPECT_EQ(far.runs.front().scenario, base.runs.front().scenario);
}

MonitorEvent dither_event(double t, Verdict v, VerdictReason why, bool accepted = true) {
  MonitorEvent e;
  e.time = t;
  e.has_frame = true;
  e.frame_accepted = accepted;
  e.verdict = v;
  e.reason = why;
  e.collision.collision = why == VerdictReason::CollisionPredicted;
  return e;
}

// The counting rule of the dither test (DitherRunCount) on events made by hand, each answer read
// off them: the lead-in's frames (a monitor that has just started stops 0.35 m out) are left out;
// a `resuming` stop is clear; a held verdict is the last fresh one's; `no data` says nothing of
// distance but is blind at contact.
TEST(DitherRunCount, LeavesOutTheLeadInAndCountsHeldAndResumingFramesAsTheirVerdictsSay) {
  constexpr double kIn = kDitherLeadIn_s;
  DitherRunCount c;
  c.add(dither_event(0.0, Verdict::Stop, VerdictReason::HeldAfterRejection, false), 0.36);  // not yet seeing
  c.add(dither_event(0.1, Verdict::Stop, VerdictReason::CollisionPredicted), 0.35);          // the lead-in
  c.add(dither_event(kIn - 0.01, Verdict::Stop, VerdictReason::CollisionPredicted), 0.35);
  c.add(dither_event(kIn, Verdict::Stop, VerdictReason::Resuming), 0.34);  // the hold after it: clear
  c.add(dither_event(kIn + 0.1, Verdict::Clear, VerdictReason::NoCollision), 0.30);
  c.add(dither_event(kIn + 0.2, Verdict::Slow, VerdictReason::CollisionPredicted), 0.20);
  c.add(dither_event(kIn + 0.3, Verdict::Clear, VerdictReason::NoCollision), 0.15);
  c.add(dither_event(kIn + 0.4, Verdict::Stop, VerdictReason::CollisionPredicted), 0.12);
  c.add(dither_event(kIn + 0.5, Verdict::Stop, VerdictReason::HeldAfterRejection, false), 0.11);  // held: a stop
  c.add(dither_event(kIn + 0.6, Verdict::Stop, VerdictReason::Resuming), 0.10);  // clear
  c.add(dither_event(kIn + 0.7, Verdict::Stop, VerdictReason::CollisionPredicted), 0.05);
  EXPECT_DOUBLE_EQ(c.flicker_start_m(), 0.20);
  EXPECT_DOUBLE_EQ(c.solid_m(), 0.10);
  EXPECT_FALSE(c.blind_at_contact());
  c.add(dither_event(kIn + 0.8, Verdict::Stop, VerdictReason::NoData, false), 0.03);
  c.add(dither_event(kIn + 0.9, Verdict::Stop, VerdictReason::HeldAfterRejection, false), 0.01);  // blind too
  c.add(dither_event(kIn + 1.0, Verdict::Clear, VerdictReason::NoCollision), -0.01);            // contact: over
  EXPECT_DOUBLE_EQ(c.flicker_start_m(), 0.20);
  EXPECT_DOUBLE_EQ(c.solid_m(), 0.10);
  EXPECT_TRUE(c.blind_at_contact());
  // A frame that predicted a contact while a `no data` stop's own hold keeps that reason
  // (docs/DESIGN.md 6.6) detected it: it counts, and it is not blind.
  DitherRunCount held;
  held.add(dither_event(kIn + 0.1, Verdict::Clear, VerdictReason::NoCollision), 0.30);
  held.add(dither_event(kIn + 0.2, Verdict::Stop, VerdictReason::NoData, false), 0.25);
  MonitorEvent predicted_while_held = dither_event(kIn + 0.3, Verdict::Stop, VerdictReason::NoData);
  predicted_while_held.collision.collision = true;
  held.add(predicted_while_held, 0.22);
  held.add(dither_event(kIn + 0.4, Verdict::Clear, VerdictReason::NoCollision), -0.01);
  EXPECT_DOUBLE_EQ(held.flicker_start_m(), 0.22);
  EXPECT_FALSE(held.blind_at_contact());
  DitherRunCount never;
  never.add(dither_event(kIn + 0.1, Verdict::Clear, VerdictReason::NoCollision), 0.2);
  EXPECT_EQ(never.flicker_start_m(), 0.0);
  EXPECT_EQ(never.solid_m(), 0.0);
}

TEST(DitherApproach, AnApproachFromFartherOutStartsFartherOut) {
  const Scenario base = load_scenario(kRepository / "scenarios" / "fig7-still-robot-touched.yaml");
  const Recording standing = read_bvh(kRepository / "data" / "mocap" / "cmu" / "79_13.bvh");
  EXPECT_THROW((void)dither_test(base, standing, 1, {}, {}, 0.1), std::invalid_argument);
  // A robot grown by 0.45 m is within reach of every frame of either approach, so the flicker
  // starts at the farthest frame measured: where the approach begins (after the lead-in).
  Scenario fat = base;
  fat.robot_margin_m = 0.45;
  constexpr double kFrom = 0.60;
  const double hand = HumanCapsuleRadii{}.hand;
  const auto results = dither_test(fat, standing, 1, {}, {}, kFrom);
  double farthest = 0.0;
  for (const DitherResult& r : results) {
    if (r.point == DitherPoint::Link2) continue;  // the link's middle need not lie inside a capsule
    for (double flicker : r.flicker_start_m) {
      EXPECT_LE(flicker, kFrom - hand) << to_string(r.point);
      farthest = std::max(farthest, flicker);
    }
  }
  // Farther than any frame of an approach from the default 0.40 m can be.
  EXPECT_GT(farthest, kDitherApproachFrom_m - hand);
}

}  // namespace
}  // namespace sweepwatch
