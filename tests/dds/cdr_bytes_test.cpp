// The serialised bytes of each ROS 2-shaped DDS type against bytes worked out by hand from the
// CDR rules (OMG DDS-XTypes 1.3, 7.4.3 "XCDR version 1" / CORBA CDR, as ROS 2 Humble's Fast DDS
// writes them) and the ROS 2 Humble message definitions (idl/, ros2/sweepwatch_msgs):
//   - 4-byte encapsulation header: 0x00 0x01 (CDR_LE), options 0x00 0x00;
//   - little endian; every primitive aligned to its own size (8 for a float64 or uint64), the
//     offset counted from the first byte after the header; padding bytes are zero;
//   - a string: uint32 length counting the terminating NUL, the characters, the NUL;
//   - a sequence: uint32 element count, then the elements; a fixed array: the elements only;
//   - a boolean and an octet: one byte.
// The expected arrays are literals here; the code under test only serialises.

#include <gtest/gtest.h>

#include <cstdint>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <fastdds/rtps/common/SerializedPayload.h>
#include <sensor_msgs/msg/JointState_PubSubTypes.h>
#include <std_msgs/msg/Bool_PubSubTypes.h>
#include <std_msgs/msg/Float64_PubSubTypes.h>
#include <std_msgs/msg/Header_PubSubTypes.h>
#include <sweepwatch_msgs/msg/SkeletonFrame_PubSubTypes.h>
#include <sweepwatch_msgs/msg/Verdict_PubSubTypes.h>

#include "sweepwatch/monitor/monitor.hpp"

