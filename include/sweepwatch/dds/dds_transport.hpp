#pragma once
/// \file
/// The DDS transport of a live cell (Fast DDS, ROS 2 names: dds/ros2_names.hpp), behind the
/// interfaces UDP has (live/live_transport.hpp): `watch` reads sweepwatch_msgs/SkeletonFrame and
/// sensor_msgs/JointState and publishes sweepwatch_msgs/Verdict, std_msgs/Bool (stop) and
/// std_msgs/Float64 (speed scale); `play` writes the first two, `listen` reads the verdicts.
/// Every participant is made by DdsParticipant (loopback unless the cell names an interface).

#include <atomic>
#include <condition_variable>
#include <cstdint>
#include <mutex>
#include <vector>

#include <fastdds/dds/subscriber/DataReaderListener.hpp>

#include "sweepwatch/dds/dds_allowed_senders.hpp"
#include "sweepwatch/dds/dds_messages.hpp"
#include "sweepwatch/dds/dds_participant.hpp"
#include "sweepwatch/live/live_transport.hpp"

namespace sweepwatch {

/// Wakes a poll() when a reader has data: Fast DDS calls on_data_available on its own thread.
class DdsArrivals final : public eprosima::fastdds::dds::DataReaderListener {
 public:
  void on_data_available(eprosima::fastdds::dds::DataReader* reader) override;
  /// How many arrivals so far.
  [[nodiscard]] std::uint64_t count() noexcept;
  /// Waits until count() exceeds `seen` or `timeout_s` passes; false at the timeout.
  [[nodiscard]] bool wait_past(std::uint64_t seen, double timeout_s) noexcept;

 private:
  std::mutex mutex_;
  std::condition_variable arrived_;
  std::uint64_t count_ = 0;
};

class DdsLiveInput final : public LiveInput {
 public:
  /// `allowed`: the cell's sender allow-list (IPv4, host order; empty: any sender): a sample of a
  /// participant that announces no allowed address is Rejected as SenderRefused
  /// (dds/dds_allowed_senders.hpp). Throws std::runtime_error when Fast DDS refuses.
  DdsLiveInput(std::uint32_t domain, const DdsNetwork& network, std::vector<std::uint32_t> allowed = {});
  ~DdsLiveInput() override;
  DdsLiveInput(const DdsLiveInput&) = delete;
  DdsLiveInput& operator=(const DdsLiveInput&) = delete;
  /// Joint states first: a controller's state sent before a frame is applied before it. A sample
  /// whose payload did not decode is Rejected as BadCdr (one per poll, until each is reported).
  [[nodiscard]] InputPoll poll(double timeout_s, InboundMessage& message, double& arrival_s,
                               DatagramRejection& reason) noexcept override;

 private:
  DdsArrivals arrivals_;  // outlives the participant that calls it
  DdsAllowedSenders senders_;  // outlives the participant that calls it
  std::atomic<std::uint64_t> refused_{0};  // the samples its types could not decode; outlives the participant
  std::uint64_t refused_reported_ = 0;
  DdsParticipant participant_;
  eprosima::fastdds::dds::DataReader* joint_states_ = nullptr;
  eprosima::fastdds::dds::DataReader* frames_ = nullptr;
  dds_msgs::JointState joint_state_;
  dds_msgs::SkeletonFrame frame_;
};

class DdsVerdictOutput final : public VerdictOutput {
 public:
  DdsVerdictOutput(std::uint32_t domain, const DdsNetwork& network);
  /// The verdict, the stop flag and the speed scale; false when a write failed.
  [[nodiscard]] bool publish(const MonitorEvent& event) noexcept override;
  /// Until every matched reader acknowledged the verdicts, stop flags and speed scales written.
  [[nodiscard]] bool wait_until_delivered(double timeout_s) noexcept override;

 private:
  DdsParticipant participant_;
  eprosima::fastdds::dds::DataWriter* verdict_ = nullptr;
  eprosima::fastdds::dds::DataWriter* stop_ = nullptr;
  eprosima::fastdds::dds::DataWriter* speed_scale_ = nullptr;
  dds_msgs::Verdict verdict_message_;
};

class DdsLiveSender final : public LiveSender {
 public:
  DdsLiveSender(std::uint32_t domain, const DdsNetwork& network);
  /// Until a reader of frames and one of joint states are matched (the monitor is discovered).
  [[nodiscard]] bool wait_for_receiver(double timeout_s) noexcept override;
  [[nodiscard]] bool send(const SkeletonFrame& frame, std::uint64_t sequence) noexcept override;
  [[nodiscard]] bool send(const JointStateMessage& state, std::uint64_t sequence) noexcept override;
  /// Until every matched reader acknowledged every frame and joint state written.
  [[nodiscard]] bool wait_until_delivered(double timeout_s) noexcept override;

 private:
  DdsParticipant participant_;
  eprosima::fastdds::dds::DataWriter* frames_ = nullptr;
  eprosima::fastdds::dds::DataWriter* joint_states_ = nullptr;
  dds_msgs::SkeletonFrame frame_;
  dds_msgs::JointState joint_state_;
};

class DdsVerdictInput final : public VerdictInput {
 public:
  DdsVerdictInput(std::uint32_t domain, const DdsNetwork& network);
  ~DdsVerdictInput() override;
  DdsVerdictInput(const DdsVerdictInput&) = delete;
  DdsVerdictInput& operator=(const DdsVerdictInput&) = delete;
  [[nodiscard]] InputPoll poll(double timeout_s, VerdictMessage& verdict, DatagramRejection& reason) noexcept override;

 private:
  DdsArrivals arrivals_;
  std::atomic<std::uint64_t> refused_{0};
  std::uint64_t refused_reported_ = 0;
  DdsParticipant participant_;
  eprosima::fastdds::dds::DataReader* verdicts_ = nullptr;
  dds_msgs::Verdict verdict_;
};

}  // namespace sweepwatch
