#pragma once
/// \file
/// The viewer's data as JSON (the live API and the run report share it). Positions are world
/// metres, times seconds on the monitor clock; absent joints are null.

#include <span>
#include <string>

#include "sweepwatch/viewer/frame_snapshot.hpp"

namespace sweepwatch::viewer {

std::string scene_json(const SceneInfo& scene);
std::string snapshot_json(const FrameSnapshot& snapshot, std::uint64_t version, std::uint64_t run_id);
std::string history_json(std::span<const HistoryRecord> rows);

}  // namespace sweepwatch::viewer
