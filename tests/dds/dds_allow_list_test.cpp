// The DDS input's sender allow-list (dds/dds_allowed_senders.hpp; the cell's `allow`): its table
// of discovered participants fed by hand, then in one process on loopback an allowed
// participant's samples arriving and a refused one's counted `sender not allowed`, never judged.
// An executable of its own: Fast DDS numbers a process's participants on, and discovery on
// loopback reaches only the first kDdsParticipantsPerHost of them (test_dds uses them all).

#include <gtest/gtest.h>

#include <chrono>
#include <thread>
#include <vector>

#include <fastdds/rtps/builtin/data/ParticipantProxyData.h>

#include "sweepwatch/dds/dds_allowed_senders.hpp"
#include "sweepwatch/dds/dds_transport.hpp"
#include "sweepwatch/live/cell_watch.hpp"
#include "test_support.hpp"

namespace sweepwatch {
namespace {

using eprosima::fastrtps::rtps::Locator_t;

constexpr std::uint32_t kDomain = 159;  // this executable's own: other tests run beside it
constexpr double kDiscovery_s = 20.0;

// The walk's frame `i` from camera 2, stamped now on the shared clock.
SkeletonFrame walk_frame(std::size_t i) {
  SkeletonFrame f = test::cmu_walk().frames[i];
  f.camera_id = 2;
  f.timestamp = shared_clock_now_s();
  return f;
}

// The allow-list's table, fed discoveries by hand: kept are the participants one of whose unicast
// locators (metatraffic or default) holds an allowed address, as long as they are present.
eprosima::fastrtps::rtps::ParticipantProxyData announcing(std::uint8_t id, std::uint32_t metatraffic, std::uint32_t user) {
  eprosima::fastrtps::rtps::ParticipantProxyData p{eprosima::fastrtps::rtps::RTPSParticipantAllocationAttributes{}};
  p.m_guid.guidPrefix.value[0] = id;
  const auto locator = [](std::uint32_t address) {
    Locator_t l;
    l.kind = LOCATOR_KIND_UDPv4;
    l.port = 7412;
    for (int b = 0; b < 4; ++b) l.address[12 + b] = static_cast<eprosima::fastrtps::rtps::octet>(address >> (24 - 8 * b));
    return l;
  };
  p.metatraffic_locators.add_unicast_locator(locator(metatraffic));
  p.default_locators.add_unicast_locator(locator(user));
  return p;
}

void tell(DdsAllowedSenders& senders, const eprosima::fastrtps::rtps::ParticipantProxyData& p,
          eprosima::fastrtps::rtps::ParticipantDiscoveryInfo::DISCOVERY_STATUS status) {
  eprosima::fastrtps::rtps::ParticipantDiscoveryInfo info(p);
  info.status = status;
  senders.on_participant_discovery(nullptr, std::move(info));
}

TEST(DdsAllowedSenders, KeepsOnlyPresentParticipantsThatAnnounceAnAllowedAddress) {
  using Info = eprosima::fastrtps::rtps::ParticipantDiscoveryInfo;
  constexpr std::uint32_t kCamera = 0x0AD60001;   // 10.214.0.1: allowed
  constexpr std::uint32_t kRobot = 0x0AD60003;    // 10.214.0.3: allowed
  constexpr std::uint32_t kStranger = 0x0AD60009; // 10.214.0.9: not
  DdsAllowedSenders senders({kCamera, kRobot});
  const auto by_metatraffic = announcing(1, kCamera, kStranger);
  const auto by_user = announcing(2, kStranger, kRobot);
  const auto stranger = announcing(3, kStranger, kStranger);
  const auto undiscovered = announcing(4, kCamera, kCamera);
  EXPECT_TRUE(senders.announces_allowed(by_metatraffic));
  EXPECT_TRUE(senders.announces_allowed(by_user));
  EXPECT_FALSE(senders.announces_allowed(stranger));
  for (const auto* p : {&by_metatraffic, &by_user, &stranger}) tell(senders, *p, Info::DISCOVERED_PARTICIPANT);
  EXPECT_TRUE(senders.admits(by_metatraffic.m_guid.guidPrefix));
  EXPECT_TRUE(senders.admits(by_user.m_guid.guidPrefix));
  EXPECT_FALSE(senders.admits(stranger.m_guid.guidPrefix));
  EXPECT_FALSE(senders.admits(undiscovered.m_guid.guidPrefix));  // allowed addresses, but never discovered
  // Discovered twice, removed once: gone. Dropped (its lease expired): gone.
  tell(senders, by_metatraffic, Info::DISCOVERED_PARTICIPANT);
  tell(senders, by_metatraffic, Info::REMOVED_PARTICIPANT);
  EXPECT_FALSE(senders.admits(by_metatraffic.m_guid.guidPrefix));
  tell(senders, by_user, Info::DROPPED_PARTICIPANT);
  EXPECT_FALSE(senders.admits(by_user.m_guid.guidPrefix));
  // A participant that changes what it announces is judged again.
  tell(senders, stranger, Info::CHANGED_QOS_PARTICIPANT);
  EXPECT_FALSE(senders.admits(stranger.m_guid.guidPrefix));
  tell(senders, announcing(3, kStranger, kCamera), Info::CHANGED_QOS_PARTICIPANT);
  EXPECT_TRUE(senders.admits(stranger.m_guid.guidPrefix));
  tell(senders, stranger, Info::CHANGED_QOS_PARTICIPANT);
  EXPECT_FALSE(senders.admits(stranger.m_guid.guidPrefix));
  // No list: everyone.
  DdsAllowedSenders open({});
  EXPECT_TRUE(open.admits(undiscovered.m_guid.guidPrefix));
}

constexpr std::uint32_t kLoopback = 0x7F000001;    // where every participant of these tests is
constexpr std::uint32_t kOtherLoopback = 0x7F000002;  // where none is

TEST(DdsAllowedSenders, AnAllowedParticipantsFramesAndJointStatesArrive) {
  DdsLiveInput watch(kDomain, DdsNetwork{}, {kOtherLoopback, kLoopback});
  DdsLiveSender play(kDomain, DdsNetwork{});
  ASSERT_TRUE(play.wait_for_receiver(kDiscovery_s));
  std::this_thread::sleep_for(std::chrono::milliseconds(200));  // the reader's side of the match
  JointStateMessage state;
  state.stamp_s = 1766570000.5;
  ASSERT_TRUE(play.send(state, 1));
  ASSERT_TRUE(play.send(walk_frame(0), 8));
  InboundMessage m;
  double arrival = 0.0;
  DatagramRejection reason = DatagramRejection::BadJson;
  std::vector<InboundKind> arrived;
  for (int i = 0; i < 100 && arrived.size() < 2; ++i) {  // bounded: 10 s
    const InputPoll p = watch.poll(0.1, m, arrival, reason);
    ASSERT_NE(p, InputPoll::Rejected) << to_string(reason);
    if (p == InputPoll::Message) arrived.push_back(m.kind);
  }
  EXPECT_EQ(arrived, (std::vector<InboundKind>{InboundKind::JointState, InboundKind::Skeleton}));
  EXPECT_EQ(m.sequence, 8U);
}

// Frames from a participant the allow-list refuses, beside joint states given to the watch by
// another way: every frame is counted `sender not allowed`, none is judged, and the watch's
// heartbeats say `no data`, never `clear`.
TEST(DdsAllowedSenders, ARefusedParticipantsSamplesAreCountedAndItsFramesNeverGiveClear) {
  test::TempDir dir;
  // A still robot far from the walker: every frame judged would be clear.
  test::write_file(dir / "c.yaml",
                   "sweepwatch_cell: 1\n"
                   "robot:\n  base: {xyz: [5, 5, 0]}\n  tasks:\n    - hold: [0, 0, 0, 0, 0, 0]\n      duration: 100\n"
                   "monitor: {stale_timeout: 0.1, reaction: {resume_after: 0, speed_ramp_up: 100}}\n"
                   "cameras:\n  - id: 2\n    rate: 30\n"
                   "input: dds:159\nallow: [127.0.0.2]\noutputs: [dds:159]\nrobot_state_timeout: 0.5\n");
  const Cell cell = load_cell(dir / "c.yaml");
  ASSERT_EQ(cell.allowed_senders, std::vector<std::uint32_t>{kOtherLoopback});
  const SweptVolume robot = sweep_cell_schedule(cell);
  CellWatch w(cell, robot);
  DdsLiveInput watch(kDomain, DdsNetwork{}, cell.allowed_senders);
  DdsLiveSender play(kDomain, DdsNetwork{});
  ASSERT_TRUE(play.wait_for_receiver(kDiscovery_s));
  std::this_thread::sleep_for(std::chrono::milliseconds(200));
  const double epoch = shared_clock_now_s();
  InboundMessage robot_state;
  robot_state.kind = InboundKind::JointState;
  robot_state.joints.stamp_s = epoch;
  robot_state.sequence = 1;
  EXPECT_EQ(w.on_message(robot_state, epoch), nullptr);  // the clock is known: frames could be judged
  // The walk's frames, in the world (the camera's frame is the world's), through DDS.
  constexpr int kFrames = 10;
  JointStateMessage state;
  state.stamp_s = epoch;
  ASSERT_TRUE(play.send(state, 1));
  for (int i = 0; i < kFrames; ++i) ASSERT_TRUE(play.send(walk_frame(static_cast<std::size_t>(4 * i)), static_cast<std::uint64_t>(i + 1)));
  InboundMessage m;
  double arrival = 0.0;
  DatagramRejection reason = DatagramRejection::BadJson;
  int refused = 0;
  for (int i = 0; i < 100 && refused < kFrames + 1; ++i) {  // bounded: 10 s
    const InputPoll p = watch.poll(0.1, m, arrival, reason);
    ASSERT_NE(p, InputPoll::Message) << "a refused participant's sample was given to the watch";
    if (p != InputPoll::Rejected) continue;
    EXPECT_EQ(reason, DatagramRejection::SenderRefused);
    w.on_rejected(reason);
    ++refused;
  }
  EXPECT_EQ(refused, kFrames + 1);  // the frames and the joint state
  EXPECT_EQ(w.counts().rejected[DatagramRejection::SenderRefused], static_cast<std::uint64_t>(kFrames + 1));
  EXPECT_EQ(w.counts().frames, 0U);
  const MonitorEvent& beat = w.heartbeat(shared_clock_now_s());
  EXPECT_EQ(beat.verdict, Verdict::Stop);
  EXPECT_EQ(beat.reason, VerdictReason::NoData);
}

}  // namespace
}  // namespace sweepwatch
