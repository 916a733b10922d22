// The several-people layer (issue 13) per camera frame allocates nothing in steady state: two and
// four people through PeopleMonitor, with an unassociable skeleton and (at four, max 4) a fifth
// person overflowing among them.

#include <gtest/gtest.h>

#include <array>
#include <vector>

#include "sweepwatch/monitor/people_monitor.hpp"
#include "sweepwatch/robot/robot_state.hpp"
#include "sweepwatch/robot/robot_sweep.hpp"
#include "counting_new.hpp"
#include "swept_fixtures.hpp"
#include "test_support.hpp"

namespace sweepwatch {
namespace {

TEST(HotPath, PeopleMonitorAllocatesNothingPerFrameInSteadyState) {
  const test::SweptMovement1 swept(0.01);
  ASSERT_FALSE(::testing::Test::HasFailure());
  const RobotTask& task = swept.task;
  const SweptVolume& robot = swept.robot;
  const Recording& walk = test::cmu_walk();
  const RobotModel model = ur5();
  const TaskSchedule schedule{task};
  for (const std::size_t people : {std::size_t{2}, std::size_t{4}}) {
    MonitorSettings settings;
    settings.prediction.mode = PredictionMode::ConstantVelocity;
    settings.stale_timeout_s = 0.3;
    PeopleSettings ps;
    ps.max_people = people;
    PeopleMonitor monitor(ps, settings, robot, &model);
    double t = task.trajectory.start();
    std::size_t k = 0;
    std::vector<SkeletonFrame> batch;
    batch.reserve(kMaxSkeletonsPerFrame);
    std::size_t collisions = 0;
    auto run = [&](std::size_t cycles) {
      for (const std::size_t end = k + cycles; k < end; ++k) {
        const std::size_t period = 2 * (walk.frames.size() / 4) - 2;
        const std::size_t i = k % period;
        t += 0.1;
        batch.clear();
        // Person p walks the clip 1.2 m beside person p-1; at four, a fifth every 9th frame overflows.
        const std::size_t in_frame = people + (people == 4 && k % 9 == 0 ? 1 : 0);
        for (std::size_t p = 0; p < in_frame; ++p) {
          SkeletonFrame f = walk.frames[4 * (i < period / 2 + 1 ? i : period - i)];
          f.transform(Eigen::Isometry3d(Eigen::Translation3d(0.3, -0.5 + 1.2 * static_cast<double>(p), 0.0)));
          f.timestamp = t;
          f.person_id = static_cast<std::uint32_t>(in_frame - p);
          batch.push_back(f);
        }
        if (k % 7 == 0) {  // a skeleton without a neck: counted, not associated
          SkeletonFrame f = batch.front();
          f.clear(Joint::Neck);
          batch.push_back(f);
        }
        monitor.observe_robot(planned_robot_state(schedule, t));
        const CellEvent& c = monitor.process(batch);
        collisions += c.reason == VerdictReason::CollisionPredicted ? 1 : 0;
        if (k % 13 == 0) (void)monitor.tick(t + 0.01);
      }
    };
    run(160);
    const std::size_t before = test::allocation_count();
    run(160);
    EXPECT_EQ(test::allocation_count() - before, 0U) << people << " people";
    EXPECT_GT(collisions, 0U) << people << " people";  // the path ran through the check, not around it
    EXPECT_GT(monitor.last_event().unassociable, 0U);
    if (people == 4) {
      EXPECT_GT(monitor.last_event().overflow, 0U);
    }
  }
}

}  // namespace
}  // namespace sweepwatch
