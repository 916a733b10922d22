// The viewer's hand-over on the monitor's thread allocates nothing in steady state either: the
// monitor's loop stays allocation-free with a browser watching.

#include <gtest/gtest.h>

#include "counting_new.hpp"
#include "sweepwatch/scenario/replay.hpp"
#include "sweepwatch/viewer/live_feed.hpp"

namespace sweepwatch::viewer {
namespace {

TEST(HotPath, LiveFeedPublishAllocatesNothingInSteadyState) {
  const Scenario s = load_scenario(std::filesystem::path(SWEEPWATCH_SOURCE_DIR) / "scenarios" / "task1-mixing-across-collision.yaml");
  const SweptVolume robot = sweep_schedule(s);
  LiveFeedOptions o;
  o.idle_after_s = 1e9;  // one look keeps it watched for the whole test
  o.snapshot_period_s = 0.0;  // a capture every event: the most work the feed does on this thread
  LiveFeed feed(s, robot, o);
  Monitor monitor(s.monitor, robot);
  FrameSnapshot snapshot;
  feed.latest(0, snapshot);
  const std::size_t half = s.camera.frames.size() / 2;
  std::size_t published_collisions = 0;
  std::size_t allocations = 0;
  for (std::size_t i = 0; i < s.camera.frames.size(); ++i) {
    const SkeletonFrame& f = s.camera.frames[i];
    const MonitorEvent& e = monitor.process(f);
    const std::size_t before = test::allocation_count();
    feed.publish(e, monitor, &f);
    if (i >= half) allocations += test::allocation_count() - before;  // the first half warms up
    published_collisions += e.reason == VerdictReason::CollisionPredicted ? 1 : 0;
  }
  EXPECT_EQ(allocations, 0U);
  EXPECT_GT(published_collisions, 0U);  // the run meets the robot: collision frames were captured too
  EXPECT_EQ(feed.stats().published, s.camera.frames.size());
}

// Several people: every person's event and the cell's verdict handed over, a snapshot of both
// people captured every cycle, without an allocation once warmed up.
TEST(HotPath, LiveFeedPublishOfSeveralPeopleAllocatesNothingInSteadyState) {
  const Scenario s = load_scenario(std::filesystem::path(SWEEPWATCH_SOURCE_DIR) / "scenarios" / "people" / "two-walkers-pass-ur5.yaml");
  const SweptVolume robot = sweep_schedule(s);
  LiveFeedOptions o;
  o.idle_after_s = 1e9;
  o.snapshot_period_s = 0.0;
  LiveFeed feed(s, robot, o);
  FrameSnapshot snapshot;
  feed.latest(0, snapshot);
  const double half = 0.5 * (s.t_begin + s.t_end);
  std::size_t allocations = 0, cells = 0, two_people = 0;
  // Only the feed's calls are counted (the replay around them is not the monitor's thread's loop).
  const auto counted = [&](double t, const auto& call) {
    const std::size_t before = test::allocation_count();
    call();
    if (t >= half) allocations += test::allocation_count() - before;  // the first half warms up
  };
  ReplayOptions r;
  r.on_person_event = [&](std::size_t p, const MonitorEvent& e, const Monitor& m, const SkeletonFrame* input) {
    counted(e.time, [&] { feed.publish_person(p, e, m, input); });
  };
  r.on_cell_event = [&](const CellEvent& c, const PeopleMonitor& people) {
    const PeopleSet expected = expected_people(people);
    counted(c.time, [&] { feed.publish_cell(c, expected); });
    ++cells;
    two_people += expected.count() == 2 ? 1 : 0;
  };
  replay(s, robot, r);
  EXPECT_EQ(allocations, 0U);
  EXPECT_GT(two_people, cells / 2);  // both people were captured
  EXPECT_EQ(feed.stats().published, cells);
}

}  // namespace
}  // namespace sweepwatch::viewer
