#include "sweepwatch/net/inbound_datagram.hpp"

#include <gtest/gtest.h>

#include <string>

#include "sweepwatch/net/joint_state_message.hpp"
#include "sweepwatch/net/skeleton_datagram.hpp"
#include "test_support.hpp"

namespace sweepwatch {
namespace {

const std::string kNull17 = "null,null,null,null,null,null,null,null,null,null,null,null,null,null,null,null,null";

std::optional<DatagramRejection> decode(const std::string& bytes) {
  InboundMessage m;
  return decode_inbound_datagram(bytes, m);
}

// A skeleton datagram written by hand: `first` is the first joint's text, the other 17 are null.
std::string skeleton(const std::string& first, const std::string& extra = ",\"seq\":1") {
  return "{\"t\":1.5,\"camera\":2,\"person\":0,\"joints\":[" + first + "," + kNull17 + "]" + extra + "}";
}

TEST(InboundDatagram, SkeletonRoundTripsTheRecordedFrameExactly) {
  const Recording r = test::cmu_walk();
  SkeletonFrame f = r.frames[5];
  f.camera_id = 3;
  f.person_id = 1;
  f.timestamp = 1766570000.123456;
  f.clear(Joint::LWrist);
  f[Joint::Neck].confidence = 0.7F;
  InboundMessage m;
  ASSERT_FALSE(decode_inbound_datagram(encode_skeleton_datagram(f, 42), m).has_value());
  EXPECT_EQ(m.kind, InboundKind::Skeleton);
  EXPECT_EQ(m.sequence, 42U);
  EXPECT_EQ(m.frame.timestamp, f.timestamp);
  EXPECT_EQ(m.frame.camera_id, 3U);
  EXPECT_EQ(m.frame.person_id, 1U);
  for (Joint j : kAllJoints) {
    ASSERT_EQ(m.frame[j].status, f[j].status);
    if (f[j].present()) {
      ASSERT_EQ(m.frame[j].position, f[j].position);
    }
    ASSERT_EQ(m.frame[j].confidence, f[j].confidence);
  }
}

TEST(InboundDatagram, JointStateRoundTripsExactly) {
  JointStateMessage s;
  s.stamp_s = 1766570000.5;
  s.q << 0.1, -1.2, 2.3, -0.4, 1e-9, 3.14159;
  s.qdot << 0.0, 0.5, -0.25, 1.0 / 3.0, 0.0, -2.0;
  InboundMessage m;
  ASSERT_FALSE(decode_inbound_datagram(encode_joint_state_datagram(s, 7), m).has_value());
  EXPECT_EQ(m.kind, InboundKind::JointState);
  EXPECT_EQ(m.sequence, 7U);
  EXPECT_EQ(m.joints.stamp_s, s.stamp_s);
  EXPECT_EQ(m.joints.q, s.q);
  EXPECT_EQ(m.joints.qdot, s.qdot);
}

TEST(InboundDatagram, JointNamesRoundTripAndBadOnesGetTheirReason) {
  JointStateMessage s;
  s.q << 1, 2, 3, 4, 5, 6;
  const char* names[] = {"elbow_joint", "a", "b", "c", "d", "wrist_3_joint"};
  for (std::size_t i = 0; i < kRobotDof; ++i) ASSERT_TRUE(s.names[i].assign(names[i]));
  s.named = true;
  InboundMessage m;
  ASSERT_FALSE(decode_inbound_datagram(encode_joint_state_datagram(s, 1), m).has_value());
  ASSERT_TRUE(m.joints.named);
  for (std::size_t i = 0; i < kRobotDof; ++i) EXPECT_EQ(m.joints.names[i].view(), names[i]);
  // Without names: in the robot's order.
  ASSERT_FALSE(decode_inbound_datagram("{\"t\":1,\"seq\":1,\"positions\":[1,2,3,4,5,6],\"velocities\":[0,0,0,0,0,0]}", m).has_value());
  EXPECT_FALSE(m.joints.named);
  const std::string state = "{\"t\":1,\"seq\":1,\"positions\":[1,2,3,4,5,6],\"velocities\":[0,0,0,0,0,0],\"names\":";
  using R = DatagramRejection;
  EXPECT_EQ(decode(state + "[\"a\",\"b\",\"c\",\"d\",\"e\"]}"), R::WrongCount);
  EXPECT_EQ(decode(state + "[\"a\",\"b\",\"c\",\"d\",\"e\",6]}"), R::BadField);
  EXPECT_EQ(decode(state + "\"abcdef\"}"), R::BadField);
  const std::string longest(JointName::kMaxBytes, 'x');
  EXPECT_FALSE(decode(state + "[\"a\",\"b\",\"c\",\"d\",\"e\",\"" + longest + "\"]}").has_value());
  EXPECT_EQ(decode(state + "[\"a\",\"b\",\"c\",\"d\",\"e\",\"" + longest + "x\"]}"), R::BadField);
}

TEST(InboundDatagram, HandWrittenSkeletonIsAccepted) {
  InboundMessage m;
  ASSERT_FALSE(decode_inbound_datagram(skeleton("[0.5,1,2,0.9]"), m).has_value());
  EXPECT_EQ(m.frame[Joint::Nose].position, Eigen::Vector3d(0.5, 1, 2));
  EXPECT_TRUE(m.frame[Joint::Neck].missing());
}

TEST(InboundDatagram, EachKindOfBadDatagramGetsItsReason) {
  using R = DatagramRejection;
  EXPECT_EQ(decode("{\"t\":1,"), R::BadJson);
  EXPECT_EQ(decode(""), R::BadJson);
  EXPECT_EQ(decode(skeleton("[0.5,1,2,0.9]", ",\"seq\":1,\"seq\":2")), R::BadJson);  // a key twice
  EXPECT_EQ(decode(skeleton("[NaN,1,2,0.9]")), R::NotFinite);
  EXPECT_EQ(decode(skeleton("[0.5,-Infinity,2,0.9]")), R::NotFinite);
  EXPECT_EQ(decode(skeleton("[0.5,1,1e999,0.9]")), R::NotFinite);
  EXPECT_EQ(decode("{\"t\":1.5,\"camera\":0,\"joints\":[" + kNull17 + "],\"seq\":1}"), R::WrongCount);
  EXPECT_EQ(decode(skeleton("[0.5,1,2]")), R::WrongCount);
  EXPECT_EQ(decode(skeleton("[0.5,1,2,1.5]")), R::BadField);  // confidence outside [0, 1]
  EXPECT_EQ(decode(skeleton("null", "")), R::BadField);        // no sequence number
  EXPECT_EQ(decode(skeleton("null", ",\"seq\":-1")), R::BadField);
  EXPECT_EQ(decode("[1,2,3]"), R::BadField);
  EXPECT_EQ(decode("{\"t\":1,\"seq\":1}"), R::UnknownKind);
  EXPECT_EQ(decode("{\"t\":1,\"seq\":1,\"positions\":[1,2,3,4,5],\"velocities\":[0,0,0,0,0,0]}"), R::WrongCount);
  EXPECT_EQ(decode("{\"t\":1,\"seq\":1,\"positions\":[1,2,3,4,5,6]}"), R::BadField);  // velocities missing
  EXPECT_EQ(decode("{\"t\":1,\"seq\":1,\"positions\":[1,2,3,4,5,\"6\"],\"velocities\":[0,0,0,0,0,0]}"), R::BadField);
  EXPECT_EQ(decode(std::string(kMaxDatagramBytes + 1, ' ')), R::Oversize);
}

TEST(InboundDatagram, NestingIsRefusedBeforeParsingButBracketsInStringsDoNotCount) {
  EXPECT_EQ(decode(std::string(100000, '[')), DatagramRejection::Oversize);
  EXPECT_EQ(decode(std::string(kMaxDatagramNesting + 1, '[') + std::string(kMaxDatagramNesting + 1, ']')), DatagramRejection::TooDeep);
  EXPECT_EQ(decode("{\"t\":1,\"x\":[[[[1]]]],\"seq\":1}"), DatagramRejection::TooDeep);
  // Four levels (the limit) inside the text of a string are no nesting: the datagram is a frame.
  EXPECT_FALSE(decode(skeleton("[0.5,1,2,0.9]", ",\"seq\":1,\"note\":\"[[[[[{{{{\\\"\"")).has_value());
}

TEST(InboundDatagram, AllThe256ByteValuesAloneAndTruncationsOfAValidDatagramNeverThrow) {
  const std::string valid = skeleton("[0.5,1,2,0.9]");
  for (std::size_t n = 0; n < valid.size(); ++n) EXPECT_TRUE(decode(valid.substr(0, n)).has_value()) << n;
  for (int c = 0; c < 256; ++c) EXPECT_TRUE(decode(std::string(1, static_cast<char>(c))).has_value());
}

}  // namespace
}  // namespace sweepwatch
