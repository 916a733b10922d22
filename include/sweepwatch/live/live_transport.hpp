#pragma once
/// \file
/// What a live cell's transport is: to `watch` an input that delivers decoded skeleton frames and
/// joint states (or the reason one was dropped) and an output that publishes each verdict; to
/// `play` a sender of frames and joint states; to `listen` an input of verdicts. UDP JSON
/// (live/udp_transport.hpp) is one, Fast DDS with ROS 2 naming (dds/dds_transport.hpp) the
/// other, behind the same interfaces (docs/DESIGN.md, "The live path").

#include <cstdint>

#include "sweepwatch/monitor/monitor.hpp"
#include "sweepwatch/net/datagram_rejection.hpp"
#include "sweepwatch/net/inbound_datagram.hpp"
#include "sweepwatch/net/joint_state_message.hpp"
#include "sweepwatch/net/verdict_datagram.hpp"

namespace sweepwatch {

/// The shared clock (CLOCK_REALTIME: synchronised across the cell's hosts by PTP or chrony), s.
[[nodiscard]] double shared_clock_now_s() noexcept;

enum class InputPoll : std::uint8_t {
  Message,   ///< `message` holds the next decoded message, `arrival_s` when it arrived
  Rejected,  ///< something arrived and was dropped: `reason`
  Idle,      ///< nothing arrived within the timeout
};

class LiveInput {
 public:
  virtual ~LiveInput() = default;
  /// Waits up to `timeout_s` for the next message. Never throws; allocation bounded per message.
  [[nodiscard]] virtual InputPoll poll(double timeout_s, InboundMessage& message, double& arrival_s,
                                       DatagramRejection& reason) noexcept = 0;
};

class VerdictOutput {
 public:
  virtual ~VerdictOutput() = default;
  /// Publishes the event's verdict to every receiver; false when a send failed (nobody
  /// listening, a full buffer): the next heartbeat repeats the verdict.
  [[nodiscard]] virtual bool publish(const MonitorEvent& event) noexcept = 0;
  /// Waits up to `timeout_s` until every receiver acknowledged what was published (DDS; the last
  /// verdict, `watch`'s stop at shutdown, must not die with the writer); false on timeout. UDP has
  /// no acknowledgement: true.
  [[nodiscard]] virtual bool wait_until_delivered(double /*timeout_s*/) noexcept { return true; }
};

/// What `play` sends through: a tracker's skeleton frames and a controller's joint states, each
/// with its sender's sequence number.
class LiveSender {
 public:
  virtual ~LiveSender() = default;
  /// Waits up to `timeout_s` until a receiver is known (DDS discovery; UDP knows its address).
  [[nodiscard]] virtual bool wait_for_receiver(double timeout_s) noexcept = 0;
  /// False when the send failed.
  [[nodiscard]] virtual bool send(const SkeletonFrame& frame, std::uint64_t sequence) noexcept = 0;
  [[nodiscard]] virtual bool send(const JointStateMessage& state, std::uint64_t sequence) noexcept = 0;
  /// Waits up to `timeout_s` until every receiver acknowledged what was sent (DDS's reliable
  /// writers resend what was lost until then: a sender that exits at once loses it); false on
  /// timeout. UDP has no acknowledgement: true.
  [[nodiscard]] virtual bool wait_until_delivered(double timeout_s) noexcept = 0;
};

/// What `listen` receives verdicts through.
class VerdictInput {
 public:
  virtual ~VerdictInput() = default;
  /// Waits up to `timeout_s` for the next verdict. Never throws.
  [[nodiscard]] virtual InputPoll poll(double timeout_s, VerdictMessage& verdict, DatagramRejection& reason) noexcept = 0;
};

}  // namespace sweepwatch