namespace sweepwatch {
namespace {

using Bytes = std::vector<std::uint8_t>;

template <typename PubSubType, typename Message>
Bytes serialise(Message& m) {
  PubSubType type;
  eprosima::fastrtps::rtps::SerializedPayload_t payload(type.getSerializedSizeProvider(&m)());
  EXPECT_TRUE(type.serialize(&m, &payload));
  return Bytes(payload.data, payload.data + payload.length);
}

Bytes cat(std::initializer_list<Bytes> parts) {
  Bytes all;
  for (const Bytes& p : parts) all.insert(all.end(), p.begin(), p.end());
  return all;
}

const Bytes kEncapsulation{0x00, 0x01, 0x00, 0x00};

TEST(CdrBytes, TypeNamesAreRos2s) {
  EXPECT_STREQ(std_msgs::msg::dds_::Bool_PubSubType().getName(), "std_msgs::msg::dds_::Bool_");
  EXPECT_STREQ(std_msgs::msg::dds_::Float64_PubSubType().getName(), "std_msgs::msg::dds_::Float64_");
  EXPECT_STREQ(std_msgs::msg::dds_::Header_PubSubType().getName(), "std_msgs::msg::dds_::Header_");
  EXPECT_STREQ(sensor_msgs::msg::dds_::JointState_PubSubType().getName(), "sensor_msgs::msg::dds_::JointState_");
  EXPECT_STREQ(sweepwatch_msgs::msg::dds_::SkeletonFrame_PubSubType().getName(), "sweepwatch_msgs::msg::dds_::SkeletonFrame_");
  EXPECT_STREQ(sweepwatch_msgs::msg::dds_::Verdict_PubSubType().getName(), "sweepwatch_msgs::msg::dds_::Verdict_");
}

TEST(CdrBytes, StdMsgsBool) {
  std_msgs::msg::dds_::Bool_ m;
  m.data_(true);
  EXPECT_EQ((serialise<std_msgs::msg::dds_::Bool_PubSubType>(m)), cat({kEncapsulation, {0x01}}));
}

TEST(CdrBytes, StdMsgsFloat64) {
  std_msgs::msg::dds_::Float64_ m;
  m.data_(1.5);  // 0x3FF8000000000000
  EXPECT_EQ((serialise<std_msgs::msg::dds_::Float64_PubSubType>(m)),
            cat({kEncapsulation, {0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0xF8, 0x3F}}));
}

TEST(CdrBytes, StdMsgsHeader) {
  std_msgs::msg::dds_::Header_ m;
  m.stamp_().sec_(0x12345678);
  m.stamp_().nanosec_(999'999'999);  // 0x3B9AC9FF
  m.frame_id_("camera_0");
  const Bytes expected = cat({kEncapsulation,
                              {0x78, 0x56, 0x34, 0x12},                           // 0: stamp.sec
                              {0xFF, 0xC9, 0x9A, 0x3B},                           // 4: stamp.nanosec
                              {0x09, 0x00, 0x00, 0x00},                           // 8: frame_id length 8 + NUL
                              {'c', 'a', 'm', 'e', 'r', 'a', '_', '0', 0x00}});  // 12..20
  EXPECT_EQ((serialise<std_msgs::msg::dds_::Header_PubSubType>(m)), expected);
}

TEST(CdrBytes, SensorMsgsJointState) {
  sensor_msgs::msg::dds_::JointState_ m;
  m.header_().stamp_().sec_(2);
  m.header_().stamp_().nanosec_(500'000'000);  // 0x1DCD6500
  m.header_().frame_id_("");
  m.name_({"a", "bc"});
  m.position_({0.5});
  m.velocity_({1.0, -2.0});
  const Bytes expected = cat({kEncapsulation,
                              {0x02, 0x00, 0x00, 0x00},                          // 0: header.stamp.sec
                              {0x00, 0x65, 0xCD, 0x1D},                          // 4: header.stamp.nanosec
                              {0x01, 0x00, 0x00, 0x00, 0x00},                    // 8: frame_id "" (length 1, NUL)
                              {0x00, 0x00, 0x00},                                // 13: pad to 16
                              {0x02, 0x00, 0x00, 0x00},                          // 16: name: 2 strings
                              {0x02, 0x00, 0x00, 0x00, 'a', 0x00},               // 20: "a"
                              {0x00, 0x00},                                      // 26: pad to 28
                              {0x03, 0x00, 0x00, 0x00, 'b', 'c', 0x00},          // 28: "bc"
                              {0x00},                                            // 35: pad to 36
                              {0x01, 0x00, 0x00, 0x00},                          // 36: position: 1 double
                              {0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0xE0, 0x3F},  // 40: 0.5
                              {0x02, 0x00, 0x00, 0x00},                          // 48: velocity: 2 doubles
                              {0x00, 0x00, 0x00, 0x00},                          // 52: pad to 56
                              {0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0xF0, 0x3F},  // 56: 1.0
                              {0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0xC0},  // 64: -2.0
                              {0x00, 0x00, 0x00, 0x00}});                        // 72: effort: empty
  EXPECT_EQ((serialise<sensor_msgs::msg::dds_::JointState_PubSubType>(m)), expected);
}

TEST(CdrBytes, SweepwatchVerdict) {
  sweepwatch_msgs::msg::dds_::Verdict_ m;
  m.sequence_(7);
  m.time_(2.25);  // 0x4002000000000000
  m.verdict_(2);  // STOP
  m.reason_("collision predicted");
  m.speed_scale_(0.0);
  m.time_to_contact_(0.75);  // 0x3FE8000000000000
  m.body_part_("head");
  m.link_(3);
  const Bytes expected = cat({kEncapsulation,
                              {0x07, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00},  // 0: sequence
                              {0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x02, 0x40},  // 8: time
                              {0x02},                                            // 16: verdict
                              {0x00, 0x00, 0x00},                                // 17: pad to 20
                              {0x14, 0x00, 0x00, 0x00},                          // 20: reason length 19 + NUL
                              {'c', 'o', 'l', 'l', 'i', 's', 'i', 'o', 'n', ' ', 'p', 'r', 'e', 'd', 'i', 'c', 't', 'e', 'd', 0x00},
                              {0x00, 0x00, 0x00, 0x00},                          // 44: pad to 48
                              {0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00},  // 48: speed_scale
                              {0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0xE8, 0x3F},  // 56: time_to_contact
                              {0x05, 0x00, 0x00, 0x00, 'h', 'e', 'a', 'd', 0x00},  // 64: body_part
                              {0x00, 0x00, 0x00},                                // 73: pad to 76
                              {0x03, 0x00, 0x00, 0x00}});                        // 76: link
  EXPECT_EQ((serialise<sweepwatch_msgs::msg::dds_::Verdict_PubSubType>(m)), expected);
}

TEST(CdrBytes, SweepwatchSkeletonFrame) {
  sweepwatch_msgs::msg::dds_::SkeletonFrame_ m;
  m.header_().stamp_().sec_(3);
  m.header_().stamp_().nanosec_(0);
  m.header_().frame_id_("camera_0");
  m.camera_(1);
  m.person_(0);
  m.sequence_(9);
  m.joints_()[0].x_(0.5);
  m.joints_()[0].y_(-0.25);  // 0xBFD0000000000000
  m.joints_()[0].z_(1.0);
  m.joints_()[0].confidence_(0.75F);  // 0x3F400000
  m.joints_()[0].missing_(false);
  for (std::size_t i = 1; i < 18; ++i) m.joints_()[i].missing_(true);  // x, y, z, confidence 0
  Bytes expected = cat({kEncapsulation,
                        {0x03, 0x00, 0x00, 0x00},                                         // 0: stamp.sec
                        {0x00, 0x00, 0x00, 0x00},                                         // 4: stamp.nanosec
                        {0x09, 0x00, 0x00, 0x00, 'c', 'a', 'm', 'e', 'r', 'a', '_', '0', 0x00},  // 8: frame_id
                        {0x00, 0x00, 0x00},                                               // 21: pad to 24
                        {0x01, 0x00, 0x00, 0x00},                                         // 24: camera
                        {0x00, 0x00, 0x00, 0x00},                                         // 28: person
                        {0x09, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00},                 // 32: sequence
                        {0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0xE0, 0x3F},                 // 40: joints[0].x
                        {0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0xD0, 0xBF},                 // 48: .y
                        {0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0xF0, 0x3F},                 // 56: .z
                        {0x00, 0x00, 0x40, 0x3F},                                         // 64: .confidence
                        {0x00}});                                                         // 68: .missing
  // Joints 1..17, each at a multiple of 8 (its x): 3 bytes of padding before it, then x, y, z
  // (24 zero bytes), confidence (4 zero bytes), missing = 1.
  const Bytes missing_joint = cat({{0x00, 0x00, 0x00}, Bytes(24 + 4, 0x00), {0x01}});
  for (int i = 1; i < 18; ++i) expected = cat({expected, missing_joint});
  ASSERT_EQ(expected.size(), 4U + 40U + 17U * 32U + 29U);  // the last joint ends at 613
  EXPECT_EQ((serialise<sweepwatch_msgs::msg::dds_::SkeletonFrame_PubSubType>(m)), expected);
}

// The ROS 2 package is built by ROS 2 users, not here, so its Verdict.msg is text to them: the
// `reason` field's comment must name every reason the monitor can give, as the events say it.
TEST(Ros2Package, TheVerdictMessageNamesEveryReason) {
  std::ifstream in(std::string(SWEEPWATCH_DATA_DIR) + "/../ros2/sweepwatch_msgs/msg/Verdict.msg");
  ASSERT_TRUE(in) << "ros2/sweepwatch_msgs/msg/Verdict.msg";
  std::stringstream text;
  text << in.rdbuf();
  std::string comments;  // the comment lines joined, so a reason may wrap
  std::string line;
  while (std::getline(text, line))
    if (line.starts_with("# ")) comments += line.substr(2) + " ";
  for (int r = 0; r < kVerdictReasonCount; ++r) {
    const std::string quoted = std::string("\"") + to_string(static_cast<VerdictReason>(r)) + "\"";
    EXPECT_NE(comments.find(quoted), std::string::npos) << quoted;
  }
}

}  // namespace
}  // namespace sweepwatch
