#include "sweepwatch/dds/dds_transport.hpp"

#include <algorithm>
#include <chrono>
#include <initializer_list>
#include <thread>
#include <utility>

#include <fastdds/dds/core/status/PublicationMatchedStatus.hpp>
#include <fastdds/dds/subscriber/SampleInfo.hpp>
#include <sensor_msgs/msg/JointState_PubSubTypes.h>
#include <std_msgs/msg/Bool_PubSubTypes.h>
#include <std_msgs/msg/Float64_PubSubTypes.h>
#include <sweepwatch_msgs/msg/SkeletonFrame_PubSubTypes.h>
#include <sweepwatch_msgs/msg/Verdict_PubSubTypes.h>

#include "sweepwatch/dds/guarded_type.hpp"
#include "sweepwatch/dds/ros2_names.hpp"

namespace sweepwatch {

namespace dds = eprosima::fastdds::dds;
using SteadyClock = std::chrono::steady_clock;

namespace {

using SkeletonFrameType = sweepwatch_msgs::msg::dds_::SkeletonFrame_PubSubType;
using JointStateType = sensor_msgs::msg::dds_::JointState_PubSubType;
using VerdictType = sweepwatch_msgs::msg::dds_::Verdict_PubSubType;

// A writer's type; a reader's is guarded (guarded_type.hpp), counting into `refused`.
template <class Type>
dds::TypeSupport writer_type() {
  return dds::TypeSupport(new Type());
}
template <class Type>
dds::TypeSupport reader_type(std::atomic<std::uint64_t>& refused) {
  return dds::TypeSupport(new GuardedType<Type>(refused));
}

// Whether a sample refused since the last report is to be reported now (then counted as reported).
bool report_refused(const std::atomic<std::uint64_t>& refused, std::uint64_t& reported) noexcept {
  if (refused.load(std::memory_order_relaxed) <= reported) return false;
  ++reported;
  return true;
}

// The next sample with data of `reader` into `sample`; false when none is waiting.
bool take(dds::DataReader* reader, void* sample, dds::SampleInfo& info) noexcept {
  while (reader->take_next_sample(sample, &info) == ReturnCode_t::RETCODE_OK)
    if (info.valid_data) return true;  // else a writer's dispose or unregister notice
  return false;
}

// Polls `attempt` until it gives a message or `timeout_s` passes, woken by `arrivals`.
template <typename Attempt>
InputPoll poll_readers(DdsArrivals& arrivals, double timeout_s, Attempt attempt) noexcept {
  const auto deadline = SteadyClock::now() + std::chrono::duration<double>(timeout_s);
  for (;;) {
    const std::uint64_t seen = arrivals.count();
    if (const std::optional<InputPoll> r = attempt()) return *r;
    const double left = std::chrono::duration<double>(deadline - SteadyClock::now()).count();
    if (left <= 0.0 || !arrivals.wait_past(seen, left)) return InputPoll::Idle;
  }
}

}  // namespace

void DdsArrivals::on_data_available(dds::DataReader*) {
  {
    const std::lock_guard lock(mutex_);
    ++count_;
  }
  arrived_.notify_one();
}

std::uint64_t DdsArrivals::count() noexcept {
  const std::lock_guard lock(mutex_);
  return count_;
}

bool DdsArrivals::wait_past(std::uint64_t seen, double timeout_s) noexcept {
  std::unique_lock lock(mutex_);
  return arrived_.wait_for(lock, std::chrono::duration<double>(timeout_s), [&] { return count_ > seen; });
}

DdsLiveInput::DdsLiveInput(std::uint32_t domain, const DdsNetwork& network, std::vector<std::uint32_t> allowed)
    : senders_(std::move(allowed)),
      participant_(domain, network, "sweepwatch watch", &senders_),
      joint_states_(participant_.reader(ros2::kJointStatesTopic, reader_type<JointStateType>(refused_), &arrivals_)),
      frames_(participant_.reader(ros2::kSkeletonFramesTopic, reader_type<SkeletonFrameType>(refused_), &arrivals_)) {}

DdsLiveInput::~DdsLiveInput() {
  // No listener call after this: the readers go before arrivals_.
  (void)joint_states_->set_listener(nullptr);
  (void)frames_->set_listener(nullptr);
}

InputPoll DdsLiveInput::poll(double timeout_s, InboundMessage& message, double& arrival_s, DatagramRejection& reason) noexcept {
  return poll_readers(arrivals_, timeout_s, [&]() -> std::optional<InputPoll> {
    dds::SampleInfo info;
    std::optional<DatagramRejection> r;
    // A sample from a participant the allow-list refuses is counted before it is decoded.
    const auto refused = [&] { return !senders_.admits(info.sample_identity.writer_guid().guidPrefix); };
    if (take(joint_states_, &joint_state_, info)) {
      r = refused() ? DatagramRejection::SenderRefused
                    : from_dds(joint_state_, static_cast<std::uint64_t>(info.sample_identity.sequence_number().to64long()), message);
    } else if (take(frames_, &frame_, info)) {
      r = refused() ? DatagramRejection::SenderRefused : from_dds(frame_, message);
    } else if (report_refused(refused_, refused_reported_)) {
      r = DatagramRejection::BadCdr;
    } else {
      return std::nullopt;
    }
    arrival_s = shared_clock_now_s();
    if (r) {
      reason = *r;
      return InputPoll::Rejected;
    }
    return InputPoll::Message;
  });
}

DdsVerdictOutput::DdsVerdictOutput(std::uint32_t domain, const DdsNetwork& network)
    : participant_(domain, network, "sweepwatch watch verdicts"),
      verdict_(participant_.writer(ros2::kVerdictTopic, writer_type<VerdictType>())),
      stop_(participant_.writer(ros2::kStopTopic, writer_type<std_msgs::msg::dds_::Bool_PubSubType>())),
      speed_scale_(participant_.writer(ros2::kSpeedScaleTopic, writer_type<std_msgs::msg::dds_::Float64_PubSubType>())) {}

bool DdsVerdictOutput::publish(const MonitorEvent& event) noexcept {
  try {
    to_dds(event, verdict_message_);
  } catch (...) {  // std::bad_alloc only: this verdict is lost, the next heartbeat repeats it
    return false;
  }
  dds_msgs::Bool stop;
  stop.data_(event.verdict == Verdict::Stop);
  dds_msgs::Float64 scale;
  scale.data_(event.speed_scale);
  const bool a = verdict_->write(&verdict_message_);
  const bool b = stop_->write(&stop);
  const bool c = speed_scale_->write(&scale);
  return a && b && c;
}

DdsLiveSender::DdsLiveSender(std::uint32_t domain, const DdsNetwork& network)
    : participant_(domain, network, "sweepwatch play"),
      frames_(participant_.writer(ros2::kSkeletonFramesTopic, writer_type<SkeletonFrameType>())),
      joint_states_(participant_.writer(ros2::kJointStatesTopic, writer_type<JointStateType>())) {}

bool DdsLiveSender::wait_for_receiver(double timeout_s) noexcept {
  const auto deadline = SteadyClock::now() + std::chrono::duration<double>(timeout_s);
  const auto matched = [](dds::DataWriter* w) {
    dds::PublicationMatchedStatus status;
    return w->get_publication_matched_status(status) == ReturnCode_t::RETCODE_OK && status.current_count > 0;
  };
  while (!(matched(frames_) && matched(joint_states_))) {
    if (SteadyClock::now() > deadline) return false;
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  return true;
}

bool DdsLiveSender::send(const SkeletonFrame& frame, std::uint64_t sequence) noexcept {
  try {
    to_dds(frame, sequence, frame_);
  } catch (...) {  // std::bad_alloc only
    return false;
  }
  return frames_->write(&frame_);
}

bool DdsLiveSender::send(const JointStateMessage& state, std::uint64_t) noexcept {
  try {
    to_dds(state, joint_state_);
  } catch (...) {  // std::bad_alloc only
    return false;
  }
  return joint_states_->write(&joint_state_);
}

namespace {

// Until each writer's matched readers acknowledged what it wrote, all by one deadline.
bool acknowledged_by(std::initializer_list<dds::DataWriter*> writers, double timeout_s) noexcept {
  const auto deadline = SteadyClock::now() + std::chrono::duration<double>(timeout_s);
  bool all = true;
  for (dds::DataWriter* w : writers) {
    const double left = std::max(0.0, std::chrono::duration<double>(deadline - SteadyClock::now()).count());
    all = w->wait_for_acknowledgments(eprosima::fastrtps::Duration_t(left)) == ReturnCode_t::RETCODE_OK && all;
  }
  return all;
}

}  // namespace

bool DdsLiveSender::wait_until_delivered(double timeout_s) noexcept { return acknowledged_by({frames_, joint_states_}, timeout_s); }

bool DdsVerdictOutput::wait_until_delivered(double timeout_s) noexcept {
  return acknowledged_by({verdict_, stop_, speed_scale_}, timeout_s);
}

DdsVerdictInput::DdsVerdictInput(std::uint32_t domain, const DdsNetwork& network)
    : participant_(domain, network, "sweepwatch listen"),
      verdicts_(participant_.reader(ros2::kVerdictTopic, reader_type<VerdictType>(refused_), &arrivals_)) {}

DdsVerdictInput::~DdsVerdictInput() { (void)verdicts_->set_listener(nullptr); }

InputPoll DdsVerdictInput::poll(double timeout_s, VerdictMessage& verdict, DatagramRejection& reason) noexcept {
  return poll_readers(arrivals_, timeout_s, [&]() -> std::optional<InputPoll> {
    dds::SampleInfo info;
    if (!take(verdicts_, &verdict_, info)) {
      if (!report_refused(refused_, refused_reported_)) return std::nullopt;
      reason = DatagramRejection::BadCdr;
      return InputPoll::Rejected;
    }
    if (const auto r = from_dds(verdict_, verdict)) {
      reason = *r;
      return InputPoll::Rejected;
    }
    return InputPoll::Message;
  });
}

}  // namespace sweepwatch
