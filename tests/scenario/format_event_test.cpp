#include <limits>

#include <gtest/gtest.h>

#include "sweepwatch/human/body_part.hpp"
#include "sweepwatch/scenario/replay.hpp"

namespace sweepwatch {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

TEST(FormatEvent, TickWithoutData) {
  MonitorEvent e;  // a tick: no frame, stop for no data, no frame accepted yet (age infinite)
  e.sequence = 7;
  e.time = 1.5;
  EXPECT_EQ(format_event(e),
            R"({"seq":7,"t":1.5,"kind":"tick","camera":0,"verdict":"stop","speed_scale":0.0,"reason":"no data","accepted":false,)"
            R"("since_accepted":null,"collision":null})");
}

TEST(FormatEvent, AcceptedFrameWithAPredictedCollision) {
  MonitorEvent e;
  e.sequence = 3;
  e.time = 2.25;
  e.has_frame = true;
  e.camera_id = 1;
  e.verdict = Verdict::Stop;
  e.reason = VerdictReason::CollisionPredicted;
  e.frame_accepted = true;
  e.since_accepted_s = 0.0;
  e.repaired.observe(Joint::RElbow, Eigen::Vector3d(0.1, 0.2, 1.1));
  JointState& wrist = e.repaired[Joint::RWrist];
  wrist.status = JointStatus::Repaired;
  wrist.mapped_to = Joint::RElbow;
  e.window_begin_s = 2.25;
  e.window_end_s = 2.75;
  e.collision.collision = true;
  e.collision.time = 2.5;
  e.time_to_contact_s = 0.25;
  e.collision.location = Eigen::Vector3d(0.5, kNaN, 1.0);
  e.collision.human_label = human_label(1, 4, BodyPart::RForearm);
  e.collision.robot_label = 5;
  e.collision.colliding_voxels = 12;  // not written: no event carries the count (MonitorEvent::collision)
  e.speed_scale = 0.0;
  e.demand = ReactionDemand{0.0, 0.625, -0.75, 1.0};
  e.human_speed_mps = 1.25;
  e.robot_speed_mps = 0.5;
  e.separation_m = kNaN;  // no robot state: written null
  EXPECT_EQ(format_event(e),
            R"({"seq":3,"t":2.25,"kind":"frame","camera":1,"verdict":"stop","speed_scale":0.0,"reason":"collision predicted",)"
            R"("accepted":true,"since_accepted":0.0,"repaired":["r_wrist->r_elbow"],"window":[2.25,2.75],)"
            R"("collision":{"t":2.5,"time_to_contact":0.25,"location":[0.5,null,1.0],"body_part":"r_forearm","curve":1,)"
            R"("segment":4,"link":6},"reaction":{"demand":0.0,"stopping_time":0.625,"scale_by_time":-0.75,)"
            R"("scale_by_separation":1.0,"human_speed":1.25,"robot_speed":0.5,"separation":null}})");
}

TEST(FormatEvent, RejectedFrameNamesItsReasonAndHasNoWindow) {
  MonitorEvent e;
  e.sequence = 9;
  e.time = 3.0;
  e.has_frame = true;
  e.verdict = Verdict::Slow;
  e.speed_scale = 0.375;
  e.reason = VerdictReason::HeldAfterRejection;
  e.since_accepted_s = 0.037;
  e.clean.filter.status = FilterStatus::SegmentOutOfTolerance;
  e.clean.filter.segment = Segment::RForearm;
  e.clean.filter.measured_m = 0.612;
  e.clean.filter.nominal_m = 0.25;
  e.clean.filter.tolerance_m = 0.15;
  e.collision.collision = true;  // left from an earlier frame: written only with a predicted collision
  EXPECT_EQ(format_event(e),
            R"({"seq":9,"t":3.0,"kind":"frame","camera":0,"verdict":"slow","speed_scale":0.375,"reason":"frame rejected, previous verdict held",)"
            R"("accepted":false,"since_accepted":0.037,"rejection":"r_forearm 0.612 m, nominal 0.250 ± 0.150 m","collision":null})");
}

TEST(FormatEvent, AnEstimatedFrameCarriesTheEstimatorsCountsAndMargins) {
  MonitorEvent e;
  e.sequence = 4;
  e.time = 0.5;
  e.has_frame = true;
  e.camera_id = 1;
  e.verdict = Verdict::Clear;
  e.speed_scale = 1.0;
  e.reason = VerdictReason::NoCollision;
  e.frame_accepted = true;
  e.since_accepted_s = 0.0;
  e.window_begin_s = 0.5;
  e.window_end_s = 1.0;
  e.estimated = true;
  e.estimator_update = FrameUpdate{EstimatorStatus::Ok, 15, 1, 2, 0};
  e.uncertainty = PartMargins{0.25, 0.5, 0.125, 0.0, 0.0625, 0.0, 0.375, 1.0, 0.75, 0.0};
  EXPECT_EQ(format_event(e),
            R"({"seq":4,"t":0.5,"kind":"frame","camera":1,"verdict":"clear","speed_scale":1.0,"reason":"no collision predicted",)"
            R"("accepted":true,"since_accepted":0.0,"estimator":{"status":"ok","accepted":15,"started":1,"gated":2,"rejected":0},)"
            R"("uncertainty":{"r_arm":0.25,"l_arm":0.5,"r_hand":0.125,"l_hand":0.0,"r_leg":0.0625,"l_leg":0.0,"r_foot":0.375,"l_foot":1.0,"torso":0.75,)"
            R"("head":0.0},"repaired":[],)"
            R"("window":[0.5,1.0],"collision":null})");
  // A frame that reached the estimator but was not accepted after it: its counts, no margins.
  e.frame_accepted = false;
  e.reason = VerdictReason::HeldAfterRejection;
  e.estimator_update = FrameUpdate{EstimatorStatus::UnknownCamera, 0, 0, 0, 0};
  EXPECT_NE(format_event(e).find(R"("estimator":{"status":"unknown camera","accepted":0,"started":0,"gated":0,"rejected":0},"collision":null)"),
            std::string::npos)
      << format_event(e);
}

}  // namespace
}  // namespace sweepwatch
