// The DDS transport of the live path in one process on loopback: what `play` writes arrives at
// `watch`'s input as it was sent, `watch`'s verdicts reach `listen`, bad messages are refused by
// reason, and no participant announces anything but loopback unicast locators (DESIGN "The live
// path": DDS never sends to another address unless the cell file names one).

#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <cmath>
#include <mutex>
#include <thread>
#include <vector>

#include <fastcdr/exceptions/Exception.h>
#include <fastdds/dds/core/status/PublicationMatchedStatus.hpp>
#include <fastdds/dds/domain/DomainParticipantFactory.hpp>
#include <fastdds/dds/domain/DomainParticipantListener.hpp>
#include <fastdds/rtps/builtin/data/ParticipantProxyData.h>
#include <sweepwatch_msgs/msg/SkeletonFrame_PubSubTypes.h>

#include "sweepwatch/dds/dds_messages.hpp"
#include "sweepwatch/dds/dds_transport.hpp"
#include "sweepwatch/dds/guarded_type.hpp"
#include "sweepwatch/dds/ros2_names.hpp"
#include "sweepwatch/net/sequence_gate.hpp"

namespace sweepwatch {
namespace {

namespace dds = eprosima::fastdds::dds;
using eprosima::fastrtps::rtps::Locator_t;

constexpr std::uint32_t kDomain = 151;  // this executable's own: other tests run beside it
constexpr double kDiscovery_s = 20.0;   // bounds every wait below

bool is_loopback_unicast(const Locator_t& l) {
  return l.kind == LOCATOR_KIND_UDPv4 && l.address[12] == 127 && l.address[13] == 0 && l.address[14] == 0 && l.address[15] == 1;
}

// A participant that records every locator other participants announce.
class LocatorRecorder final : public dds::DomainParticipantListener {
 public:
  void on_participant_discovery(dds::DomainParticipant*, eprosima::fastrtps::rtps::ParticipantDiscoveryInfo&& info) override {
    const std::lock_guard lock(mutex_);
    ++participants_;
    for (const Locator_t& l : info.info.metatraffic_locators.unicast) unicast_.push_back(l);
    for (const Locator_t& l : info.info.default_locators.unicast) unicast_.push_back(l);
    multicast_ += info.info.metatraffic_locators.multicast.size() + info.info.default_locators.multicast.size();
  }
  std::mutex mutex_;
  int participants_ = 0;
  std::vector<Locator_t> unicast_;
  std::size_t multicast_ = 0;
};

template <typename Done>
bool wait_until(Done done) {
  const auto end = std::chrono::steady_clock::now() + std::chrono::duration<double>(kDiscovery_s);
  while (!done()) {
    if (std::chrono::steady_clock::now() > end) return false;
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  return true;
}

TEST(DdsTransport, ParticipantsAnnounceOnlyLoopbackUnicastLocators) {
  LocatorRecorder recorder;
  dds::DomainParticipant* observer = dds::DomainParticipantFactory::get_instance()->create_participant(
      kDomain, dds_participant_qos(DdsNetwork{}, "observer"), &recorder);
  ASSERT_NE(observer, nullptr);
  {
    DdsLiveInput watch(kDomain, DdsNetwork{});
    DdsLiveSender play(kDomain, DdsNetwork{});
    EXPECT_TRUE(wait_until([&] {
      const std::lock_guard lock(recorder.mutex_);
      return recorder.participants_ >= 2;
    }));
  }
  const std::lock_guard lock(recorder.mutex_);
  EXPECT_EQ(recorder.multicast_, 0U);
  ASSERT_FALSE(recorder.unicast_.empty());
  for (const Locator_t& l : recorder.unicast_) EXPECT_TRUE(is_loopback_unicast(l)) << l;
  (void)dds::DomainParticipantFactory::get_instance()->delete_participant(observer);
}

SkeletonFrame some_frame() {
  SkeletonFrame f;
  f.timestamp = 1766570000.125;
  f.camera_id = 2;
  f.person_id = 1;
  for (std::size_t i = 0; i < kJointCount; i += 2) {
    const auto x = static_cast<double>(i);
    f.observe(static_cast<Joint>(i), Eigen::Vector3d(0.1 * x, -0.05 * x, 1.0 + 0.01 * x), static_cast<float>(i) / 20.0F);
  }
  return f;
}

// Polls `input` (bounded) until a message or a rejection comes.
InputPoll next(LiveInput& input, InboundMessage& m, DatagramRejection& reason) {
  double arrival = 0.0;
  for (int i = 0; i < 200; ++i) {
    const InputPoll p = input.poll(0.1, m, arrival, reason);
    if (p != InputPoll::Idle) return p;
  }
  return InputPoll::Idle;
}

using SkeletonFrameType = sweepwatch_msgs::msg::dds_::SkeletonFrame_PubSubType;

eprosima::fastrtps::rtps::SerializedPayload_t payload_of(std::initializer_list<unsigned char> bytes) {
  eprosima::fastrtps::rtps::SerializedPayload_t p(static_cast<std::uint32_t>(bytes.size()));
  std::copy(bytes.begin(), bytes.end(), p.data);
  p.length = static_cast<std::uint32_t>(bytes.size());
  return p;
}

TEST(DdsTransport, APayloadThatIsNotCdrIsRefusedNotThrown) {
  // The generated type support throws for an encapsulation header that is not CDR (Fast CDR 1.0's
  // BadParamException; Fast DDS would let it out of take_next_sample); the guarded one refuses it.
  auto bad_kind = payload_of({0x00, 0x7f, 0x00, 0x00, 1, 2, 3, 4});
  auto bad_first_byte = payload_of({0xff, 0x01, 0x00, 0x00, 1, 2, 3, 4});
  auto truncated = payload_of({0x00, 0x01, 0x00, 0x00, 0xff, 0xff});
  dds_msgs::SkeletonFrame frame;
  SkeletonFrameType generated;
  EXPECT_THROW((void)generated.deserialize(&bad_kind, &frame), eprosima::fastcdr::exception::Exception);
  std::atomic<std::uint64_t> refused{0};
  GuardedType<SkeletonFrameType> guarded(refused);
  for (auto* p : {&bad_kind, &bad_first_byte, &truncated}) EXPECT_FALSE(guarded.deserialize(p, &frame));
  EXPECT_EQ(refused.load(), 3U);
  // A good payload still decodes, and is not counted.
  to_dds(some_frame(), 7, frame);
  eprosima::fastrtps::rtps::SerializedPayload_t good(guarded.getSerializedSizeProvider(&frame)());
  ASSERT_TRUE(guarded.serialize(&frame, &good));
  dds_msgs::SkeletonFrame back;
  EXPECT_TRUE(guarded.deserialize(&good, &back));
  EXPECT_EQ(refused.load(), 3U);
  InboundMessage m;
  ASSERT_FALSE(from_dds(back, m).has_value());
  EXPECT_EQ(m.sequence, 7U);
}

// A writer of skeleton frames whose samples carry an encapsulation header that is not CDR.
class NotCdrType final : public SkeletonFrameType {
 public:
  bool serialize(void* data, eprosima::fastrtps::rtps::SerializedPayload_t* payload) override {
    if (!SkeletonFrameType::serialize(data, payload)) return false;
    payload->data[1] = 0x7f;
    return true;
  }
};

TEST(DdsTransport, ASampleThatIsNotCdrIsCountedAndTheNextFrameStillArrives) {
  DdsLiveInput watch(kDomain, DdsNetwork{});
  DdsParticipant garbler(kDomain, DdsNetwork{}, "not cdr");
  dds::DataWriter* bad = garbler.writer(ros2::kSkeletonFramesTopic, dds::TypeSupport(new NotCdrType()));
  ASSERT_TRUE(wait_until([&] {
    dds::PublicationMatchedStatus status;
    return bad->get_publication_matched_status(status) == ReturnCode_t::RETCODE_OK && status.current_count > 0;
  }));
  std::this_thread::sleep_for(std::chrono::milliseconds(200));  // the reader's side of the match
  dds_msgs::SkeletonFrame frame;
  to_dds(some_frame(), 5, frame);
  ASSERT_TRUE(bad->write(&frame));
  InboundMessage m;
  DatagramRejection reason = DatagramRejection::BadJson;
  ASSERT_EQ(next(watch, m, reason), InputPoll::Rejected);
  EXPECT_EQ(reason, DatagramRejection::BadCdr);
  // The reader is not stuck on it: a good frame after it arrives.
  DdsLiveSender play(kDomain, DdsNetwork{});
  ASSERT_TRUE(play.wait_for_receiver(kDiscovery_s));
  std::this_thread::sleep_for(std::chrono::milliseconds(200));
  ASSERT_TRUE(play.send(some_frame(), 6));
  ASSERT_EQ(next(watch, m, reason), InputPoll::Message);
  EXPECT_EQ(m.kind, InboundKind::Skeleton);
  EXPECT_EQ(m.sequence, 6U);
}

TEST(DdsTransport, FramesAndJointStatesArriveAsTheyWereSent) {
  DdsLiveInput watch(kDomain, DdsNetwork{});
  DdsLiveSender play(kDomain, DdsNetwork{});
  ASSERT_TRUE(play.wait_for_receiver(kDiscovery_s));
  const SkeletonFrame sent = some_frame();
  JointStateMessage state;
  state.stamp_s = 1766570000.5;
  state.q << 0.1, -0.2, 0.3, -0.4, 0.5, -0.6;
  state.qdot << 1, 2, 3, 4, 5, 6;
  ASSERT_TRUE(play.send(state, 1));
  ASSERT_TRUE(play.send(sent, 41));
  ASSERT_TRUE(play.send(state, 2));

  InboundMessage m;
  DatagramRejection reason = DatagramRejection::BadJson;
  // Two topics, two readers: which of the frame and the first joint state is taken first depends on
  // which sample has arrived when the input is polled (a frame ahead of the state was seen in CI),
  // so the order is asserted only within a topic. The writer numbers its joint states 1, 2, ...
  std::vector<std::uint64_t> states;
  bool frame_seen = false;
  for (int i = 0; i < 3; ++i) {
    ASSERT_EQ(next(watch, m, reason), InputPoll::Message);
    if (m.kind == InboundKind::JointState) {
      states.push_back(m.sequence);
      EXPECT_NEAR(m.joints.stamp_s, state.stamp_s, 1e-6);
      EXPECT_EQ(m.joints.q, state.q);
      EXPECT_EQ(m.joints.qdot, state.qdot);
      continue;
    }
    ASSERT_EQ(m.kind, InboundKind::Skeleton);
    EXPECT_FALSE(frame_seen) << "one frame was sent";
    frame_seen = true;
    EXPECT_EQ(m.sequence, 41U);
    EXPECT_EQ(m.frame.camera_id, 2U);
    EXPECT_EQ(m.frame.person_id, 1U);
    EXPECT_NEAR(m.frame.timestamp, sent.timestamp, 1e-6);  // whole nanoseconds on the wire
    for (std::size_t j = 0; j < kJointCount; ++j) {
      EXPECT_EQ(m.frame.joints[j].status, sent.joints[j].status) << j;
      if (sent.joints[j].missing()) continue;
      EXPECT_EQ(m.frame.joints[j].position, sent.joints[j].position) << j;
      EXPECT_EQ(m.frame.joints[j].confidence, sent.joints[j].confidence) << j;
    }
  }
  EXPECT_TRUE(frame_seen);
  ASSERT_EQ(states.size(), 2U);
  EXPECT_LT(states[0], states[1]);  // one topic keeps its order
}

// A reader keeps the last 10 samples (ROS 2's default QoS): frames it could not keep are lost
// without a word from Fast DDS, so they show as the numbers the sequence gate sees skipped.
TEST(DdsTransport, FramesTheReaderCouldNotKeepAreSkippedNumbers) {
  DdsLiveInput watch(kDomain, DdsNetwork{});
  DdsLiveSender play(kDomain, DdsNetwork{});
  ASSERT_TRUE(play.wait_for_receiver(kDiscovery_s));
  SequenceGate gate;
  InboundMessage m;
  DatagramRejection reason = DatagramRejection::BadJson;
  ASSERT_TRUE(play.send(some_frame(), 1));
  ASSERT_EQ(next(watch, m, reason), InputPoll::Message);
  ASSERT_FALSE(gate.admit(0, m.sequence).has_value());
  for (std::uint64_t seq = 2; seq <= 30; ++seq) ASSERT_TRUE(play.send(some_frame(), seq));
  std::this_thread::sleep_for(std::chrono::milliseconds(300));  // most arrive before the next take
  std::uint64_t received = 0, last = 0;
  while (last < 30 && next(watch, m, reason) == InputPoll::Message) {  // bounded: next() waits 20 s at most
    EXPECT_FALSE(gate.admit(0, m.sequence).has_value());
    last = m.sequence;
    ++received;
  }
  EXPECT_EQ(last, 30U);
  EXPECT_GE(received, 10U);                    // the history's depth at least
  EXPECT_EQ(received + gate.skipped(), 29U);  // every number received or counted
}

TEST(DdsTransport, VerdictsReachTheListener) {
  DdsVerdictInput listen(kDomain, DdsNetwork{});
  DdsVerdictOutput watch(kDomain, DdsNetwork{});
  MonitorEvent e;
  e.sequence = 12;
  e.time = 3.5;
  e.verdict = Verdict::Slow;
  e.reason = VerdictReason::CollisionPredicted;
  e.speed_scale = 0.4;
  e.time_to_contact_s = 0.8;
  e.collision.collision = true;
  e.collision.robot_label = 2;  // link 3
  VerdictMessage got;
  DatagramRejection reason = DatagramRejection::BadJson;
  // Volatile readers hear what is written after they are matched: publish until one arrives.
  InputPoll p = InputPoll::Idle;
  for (int i = 0; i < 400 && p == InputPoll::Idle; ++i) {
    ASSERT_TRUE(watch.publish(e));
    p = listen.poll(0.05, got, reason);
  }
  ASSERT_EQ(p, InputPoll::Message);
  EXPECT_EQ(got.sequence, 12U);
  EXPECT_EQ(got.time_s, 3.5);
  EXPECT_EQ(got.verdict, Verdict::Slow);
  EXPECT_EQ(got.reason, VerdictReason::CollisionPredicted);
  EXPECT_EQ(got.speed_scale, 0.4);
  EXPECT_EQ(got.time_to_contact_s, 0.8);
  EXPECT_EQ(got.link, 3);
  EXPECT_FALSE(got.body_part.empty());
}

TEST(DdsMessages, TimeIsWholeSecondsAndNanoseconds) {
  dds_msgs::Time t;
  to_dds_time(1766570000.125, t);
  EXPECT_EQ(t.sec_(), 1766570000);
  EXPECT_EQ(t.nanosec_(), 125'000'000U);
  to_dds_time(2.9999999999, t);  // rounds up into the next second, never to nanosec 1e9
  EXPECT_EQ(t.sec_(), 3);
  EXPECT_EQ(t.nanosec_(), 0U);
  t.nanosec_(1'000'000'000U);
  EXPECT_FALSE(from_dds_time(t).has_value());
}

TEST(DdsMessages, BadMessagesAreRefusedByReason) {
  InboundMessage m;
  dds_msgs::SkeletonFrame frame;
  to_dds(some_frame(), 1, frame);
  ASSERT_FALSE(from_dds(frame, m).has_value());
  dds_msgs::SkeletonFrame nan = frame;
  nan.joints_()[4].y_(std::nan(""));
  EXPECT_EQ(from_dds(nan, m), DatagramRejection::NotFinite);
  dds_msgs::SkeletonFrame sure = frame;
  sure.joints_()[4].confidence_(1.5F);
  EXPECT_EQ(from_dds(sure, m), DatagramRejection::BadField);
  dds_msgs::SkeletonFrame late = frame;
  late.header_().stamp_().nanosec_(1'000'000'000U);
  EXPECT_EQ(from_dds(late, m), DatagramRejection::BadField);
  dds_msgs::SkeletonFrame hidden = nan;  // a missing joint's numbers are not read
  hidden.joints_()[4].missing_(true);
  EXPECT_FALSE(from_dds(hidden, m).has_value());
  EXPECT_TRUE(m.frame.joints[4].missing());

  dds_msgs::JointState state;
  to_dds(JointStateMessage{}, state);
  ASSERT_FALSE(from_dds(state, 1, m).has_value());
  dds_msgs::JointState five = state;
  five.position_().pop_back();
  EXPECT_EQ(from_dds(five, 1, m), DatagramRejection::WrongCount);
  dds_msgs::JointState no_velocity = state;
  no_velocity.velocity_().clear();
  EXPECT_EQ(from_dds(no_velocity, 1, m), DatagramRejection::WrongCount);
  dds_msgs::JointState inf = state;
  inf.velocity_()[2] = INFINITY;
  EXPECT_EQ(from_dds(inf, 1, m), DatagramRejection::NotFinite);

  VerdictMessage v;
  dds_msgs::Verdict verdict;
  MonitorEvent e;
  to_dds(e, verdict);
  ASSERT_FALSE(from_dds(verdict, v).has_value());
  EXPECT_EQ(v.verdict, Verdict::Stop);
  EXPECT_EQ(v.reason, VerdictReason::NoData);
  // `base` with one change, read back.
  const auto read_changed = [&v](dds_msgs::Verdict base, const auto& change) {
    change(base);
    return from_dds(base, v);
  };
  const auto bad = DatagramRejection::BadField;
  EXPECT_EQ(read_changed(verdict, [](dds_msgs::Verdict& d) { d.verdict_(3); }), bad);
  EXPECT_EQ(read_changed(verdict, [](dds_msgs::Verdict& d) { d.reason_("all fine"); }), bad);
  EXPECT_EQ(read_changed(verdict, [](dds_msgs::Verdict& d) { d.speed_scale_(1.5); }), bad);
  // A contact is read as the UDP datagram reads it (check_verdict_message): whole, and only
  // under the reason that reports one.
  dds_msgs::Verdict contact = verdict;
  contact.verdict_(static_cast<std::uint8_t>(Verdict::Slow));
  contact.reason_("collision predicted");
  contact.speed_scale_(0.5);
  contact.time_to_contact_(0.3);
  contact.body_part_("head");
  contact.link_(6);
  ASSERT_FALSE(from_dds(contact, v).has_value());
  EXPECT_EQ(v.link, 6);
  EXPECT_EQ(read_changed(contact, [](dds_msgs::Verdict& d) { d.reason_("no collision predicted"); }), bad);
  EXPECT_EQ(read_changed(contact, [](dds_msgs::Verdict& d) { d.link_(0); }), bad);
  EXPECT_EQ(read_changed(contact, [](dds_msgs::Verdict& d) { d.link_(7); }), bad);
  EXPECT_EQ(read_changed(contact, [](dds_msgs::Verdict& d) { d.body_part_("elbow"); }), bad);
  EXPECT_EQ(read_changed(contact, [](dds_msgs::Verdict& d) { d.time_to_contact_(NAN); }), DatagramRejection::NotFinite);
  EXPECT_EQ(read_changed(verdict, [](dds_msgs::Verdict& d) { d.time_to_contact_(0.3); }), bad);  // a time without a contact
}

}  // namespace
}  // namespace sweepwatch
