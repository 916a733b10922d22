#pragma once
// A scenario's frames and its robot's plan as the live monitor receives them from `play`: decoded
// messages (CellWatch::on_message) stamped on the shared clock at `epoch_s` + scenario time; and
// the bundled cell that guards the collision scenario.

#include <cstddef>
#include <vector>

#include "sweepwatch/live/cell.hpp"
#include "sweepwatch/net/inbound_datagram.hpp"
#include "sweepwatch/robot/robot_state.hpp"
#include "sweepwatch/scenario/scenario.hpp"

namespace sweepwatch::test {

/// Camera frame i of `played` and, first, the joint state of its robot's plan at that frame's time,
/// each numbered i + 1 in its own sequence.
struct PlayedMessages {
  std::vector<InboundMessage> states;
  std::vector<InboundMessage> frames;
};

inline PlayedMessages played_messages(const Scenario& played, double epoch_s) {
  PlayedMessages m;
  for (std::size_t i = 0; i < played.camera.frames.size(); ++i) {
    const SkeletonFrame& f = played.camera.frames[i];
    const RobotState planned = planned_robot_state(played.schedule, f.timestamp);
    InboundMessage state;
    state.kind = InboundKind::JointState;
    state.sequence = i + 1;
    state.joints = {epoch_s + f.timestamp, planned.q, planned.qdot};
    m.states.push_back(state);
    InboundMessage frame;
    frame.kind = InboundKind::Skeleton;
    frame.sequence = i + 1;
    frame.frame = f;
    frame.frame.timestamp = epoch_s + f.timestamp;
    m.frames.push_back(frame);
  }
  return m;
}

/// The bundled live cell, the scenario `play` sends it and the cell's robot sweep (SWEEPWATCH_SOURCE_DIR).
struct BundledCell {
  Cell cell = load_cell(std::filesystem::path(SWEEPWATCH_SOURCE_DIR) / "scenarios/cells/task3-stays-in-the-way.cell.yaml");
  Scenario played = load_scenario(std::filesystem::path(SWEEPWATCH_SOURCE_DIR) / "scenarios/task3-stays-in-the-way-collision.yaml");
  SweptVolume robot = sweep_cell_schedule(cell);
};

}  // namespace sweepwatch::test
