// Proves that the joint estimator allocates nothing per frame: update() with two cameras' frames,
// estimate() and predict() once per cycle, over the real walk, with every global operator new counted;
// for every motion model.

#include <gtest/gtest.h>

#include "sweepwatch/prediction/joint_estimator.hpp"
#include "sweepwatch/sim/tracker_simulator.hpp"
#include "counting_new.hpp"
#include "test_support.hpp"

namespace sweepwatch {
namespace {

TEST(HotPath, JointEstimatorAllocatesNothingPerFrame) {
  RobotModel ur = ur5();
  ur.T_world_base = Eigen::Translation3d(20.0, 20.0, 0.0) * Eigen::Isometry3d::Identity();
  TrackerModel a;
  TrackerModel b;
  b.camera_id = 1;
  b.seed = 2;
  b.start_offset_s = 0.018;
  b.latency_s = 0.03;
  b.camera_position = Eigen::Vector3d(-2.5, 1.0, 2.0);
  const std::vector<TrackerModel> cameras = {a, b};
  const std::vector<CameraDelivery> in = simulate_cameras(test::cmu_walk(), ur, {}, cameras);
  for (MotionModel model : {MotionModel::ConstantVelocity, MotionModel::ConstantAcceleration, MotionModel::InteractingMultipleModel}) {
    SCOPED_TRACE(to_string(model));
    EstimatorSettings s;
    s.model = model;
    s.cameras.assign(2, CameraNoise{});
    JointEstimator estimator(s);
    PoseEstimate now;
    PoseEstimate ahead;
    PredictionSettings p;
    std::size_t accepted = 0;
    const auto cycle = [&](const CameraDelivery& d) {
      const FrameUpdate u = estimator.update(d.frame);
      accepted += u.accepted;
      estimator.estimate(d.arrival_s, now);
      estimator.predict(d.arrival_s, p, ahead);
    };
    for (std::size_t i = 0; i < in.size() / 2; ++i) cycle(in[i]);  // warm-up
    const std::size_t before = test::allocation_count();
    for (std::size_t i = in.size() / 2; i < in.size(); ++i) cycle(in[i]);
    EXPECT_EQ(test::allocation_count() - before, 0U);
    EXPECT_GT(accepted, in.size());  // the path really ran: measurements were fused
  }
}

}  // namespace
}  // namespace sweepwatch
