// Several people (issue 13): association across a pass, a contact by the second person alone,
// one person hidden from every camera, overflow and unassociable skeletons. The oracles are the
// simulator's identities (each frame's track id names its scenario person), the brute-force
// ground truth of one person alone, and the timeline of what was hidden.

#include <algorithm>
#include <cmath>
#include <map>
#include <memory>
#include <set>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "sweepwatch/monitor/people_monitor.hpp"
#include "sweepwatch/scenario/replay.hpp"
#include "sweepwatch/scenario/scenario.hpp"
#include "sweepwatch/sim/ground_truth.hpp"

#include "swept_fixtures.hpp"
#include "test_support.hpp"

namespace sweepwatch {
namespace {

std::filesystem::path bundled_pass() {
  return std::filesystem::path(SWEEPWATCH_SOURCE_DIR) / "scenarios/people/two-walkers-pass-ur5.yaml";
}

// Which scenario person a track id of camera 0 is (the simulator's identities).
std::size_t scenario_person(std::uint32_t track, std::size_t people) {
  for (std::size_t p = 0; p < people; ++p)
    if (simulated_track_id(p, people, 0) == track) return p;
  ADD_FAILURE() << "unknown track " << track;
  return people;
}

// The smallest neck-to-neck distance of persons 0 and 1 at equal times (clean motion).
double closest_necks(const Scenario& s) {
  double best = std::numeric_limits<double>::infinity();
  for (const SkeletonFrame& a : s.person_motion(0).frames)
    for (const SkeletonFrame& b : s.person_motion(1).frames)
      if (std::abs(a.timestamp - b.timestamp) < 1e-6) best = std::min(best, (a[Joint::Neck].position - b[Joint::Neck].position).norm());
  return best;
}

// Replays `s` and returns, per scenario person, the set of person monitors (indices) its frames
// were given to, found through the cell's associations of each camera frame.
std::map<std::size_t, std::set<std::int32_t>> association_of(const Scenario& s, const SweptVolume& robot, std::vector<CellEvent>* cells) {
  std::map<std::size_t, std::set<std::int32_t>> out;
  // Every camera frame's batch in the replay's order: the deliveries grouped by camera and time.
  std::vector<std::vector<std::uint32_t>> batches;
  for (std::size_t d = 0; d < s.camera_deliveries.size();) {
    std::vector<std::uint32_t> tracks;
    std::size_t n = d;
    while (n < s.camera_deliveries.size() && s.camera_deliveries[n].frame.camera_id == s.camera_deliveries[d].frame.camera_id &&
           s.camera_deliveries[n].frame.timestamp == s.camera_deliveries[d].frame.timestamp &&
           s.camera_deliveries[n].arrival_s == s.camera_deliveries[d].arrival_s)
      tracks.push_back(s.camera_deliveries[n++].frame.person_id);
    batches.push_back(tracks);
    d = n;
  }
  std::size_t batch = 0;
  ReplayOptions o;
  o.on_cell_event = [&](const CellEvent& c, const PeopleMonitor& people) {
    if (cells != nullptr) cells->push_back(c);
    if (!c.has_frame) return;
    const std::span<const Association> a = people.associations();
    EXPECT_EQ(a.size(), batches[batch].size());
    for (std::size_t i = 0; i < a.size() && i < batches[batch].size(); ++i)
      out[scenario_person(batches[batch][i], s.person_count())].insert(a[i].person);
    ++batch;
  };
  (void)replay(s, robot, o);
  EXPECT_EQ(batch, batches.size());
  return out;
}

class PeoplePass : public ::testing::Test {
 protected:
  static void SetUpTestSuite() { swept_ = std::make_unique<test::SweptScenario>(bundled_pass()); }
  static void TearDownTestSuite() { swept_.reset(); }
  static inline std::unique_ptr<test::SweptScenario> swept_;
};

TEST_F(PeoplePass, TwoPeopleAreKeptApartWhenTheyPassEachOther) {
  const Scenario& base = swept_->scenario;
  ASSERT_EQ(base.person_count(), 2U);
  ASSERT_LT(closest_necks(base), 0.6);  // they do pass each other closely
  // Clean frames, and a noisy tracker (no occlusion: people do not hide one another here).
  Scenario noisy = base;
  TrackerModel tracker;
  tracker.camera_position = {1.35, -3.5, 1.8};
  tracker.look_at = {1.35, 0.0, 1.0};
  tracker.occlusion = false;
  tracker.rate_hz = base.camera_rate_hz;
  noisy.tracker = tracker;
  place_human(noisy, Eigen::Isometry3d::Identity());
  for (const Scenario* s : {&base, static_cast<const Scenario*>(&noisy)}) {
    std::vector<CellEvent> cells;
    const auto taken = association_of(*s, swept_->robot, &cells);
    ASSERT_EQ(taken.size(), 2U);
    // Each person's frames went to one monitor throughout, and not the other person's.
    ASSERT_EQ(taken.at(0).size(), 1U) << (s == &base ? "clean" : "noisy");
    ASSERT_EQ(taken.at(1).size(), 1U) << (s == &base ? "clean" : "noisy");
    EXPECT_NE(*taken.at(0).begin(), *taken.at(1).begin());
    EXPECT_NE(*taken.at(0).begin(), Association::kNone);
    EXPECT_NE(*taken.at(1).begin(), Association::kNone);
    EXPECT_EQ(cells.back().people, 2U);
    EXPECT_EQ(cells.back().overflow, 0U);
  }
}

TEST_F(PeoplePass, OnePersonHiddenFromEveryCameraBeyondTheStaleTimeoutGivesNoClear) {
  const Scenario& base = swept_->scenario;
  const double hide_from = 0.8;
  const double hide_to = 1.6;
  const std::uint32_t hidden_track = simulated_track_id(1, 2, 0);
  Scenario hidden = base;
  std::erase_if(hidden.camera_deliveries, [&](const CameraDelivery& d) {
    return d.frame.person_id == hidden_track && d.frame.timestamp >= hide_from && d.frame.timestamp < hide_to;
  });
  ASSERT_LT(hidden.camera_deliveries.size(), base.camera_deliveries.size());
  const double stale = base.monitor.stale_timeout_s;
  const auto in_blind_span = [&](const CellEvent& c) { return c.time > hide_from + stale && c.time < hide_to; };
  std::vector<CellEvent> seen_all;
  const auto all = association_of(base, swept_->robot, &seen_all);
  // Seeing both, the cell says clear in that span (so the hidden run's verdicts are the hiding's).
  EXPECT_TRUE(std::any_of(seen_all.begin(), seen_all.end(), [&](const CellEvent& c) { return in_blind_span(c) && c.verdict == Verdict::Clear; }));
  std::vector<CellEvent> cells;
  const auto taken = association_of(hidden, swept_->robot, &cells);
  ASSERT_EQ(taken.at(1).size(), 1U);
  const std::int32_t hidden_monitor = *taken.at(1).begin();
  std::size_t blind = 0;
  for (const CellEvent& c : cells) {
    if (!in_blind_span(c)) continue;
    ++blind;
    EXPECT_EQ(c.verdict, Verdict::Stop) << c.time;
    EXPECT_EQ(c.speed_scale, 0.0) << c.time;
    EXPECT_EQ(c.reason, VerdictReason::NoData) << c.time;
    EXPECT_EQ(c.person, hidden_monitor) << c.time;
    EXPECT_EQ(c.people, 2U) << c.time;
  }
  EXPECT_GT(blind, 15U);  // the other person's frames kept coming: about 27 Hz × 0.69 s
}

TEST(PeopleContact, AContactByTheSecondPersonAloneIsFoundAtItsOwnTruthsTime) {
  const test::TempDir dir;
  test::write_file(dir / "s.yaml",
                   "sweepwatch_scenario: 1\n"
                   "humans:\n"
                   "  - id: passer-by\n"
                   "    source: " + test::data_file("mocap/cmu/07_01.bvh").string() + "\n"
                   "    placement: {xyz: [2.5, 0.0, 0.0]}\n"
                   "  - id: toucher\n"
                   "    source: " + test::data_file("mocap/bvh11/scaled_131_01.bvh").string() + "\n"
                   "    placement: {xyz: [-0.2, 1.3, 0.0]}\n"
                   "tracking:\n"
                   "  camera_rate: 27\n"
                   "robot:\n"
                   "  model: ur5\n"
                   "  base: {xyz: [0.0, 0.0, 0.8]}\n"
                   "  margin: 0.05\n"
                   "  tasks:\n"
                   "    - hold: [2.181644, -2.135257, -1.745248, 0.275869, -6.021429, -0.000178]\n"
                   "      duration: 9.0\n"
                   "monitor:\n"
                   "  prediction: constant-velocity\n"
                   "  prediction_shift: 0.5\n"
                   "  leave_distance: 2.0\n");  // the passer-by, gone beyond 2 m, leaves the cell
  const Scenario s = load_scenario(dir / "s.yaml");
  ASSERT_EQ(s.person_count(), 2U);
  // The brute force over each person alone: only the second touches.
  const GroundTruth first = whole_body_ground_truth(s.person_hierarchy(0), s.robot, s.schedule, s.t_begin, s.t_end, 0.002, {},
                                                    &s.person_motion(0));
  const GroundTruth second = whole_body_ground_truth(s.person_hierarchy(1), s.robot, s.schedule, s.t_begin, s.t_end, 0.002, {},
                                                     &s.person_motion(1));
  ASSERT_FALSE(first.collides());
  ASSERT_TRUE(second.collides());
  const double contact = second.first_contact();
  // Both truths as one: the contact is the second person's.
  const GroundTruth both = combined_ground_truth(std::vector<GroundTruth>{first, second});
  ASSERT_TRUE(both.collides());
  EXPECT_EQ(both.contacts.front().person, 1U);
  EXPECT_DOUBLE_EQ(both.first_contact(), contact);
  std::vector<CellEvent> cells;
  const SweptVolume robot = sweep_schedule(s);
  const auto taken = association_of(s, robot, &cells);
  ASSERT_EQ(taken.at(1).size(), 1U);
  const std::int32_t toucher = *taken.at(1).begin();
  const auto first_stop = std::find_if(cells.begin(), cells.end(), [](const CellEvent& c) {
    return c.verdict == Verdict::Stop && c.reason == VerdictReason::CollisionPredicted;
  });
  ASSERT_NE(first_stop, cells.end());
  EXPECT_LE(first_stop->time, contact);
  EXPECT_EQ(first_stop->person, toucher);
  // The stop is in force when the second person touches.
  const auto at_contact = std::find_if(cells.rbegin(), cells.rend(), [&](const CellEvent& c) { return c.time <= contact; });
  ASSERT_NE(at_contact, cells.rend());
  EXPECT_EQ(at_contact->verdict, Verdict::Stop);
  // No predicted contact is ever the passer-by's.
  for (const CellEvent& c : cells) {
    if (c.reason == VerdictReason::CollisionPredicted) {
      EXPECT_EQ(c.person, toucher) << c.time;
    }
  }
}

// Unit level: the cmu walk, people 1.5 m apart, an empty robot sweep (nothing to collide with).
class PeopleUnit : public ::testing::Test {
 protected:
  std::vector<SkeletonFrame> batch(std::size_t frame, std::size_t people, double t) const {
    std::vector<SkeletonFrame> out;
    for (std::size_t p = 0; p < people; ++p) {
      SkeletonFrame f = test::cmu_walk().frames[frame];
      f.transform(Eigen::Isometry3d(Eigen::Translation3d(1.5 * static_cast<double>(p), 0.0, 0.0)));
      f.timestamp = t;
      out.push_back(f);
    }
    return out;
  }
  SweptVolume robot_{0.01};
};

TEST_F(PeopleUnit, SkeletonsBeyondTheMaximumAreCountedAndStopTheCell) {
  MonitorSettings ms;
  PeopleSettings ps;
  ps.max_people = 2;
  PeopleMonitor m(ps, ms, robot_);
  double t = 0.0;
  std::size_t overflowing = 0;
  for (std::size_t k = 0; k < 60; ++k, t += 0.037) {
    const bool three = k >= 20 && k < 40;
    const CellEvent& c = m.process(batch(2 * k, three ? 3 : 2, t));
    if (three) {
      ++overflowing;
      EXPECT_EQ(c.verdict, Verdict::Stop) << k;
      EXPECT_EQ(c.reason, VerdictReason::TooManyPeople) << k;
      EXPECT_EQ(c.overflow, overflowing) << k;
      EXPECT_TRUE(m.associations()[2].overflow);
    }
    if (k == 19 || k == 59) {
      EXPECT_EQ(c.verdict, Verdict::Clear) << k;  // two people, nothing near: clear
    }
  }
  EXPECT_EQ(m.last_event().overflow, 20U);
  EXPECT_EQ(m.last_event().people, 2U);
}

TEST_F(PeopleUnit, ASkeletonWithoutNeckOrHipsIsCountedNeverGivenToAPerson) {
  MonitorSettings ms;
  PeopleSettings ps;
  ps.max_people = 2;
  PeopleMonitor m(ps, ms, robot_);
  std::vector<SkeletonFrame> b = batch(0, 1, 0.0);
  b.front().clear(Joint::Neck);
  const CellEvent& c = m.process(b);
  EXPECT_EQ(c.unassociable, 1U);
  EXPECT_TRUE(m.associations()[0].unassociable);
  EXPECT_EQ(m.associations()[0].person, Association::kNone);
  EXPECT_EQ(c.people, 0U);
  EXPECT_EQ(c.verdict, Verdict::Stop);  // nobody watched yet: no data
  EXPECT_EQ(c.reason, VerdictReason::NoData);
}

TEST_F(PeopleUnit, ASkeletonWithoutHipsNearNobodyStopsTheCellNearAPersonItDoesNot) {
  // Two people watched and clear; then a third body whose hips are hidden (unassociable) appears
  // 1.5 m beyond them: nobody watches it, so the cell stops (`no data`) while it is there and for
  // the stale timeout after. The same hipless skeleton at person 0's place is person 0's unusable
  // frame: no stop from it.
  MonitorSettings ms;
  PeopleSettings ps;
  ps.max_people = 3;
  PeopleMonitor m(ps, ms, robot_);
  double t = 0.0;
  std::size_t k = 0;
  for (; k < 20; ++k, t += 0.037) ASSERT_EQ(m.process(batch(2 * k, 2, t)).people, 2U) << k;
  EXPECT_EQ(m.last_event().verdict, Verdict::Clear);
  for (; k < 30; ++k, t += 0.037) {
    std::vector<SkeletonFrame> b = batch(2 * k, 3, t);
    b[2].clear(Joint::LHip);
    b[2].clear(Joint::RHip);
    const CellEvent& c = m.process(b);
    EXPECT_EQ(c.verdict, Verdict::Stop) << k;
    EXPECT_EQ(c.reason, VerdictReason::NoData) << k;
    EXPECT_EQ(c.people, 2U) << k;
  }
  double last_unwatched = t - 0.037;
  for (; k < 45; ++k, t += 0.037) {
    const CellEvent& c = m.process(batch(2 * k, 2, t));
    if (t - last_unwatched <= ms.stale_timeout_s) {
      EXPECT_EQ(c.verdict, Verdict::Stop) << k;
    } else {
      EXPECT_EQ(c.verdict, Verdict::Clear) << k;
    }
  }
  // Person 0's own frame without hips (the other person seen as usual): no stop from it.
  std::vector<SkeletonFrame> b = batch(2 * k, 2, t);
  b[0].clear(Joint::LHip);
  b[0].clear(Joint::RHip);
  const CellEvent& c = m.process(b);
  EXPECT_EQ(c.verdict, Verdict::Clear);
  EXPECT_EQ(c.unassociable, 11U);
}

TEST_F(PeopleUnit, ALateCamerasSkeletonGoesToItsOwnPersonNotToAHiddenOne) {
  // Person 0 walks; person 1 walks 0.5 m beside it and is hidden from every camera after 0.5 s. A
  // second camera delivers person 0's skeletons 148 ms late (captured before person 0's newest
  // sighting). Each must go to person 0, never to the hidden person 1, who must say `no data`.
  MonitorSettings ms;
  PeopleSettings ps;
  ps.max_people = 2;
  PeopleMonitor m(ps, ms, robot_);
  const auto body = [](std::size_t frame, double x, double t) {
    SkeletonFrame f = test::cmu_walk().frames[frame];
    f.transform(Eigen::Isometry3d(Eigen::Translation3d(x, 0.0, 0.0)));
    f.timestamp = t;
    return f;
  };
  double t = 0.0;
  std::size_t k = 0;
  // Both walk side by side 0.5 m apart at twice the walk's pace (nine of its 120 Hz frames a 37 ms
  // cycle, about 2.6 m/s: a late frame is then far from the newest sighting); then person 1 is hidden.
  for (; k < 14; ++k, t += 0.037) m.process(std::vector<SkeletonFrame>{body(9 * k, 0.0, t), body(9 * k, 0.5, t)});
  ASSERT_EQ(m.last_event().people, 2U);
  const double hidden_from = t;
  for (; k < 40; ++k, t += 0.037) {
    static_cast<void>(m.process(std::vector<SkeletonFrame>{body(9 * k, 0.0, t)}));  // camera 0, on time
    const std::size_t late = k - 4;                                                    // 4 cycles = 148 ms late
    static_cast<void>(m.process(std::vector<SkeletonFrame>{body(9 * late, 0.0, 0.037 * static_cast<double>(late))}));  // camera 1
    EXPECT_NE(m.associations()[0].person, 1) << "a late skeleton of person 0 given to the hidden person 1 at " << t;
    if (t - hidden_from > ms.stale_timeout_s + 1e-9) {
      EXPECT_EQ(m.last_event().verdict, Verdict::Stop) << t;
      EXPECT_EQ(m.last_event().reason, VerdictReason::NoData) << t;
    }
  }
}

TEST_F(PeopleUnit, APersonSeenLeavingBeyondTheLeaveDistanceIsReleasedAnotherStaysExpected) {
  MonitorSettings ms;
  PeopleSettings ps;
  ps.max_people = 2;
  ps.leave_distance_m = 2.0;
  PeopleMonitor m(ps, ms, robot_);  // no robot model: the base is the origin
  // Person at x ≈ 0.5 (inside 2 m) and at x ≈ 3.5 (beyond).
  auto far_batch = [&](std::size_t k, double t) {
    std::vector<SkeletonFrame> b = batch(k, 1, t);
    SkeletonFrame f = b.front();
    f.transform(Eigen::Isometry3d(Eigen::Translation3d(3.0, 0.0, 0.0)));
    b.push_back(f);
    return b;
  };
  double t = 0.0;
  for (std::size_t k = 0; k < 20; ++k, t += 0.037) (void)m.process(far_batch(k, t));
  EXPECT_EQ(m.last_event().people, 2U);
  // Both vanish: the far one leaves, the near one stays a blind spot (no data, never clear).
  for (int i = 0; i < 20; ++i, t += 0.037) {
    const CellEvent& c = m.tick(t);
    if (t > 0.037 * 19 + ms.stale_timeout_s + 0.01) {
      EXPECT_EQ(c.people, 1U) << t;
      EXPECT_EQ(c.verdict, Verdict::Stop) << t;
      EXPECT_EQ(c.reason, VerdictReason::NoData) << t;
    }
  }
}

TEST(PeopleSettingsRange, OutsideItsRangeIsRefused) {
  const SweptVolume robot(0.01);
  PeopleSettings ps;
  for (const std::size_t n : {std::size_t{0}, kMaxPeople + 1}) {
    ps.max_people = n;
    EXPECT_THROW(PeopleMonitor(ps, MonitorSettings{}, robot), std::invalid_argument) << n;
  }
  ps.max_people = 2;
  ps.anchor_sigma_m = 0.0;
  EXPECT_THROW(PeopleMonitor(ps, MonitorSettings{}, robot), std::invalid_argument);
}

}  // namespace
}  // namespace sweepwatch
