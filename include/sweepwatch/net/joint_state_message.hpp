#pragma once
/// \file
/// The robot's measured joint state as a live cell receives it, and its UDP datagram:
///   {"t": 1766570000.125, "seq": 42, "positions": [q1, ..., q6], "velocities": [qd1, ..., qd6],
///    "names": ["shoulder_pan_joint", ...]}
/// `t` the controller's stamp (s, on the cell's shared clock), rad and rad/s, exactly 6 of each;
/// `names` optional (ROS 2's JointState.name): the joint each position belongs to, in the
/// message's order; without them the positions are in the robot's order.

#include <array>
#include <cstdint>
#include <string>
#include <string_view>

#include "sweepwatch/robot/robot_model.hpp"

namespace sweepwatch {

/// A joint's name kept without allocating (a message's names are copied per message).
class JointName {
 public:
  static constexpr std::size_t kMaxBytes = 63;
  /// False (and the name left empty) for a name longer than kMaxBytes.
  [[nodiscard]] bool assign(std::string_view name) noexcept;
  [[nodiscard]] std::string_view view() const noexcept { return {text_.data(), size_}; }

 private:
  std::array<char, kMaxBytes> text_{};
  std::size_t size_ = 0;
};

struct JointStateMessage {
  double stamp_s = 0.0;
  JointVector q = JointVector::Zero();
  JointVector qdot = JointVector::Zero();
  /// With `named`, names[i] is the joint of q[i] and qdot[i]; otherwise they are in the robot's order.
  bool named = false;
  std::array<JointName, kRobotDof> names{};
};

/// The datagram's bytes (numbers that read back exactly).
std::string encode_joint_state_datagram(const JointStateMessage& state, std::uint64_t sequence);

}  // namespace sweepwatch
