// `watch` with its viewer: per message, the live monitor (CellWatch) and the viewer's hand-over
// (LiveFeed::publish, the call watch makes after every published verdict) allocate nothing in
// steady state, with a browser watching.

#include <gtest/gtest.h>

#include "counting_new.hpp"
#include "played_messages.hpp"
#include "sweepwatch/live/cell.hpp"
#include "sweepwatch/live/cell_watch.hpp"
#include "sweepwatch/viewer/live_feed.hpp"

namespace sweepwatch {
namespace {

TEST(HotPath, CellWatchFeedingItsViewerAllocatesNothingPerMessageInSteadyState) {
  const test::BundledCell bundled;
  const Cell& cell = bundled.cell;
  const Scenario& played = bundled.played;
  CellWatch watch(cell, bundled.robot);
  viewer::LiveFeedOptions o;
  o.idle_after_s = 1e9;       // one look keeps it watched for the whole test
  o.snapshot_period_s = 0.0;  // a capture every verdict: the most the feed does on watch's thread
  viewer::LiveFeed feed(cell_as_scenario(cell), bundled.robot, o);
  viewer::FrameSnapshot looked;
  (void)feed.latest(0, looked);
  // As watch publishes: every frame's verdict with the frame, every heartbeat's without.
  const auto publish = [&](const MonitorEvent& e) { feed.publish(e, watch.monitor(), e.has_frame ? &watch.last_frame() : nullptr); };
  const test::PlayedMessages messages = test::played_messages(played, 1766570000.0);
  std::size_t collisions = 0;
  const auto run = [&](std::size_t from, std::size_t to) {
    for (std::size_t i = from; i < to; ++i) {
      const double arrival = messages.frames[i].frame.timestamp + 0.001;
      (void)watch.on_message(messages.states[i], arrival);
      if (const MonitorEvent* e = watch.on_message(messages.frames[i], arrival)) {
        publish(*e);
        collisions += e->reason == VerdictReason::CollisionPredicted ? 1 : 0;
      }
      if (i % 5 == 0) publish(watch.heartbeat(arrival + 0.01));
    }
  };
  const std::size_t frames = played.camera.frames.size();
  run(0, frames / 2);  // warm-up
  const std::size_t before = test::allocation_count();
  run(frames / 2, frames);
  EXPECT_EQ(test::allocation_count() - before, 0U);
  EXPECT_GT(collisions, 0U);  // the person is hit: collision verdicts were captured too
  EXPECT_EQ(watch.counts().frames, frames);
  EXPECT_EQ(feed.stats().published + feed.stats().skipped, frames + (frames + 4) / 5);  // every verdict handed over
}

}  // namespace
}  // namespace sweepwatch
