#pragma once
/// \file
/// The viewer's data as JSON (the live API and the run report share it). Positions are world
/// metres, times seconds on the monitor clock; absent joints are null.

#include <span>
#include <string>

#include "sweepwatch/viewer/frame_snapshot.hpp"

namespace sweepwatch::viewer {

std::string scene_json(const SceneInfo& scene);
/// One frame. One person: that person's fields at the top (the form it always had). Several
/// people (snapshot.people not empty): "schema": 2, the cell's verdict, speed_scale and reason at
/// the top with "person" (whose verdict it is, null for nobody's), "people_expected", "overflow"
/// and "unassociable" of the cell, and "people": one object per shown person with "person" (its
/// index, as in the events) and the per-person fields of the one-person form (joints, curves,
/// predicted_curves, human_sweep, collision, verdict, speed_scale, reason, time_to_contact,
/// window, timing, t, has_frame, accepted); those fields are not at the top then.
std::string snapshot_json(const FrameSnapshot& snapshot, std::uint64_t version, std::uint64_t run_id);
std::string history_json(std::span<const HistoryRecord> rows);

}  // namespace sweepwatch::viewer
