#include "sweepwatch/viewer/live_feed.hpp"

#include <algorithm>

namespace sweepwatch::viewer {

LiveFeed::LiveFeed(const Scenario& scenario, const SweptVolume& robot_sweep, const LiveFeedOptions& options)
    : options_(options),
      scene_(make_scene_info(scenario, robot_sweep, options.limits)),
      builder_(scenario, robot_sweep, options.limits),
      workspace_(scenario.monitor.grid_spacing_m, options.limits) {
  options_.history_capacity = std::max<std::size_t>(options_.history_capacity, 1);
  builder_.reserve(staging_);
  builder_.reserve(shared_);
  pending_.reserve(options_.history_capacity);
  ring_.resize(options_.history_capacity);
}

bool LiveFeed::someone_watching() const noexcept {
  const Clock::rep last = last_read_.load(std::memory_order_relaxed);
  if (last == 0) return false;
  const auto idle = Clock::now() - Clock::time_point(Clock::duration(last));
  return idle < std::chrono::duration<double>(options_.idle_after_s);
}

void LiveFeed::count_frame(const MonitorEvent& event) noexcept {
  if (event.has_frame) {
    ++frames_;
    if (!event.frame_accepted) ++rejected_;
  }
}

void LiveFeed::add_history(const HistoryRecord& row) noexcept {
  if (pending_.size() == pending_.capacity()) {
    pending_.erase(pending_.begin());  // the reader is far behind: the oldest row goes
    ++history_dropped_;
  }
  pending_.push_back(row);
}

// While somebody watches, at the snapshot rate and at every change of verdict; while nobody
// does, at changes of verdict only — so that a page that comes late (or whose browser stalled
// past idle_after_s) never shows a verdict the monitor has left, even after the run's end.
bool LiveFeed::snapshot_due(double time, Verdict verdict) const noexcept {
  const bool verdict_changed = verdict != last_verdict_;
  const bool due = time >= last_snapshot_time_ + options_.snapshot_period_s;
  return verdict_changed || (due && someone_watching());
}

void LiveFeed::snapshot_taken(double time, Verdict verdict) noexcept {
  staging_.frames = frames_;
  staging_.frames_rejected = rejected_;
  last_snapshot_time_ = time;
  last_verdict_ = verdict;
  fresh_ = true;
}

void LiveFeed::try_hand_over() noexcept {
  std::unique_lock lock(mutex_, std::try_to_lock);
  if (!lock.owns_lock()) {
    ++skipped_;
    return;
  }
  hand_over();
}

void LiveFeed::publish(const MonitorEvent& event, const Monitor& monitor, const SkeletonFrame* input) noexcept {
  count_frame(event);
  add_history(history_record(event, rejected_));
  if (snapshot_due(event.time, event.verdict)) {
    builder_.capture(event, monitor, input, staging_);
    snapshot_taken(event.time, event.verdict);
  }
  try_hand_over();
}

void LiveFeed::publish_person(std::size_t person, const MonitorEvent& event, const Monitor& monitor, const SkeletonFrame* input) noexcept {
  if (!builder_.several_people()) {
    publish(event, monitor, input);
    return;
  }
  count_frame(event);
  builder_.note_person(person, event, monitor, input);
}

void LiveFeed::publish_cell(const CellEvent& cell, PeopleSet expected) noexcept {
  if (!builder_.several_people()) return;
  if (snapshot_due(cell.time, cell.verdict)) {
    builder_.capture_cell(cell, expected, staging_);
    snapshot_taken(cell.time, cell.verdict);
  }
  add_history(builder_.end_cycle(cell, rejected_));
  try_hand_over();
}

void LiveFeed::flush() noexcept {
  const std::lock_guard lock(mutex_);
  hand_over();
}

void LiveFeed::hand_over() noexcept {
  for (const HistoryRecord& r : pending_) {
    ring_[ring_head_] = r;
    ring_head_ = (ring_head_ + 1) % ring_.size();
    ring_size_ = std::min(ring_size_ + 1, ring_.size());
  }
  pending_.clear();
  if (fresh_) {
    std::swap(staging_, shared_);  // buffers swap: no copy, no allocation
    version_.fetch_add(1, std::memory_order_release);
    ++stats_.published;
    fresh_ = false;
  }
  stats_.skipped = skipped_;
  stats_.history_dropped = history_dropped_;
}

std::uint64_t LiveFeed::latest(std::uint64_t after_version, FrameSnapshot& out) const {
  mark_watched();
  const std::lock_guard completing(complete_mutex_);
  if (version() > completed_version_) {
    std::uint64_t copied = 0;
    {
      const std::lock_guard lock(mutex_);
      copied = version_.load(std::memory_order_relaxed);
      completed_ = shared_;
    }
    // The expensive part, on the reader's thread, once per version; the version counts as
    // completed only once it is (a throw leaves it to the next reader, never half done).
    builder_.complete(completed_, workspace_);
    completed_version_ = copied;
    completions_.fetch_add(1, std::memory_order_relaxed);
  }
  if (completed_version_ <= after_version) return 0;
  out = completed_;
  return completed_version_;
}

void LiveFeed::history(std::uint64_t from_sequence, std::vector<HistoryRecord>& out) const {
  mark_watched();
  out.clear();
  const std::lock_guard lock(mutex_);
  const std::size_t start = (ring_head_ + ring_.size() - ring_size_) % ring_.size();
  for (std::size_t n = 0; n < ring_size_; ++n) {
    const HistoryRecord& r = ring_[(start + n) % ring_.size()];
    if (r.sequence >= from_sequence) out.push_back(r);
  }
}

FeedStats LiveFeed::stats() const {
  const std::lock_guard lock(mutex_);
  FeedStats s = stats_;
  s.completed = completions_.load(std::memory_order_relaxed);
  return s;
}

}  // namespace sweepwatch::viewer
