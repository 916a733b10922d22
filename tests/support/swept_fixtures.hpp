#pragma once
// Robots and scenarios swept once for tests that share them (a sweep takes seconds).

#include <filesystem>

#include <gtest/gtest.h>

#include "sweepwatch/robot/joint_trajectory.hpp"
#include "sweepwatch/robot/robot_model.hpp"
#include "sweepwatch/robot/robot_sweep.hpp"
#include "sweepwatch/scenario/replay.hpp"
#include "sweepwatch/scenario/scenario.hpp"
#include "sweepwatch/sweep/swept_volume.hpp"
#include "test_support.hpp"

namespace sweepwatch::test {

/// A scenario and the sweep of its robot's schedule.
struct SweptScenario {
  explicit SweptScenario(const std::filesystem::path& file) : scenario(load_scenario(file)), robot(sweep_schedule(scenario)) {}
  Scenario scenario;
  SweptVolume robot;
};

/// The real UR5 log's Movement_No1 as one task, swept at grid h (merge gap 0.1 s).
struct SweptMovement1 {
  explicit SweptMovement1(double h) : robot(h, 0.1) {
    task.trajectory = read_joint_trajectory_csv(data_file("robot/ur5_recorded/Movement_No1/log_q_actual.csv"));
    EXPECT_EQ(sweep_robot_task(RobotCapsules(ur5()), task, {}, robot), SweepStatus::Ok);
  }
  RobotTask task;
  SweptVolume robot;
};

}  // namespace sweepwatch::test
