#pragma once
// The live viewer of one scenario while it replays (`run --viewer`, `demo --viewer`), or of a
// live cell while `watch` guards it (the cell as a scenario: cell_as_scenario).

#include <memory>

#include "sweepwatch/viewer/live_feed.hpp"
#include "sweepwatch/viewer/viewer_server.hpp"
#include "viewer_options.hpp"

namespace sweepwatch::app {

/// A scenario's feed (published after every event) and its server.
class LiveView {
 public:
  /// The feed is made first (it coarsens the robot's sweep, sizes its buffers): a server being
  /// replaced is down only while the new one binds. Prints the viewer's address.
  LiveView(std::unique_ptr<viewer::LiveFeed> feed, const ViewerArgs& args);
  /// Person `person`'s event (0 with one person: LiveFeed::publish_person).
  void publish(std::size_t person, const MonitorEvent& e, const Monitor& m, const SkeletonFrame* input) {
    feed_->publish_person(person, e, m, input);
  }
  /// The cell's verdict after a cycle (several people; nothing with one: LiveFeed::publish_cell).
  void publish_cell(const CellEvent& c, const PeopleMonitor& people) { feed_->publish_cell(c, viewer::expected_people(people)); }
  [[nodiscard]] int port() const { return server_.port(); }
  /// Keeps serving after the run: `seconds` < 0 until SIGINT / SIGTERM.
  void hold(double seconds) const;
  /// Hands over what the last publish() could not (LiveFeed::flush): what a page shows is the
  /// last verdict.
  void flush() { feed_->flush(); }

 private:
  std::unique_ptr<viewer::LiveFeed> feed_;
  viewer::ViewerServer server_;
};

}  // namespace sweepwatch::app
