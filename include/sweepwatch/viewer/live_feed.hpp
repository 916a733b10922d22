#pragma once
/// \file
/// The hand-over from the monitor's thread to the viewer's: the monitor publishes after each
/// event and never waits — it captures the snapshot (a copy, no coarsening) in a buffer of its
/// own and swaps it in only when no reader holds the lock (try_lock). The first reader of a
/// snapshot version copies it out under the lock and completes it outside it (sweep, coarsening,
/// collision points: SnapshotBuilder::complete) in the feed's one workspace; every reader of that
/// version is then given the completed copy. A busy, slow or absent browser costs the monitor at
/// most one skipped hand-over.

#include <atomic>
#include <chrono>
#include <cstddef>
#include <cstdint>
#include <mutex>
#include <vector>

#include "sweepwatch/viewer/frame_snapshot.hpp"

namespace sweepwatch::viewer {

struct LiveFeedOptions {
  /// A full snapshot (sweep, curves) is captured at most this often, in monitor time: 10 Hz is
  /// as fast as the page polls. History rows are kept for every event.
  double snapshot_period_s = 0.1;
  std::size_t history_capacity = 1 << 16;  ///< rows kept for the plots (oldest dropped)
  /// Snapshots are taken at the snapshot rate only while someone looked in the last this-many
  /// seconds (wall clock); otherwise at changes of verdict only.
  double idle_after_s = 2.0;
  SnapshotLimits limits{};
};

/// Counters of the hand-over (for the benchmark and the log).
struct FeedStats {
  std::uint64_t published = 0;  ///< snapshots swapped in
  std::uint64_t skipped = 0;    ///< hand-overs given up because a reader held the lock
  std::uint64_t history_dropped = 0;
  std::uint64_t completed = 0;  ///< snapshots completed for readers (each version once, however many read it)
};

class LiveFeed {
 public:
  /// `robot_sweep` must outlive the feed.
  LiveFeed(const Scenario& scenario, const SweptVolume& robot_sweep, const LiveFeedOptions& options = {});

  /// Monitor thread, after every event. Never blocks; allocation-free in steady state.
  void publish(const MonitorEvent& event, const Monitor& monitor, const SkeletonFrame* input) noexcept;
  /// Several people (SnapshotBuilder::several_people), monitor thread: after each person's event
  /// of a cycle, that person's index, event, monitor and the frame as delivered (nullptr for a
  /// tick); with one person the same as publish(). Never blocks; allocation-free in steady state.
  void publish_person(std::size_t person, const MonitorEvent& event, const Monitor& monitor, const SkeletonFrame* input) noexcept;
  /// Several people, monitor thread: once per cycle, after its people's events, the cell's event
  /// and the people it expects (expected_people of a PeopleMonitor): a history row for the cell,
  /// and a snapshot of every expected person at the snapshot rate (while watched) and at every
  /// change of the cell's verdict. With one person nothing (publish() did it all). Never blocks;
  /// allocation-free in steady state.
  void publish_cell(const CellEvent& cell, PeopleSet expected) noexcept;
  /// Monitor thread, when the run has ended: hands over what publish() could not (it waits for
  /// the lock), so that the last verdict is what a page shows.
  void flush() noexcept;
  /// Somebody is looking: snapshots are captured for the next idle_after_s. Any thread, lock-free
  /// (latest() and history() call it too).
  void mark_watched() const noexcept { last_read_.store(Clock::now().time_since_epoch().count(), std::memory_order_relaxed); }
  /// Version of the newest snapshot handed over (0: none yet). Any thread, lock-free.
  [[nodiscard]] std::uint64_t version() const noexcept { return version_.load(std::memory_order_acquire); }

  /// Reader threads. The latest snapshot when it is newer than `after_version`: completed
  /// (display cloud, collision points: SnapshotBuilder::complete) once per version by the first
  /// reader that asks for it — the others wait for that one and share its result — and copied
  /// into `out`, its version returned; 0 (out untouched) when there is none newer.
  std::uint64_t latest(std::uint64_t after_version, FrameSnapshot& out) const;
  /// History rows with sequence ≥ `from_sequence`, oldest first.
  void history(std::uint64_t from_sequence, std::vector<HistoryRecord>& out) const;
  /// The static scene (immutable: no lock).
  [[nodiscard]] const SceneInfo& scene() const noexcept { return scene_; }
  [[nodiscard]] FeedStats stats() const;

 private:
  using Clock = std::chrono::steady_clock;
  [[nodiscard]] bool someone_watching() const noexcept;
  // A snapshot is due at `time` with `verdict` (the rate while watched, every change of verdict).
  [[nodiscard]] bool snapshot_due(double time, Verdict verdict) const noexcept;
  void count_frame(const MonitorEvent& event) noexcept;
  void add_history(const HistoryRecord& row) noexcept;
  void snapshot_taken(double time, Verdict verdict) noexcept;
  void try_hand_over() noexcept;
  void hand_over() noexcept;  // with mutex_ held

  LiveFeedOptions options_;
  SceneInfo scene_;
  SnapshotBuilder builder_;

  // Monitor thread only.
  FrameSnapshot staging_;
  std::vector<HistoryRecord> pending_;  // rows not yet handed over (capacity: history_capacity)
  double last_snapshot_time_ = -1e300;
  Verdict last_verdict_ = Verdict::Stop;
  bool fresh_ = false;  // staging_ holds a snapshot not yet handed over
  std::uint64_t frames_ = 0;
  std::uint64_t rejected_ = 0;

  // Shared, under mutex_.
  mutable std::mutex mutex_;
  FrameSnapshot shared_;
  std::atomic<std::uint64_t> version_{0};  // written under mutex_
  std::vector<HistoryRecord> ring_;  // history_capacity rows, ring_head_ = next to write
  std::size_t ring_head_ = 0;
  std::size_t ring_size_ = 0;
  FeedStats stats_;
  std::uint64_t skipped_ = 0;  // monitor thread only, copied into stats_ on hand-over
  std::uint64_t history_dropped_ = 0;  // likewise

  mutable std::atomic<Clock::rep> last_read_{0};  // wall time of the last reader, Clock ticks

  // Readers only, under complete_mutex_ (never held with mutex_ but for the copy out of shared_,
  // so that a completion never makes the monitor skip a hand-over).
  mutable std::mutex complete_mutex_;
  mutable CompletionWorkspace workspace_;
  mutable FrameSnapshot completed_;             // the newest version read, completed
  mutable std::uint64_t completed_version_ = 0;  // its version (0: none)
  mutable std::atomic<std::uint64_t> completions_{0};
};

}  // namespace sweepwatch::viewer
