#include "sweepwatch/eval/run_targets.hpp"

#include <string>

#include <gtest/gtest.h>

#include "sweepwatch/eval/evaluation.hpp"
#include "test_support.hpp"

namespace sweepwatch {
namespace {

using V = TargetVerdict;

TargetFacts clear_pass(double closest_m, std::size_t open_stops, std::size_t closed_stops, double productivity) {
  return {.true_contact = false,
          .closest_approach_m = closest_m,
          .robot_margin_m = 0.05,
          .outcome = open_stops > 0 ? RunOutcome::FalseAlarm : RunOutcome::Clear,
          .stop_frames = open_stops,
          .closed_loop = TargetFacts::ClosedLoop{.contacts_moving = 0, .stop_frames = closed_stops, .productivity = productivity}};
}

TEST(RunTargets, APassWellBeyondTheMarginMustNotStopInEitherLoop) {
  // Margin 5 cm: from 10 cm closest approach on, no stop is allowed.
  EXPECT_EQ(judge_targets(clear_pass(0.12, 0, 0, 0.95)).no_stop_when_clear, V::Met);
  EXPECT_EQ(judge_targets(clear_pass(0.12, 3, 0, 0.95)).no_stop_when_clear, V::Missed);  // open loop stopped
  EXPECT_EQ(judge_targets(clear_pass(0.12, 0, 1, 0.95)).no_stop_when_clear, V::Missed);  // closed loop stopped
  EXPECT_EQ(judge_targets(clear_pass(0.10, 1, 1, 0.95)).no_stop_when_clear, V::Missed);  // exactly margin + 5 cm: it applies
  // Closer than margin + 5 cm: a stop is allowed, the target does not apply.
  EXPECT_EQ(judge_targets(clear_pass(0.099, 4, 2, 0.95)).no_stop_when_clear, V::NotApplicable);
  EXPECT_EQ(judge_targets(clear_pass(0.02, 0, 0, 0.95)).no_stop_when_clear, V::NotApplicable);
  // Without a closed loop the open loop decides alone.
  TargetFacts open_only = clear_pass(0.3, 0, 5, 0.95);
  open_only.closed_loop.reset();
  EXPECT_EQ(judge_targets(open_only).no_stop_when_clear, V::Met);
}

TEST(RunTargets, ProductivityCountsInContactFreeRunsOnly) {
  EXPECT_EQ(judge_targets(clear_pass(0.3, 0, 0, 0.90)).productivity, V::Met);
  EXPECT_EQ(judge_targets(clear_pass(0.3, 0, 0, 0.899)).productivity, V::Missed);
  TargetFacts contact = clear_pass(-0.02, 0, 0, 0.2);
  contact.true_contact = true;
  contact.outcome = RunOutcome::PredictedInTime;
  EXPECT_EQ(judge_targets(contact).productivity, V::NotApplicable);
  TargetFacts open_only = clear_pass(0.3, 0, 0, 0.5);
  open_only.closed_loop.reset();  // the open loop's robot always runs its plan: nothing to judge
  EXPECT_EQ(judge_targets(open_only).productivity, V::NotApplicable);
}

TEST(RunTargets, ContactsMissedOpenLoopAndWhileMovingClosedLoop) {
  TargetFacts f = clear_pass(-0.05, 0, 0, 0.4);
  f.true_contact = true;
  for (const auto& [outcome, verdict] : {std::pair{RunOutcome::PredictedInTime, V::Met}, std::pair{RunOutcome::StoppedBlind, V::Met},
                                         std::pair{RunOutcome::Missed, V::Missed}}) {
    f.outcome = outcome;
    EXPECT_EQ(judge_targets(f).no_missed_contact, verdict) << to_string(outcome);
  }
  EXPECT_EQ(judge_targets(clear_pass(0.3, 0, 0, 1.0)).no_missed_contact, V::NotApplicable);  // no contact to miss
  EXPECT_EQ(judge_targets(f).no_contact_while_moving, V::Met);
  f.closed_loop->contacts_moving = 1;
  EXPECT_EQ(judge_targets(f).no_contact_while_moving, V::Missed);
  f.closed_loop.reset();
  EXPECT_EQ(judge_targets(f).no_contact_while_moving, V::NotApplicable);
}

// The report carries every target per run: runs.csv's columns and report.md's section.
TEST(RunTargets, TheReportJudgesEveryRun) {
  test::TempDir dir;
  RunMetrics near_stop;
  near_stop.name = "a near pass stopped";
  near_stop.min_distance_m = 0.13;
  near_stop.robot_margin_m = 0.05;
  near_stop.stop_frames = 2;
  near_stop.outcome = RunOutcome::FalseAlarm;
  near_stop.truth.closest_link = 5;
  near_stop.truth.closest_part = BodyPart::RHand;
  near_stop.closed_loop = RobotLoopMetrics{.closed_loop = true, .productivity = 0.97, .stop_frames = 0, .first_stop_s = std::nullopt, .min_distance_m = 0.125};
  RunMetrics touched;
  touched.name = "a touch";
  touched.true_contact = true;
  touched.min_distance_m = -0.04;
  touched.robot_margin_m = 0.05;
  touched.outcome = RunOutcome::Missed;
  const std::string md = write_report(dir.path(), "t", {near_stop, touched}, {});
  const std::string csv = test::read_file(dir / "runs.csv");
  const std::string header = csv.substr(0, csv.find('\n'));
  EXPECT_NE(header.find(",target_no_contact_while_moving,target_no_missed_contact,target_no_stop_when_clear,target_productivity"),
            std::string::npos)
      << header;
  // margin, nearest part and 1-based link, its speed, closed-loop closest, then the four targets.
  EXPECT_NE(csv.find(",0.05,r_hand,6,0,0.125000,met,,missed,met\n"), std::string::npos) << csv;
  EXPECT_NE(csv.find(",0.05,torso,1,0,,,missed,,\n"), std::string::npos) << csv;
  EXPECT_NE(md.find("| no stop for a predicted collision, either loop | closest approach (plan, no margin) ≥ margin + 5 cm | 1 | 0 | 1 |"),
            std::string::npos)
      << md;
  EXPECT_NE(md.find("| 0 missed contacts, open loop | runs whose plan touches the person | 1 | 0 | 1 |"), std::string::npos) << md;
  EXPECT_NE(md.find("| a near pass stopped | 0.130 | 0.080 | r_hand, link 6, 0.00 m/s | 2 / 0 | none | 0 | 0.970 | met | - | missed | met |"),
            std::string::npos)
      << md;
}

}  // namespace
}  // namespace sweepwatch
