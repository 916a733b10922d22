#include "sweepwatch/net/skeleton_datagram.hpp"

#include <gtest/gtest.h>

#include <string>

#include <nlohmann/json.hpp>

#include "sweepwatch/net/inbound_datagram.hpp"
#include "test_support.hpp"

namespace sweepwatch {
namespace {

// The datagram as README "Datagrams" gives it, built here key by key and dumped by nlohmann:
// {"t", "camera", "person", "joints": [null or [x, y, z, confidence]] × 18, "seq"}. The
// confidences below are exact in a float, so their double is their shortest decimal form too.
std::string datagram_by_hand(const SkeletonFrame& f, std::uint64_t sequence) {
  nlohmann::ordered_json joints = nlohmann::ordered_json::array();
  for (Joint j : kAllJoints) {
    if (f[j].missing()) {
      joints.push_back(nullptr);
      continue;
    }
    joints.push_back({f[j].position.x(), f[j].position.y(), f[j].position.z(), static_cast<double>(f[j].confidence)});
  }
  nlohmann::ordered_json d;
  d["t"] = f.timestamp;
  d["camera"] = f.camera_id;
  d["person"] = f.person_id;
  d["joints"] = joints;
  d["seq"] = sequence;
  return d.dump();
}

// One writer kept over frames whose joints come and go, whose camera, person and sequence
// change: every datagram is exactly the one built afresh, and reads back as its frame.
TEST(SkeletonDatagram, AWriterKeptOverFramesWritesEachAsAFreshDocumentDumpsIt) {
  const Recording r = test::cmu_walk();
  ASSERT_GE(r.frames.size(), 40U);
  SkeletonDatagramWriter writer;
  for (std::size_t i = 0; i < 40; ++i) {
    SkeletonFrame f = r.frames[i];
    f.timestamp = 1766570000.0 + 0.033 * static_cast<double>(i);
    f.camera_id = static_cast<std::uint32_t>(i % 3);
    f.person_id = static_cast<std::uint32_t>(i % 2);
    for (Joint j : kAllJoints)
      if (f[j].present()) f[j].confidence = (index(j) + i) % 4 == 0 ? 0.5F : 1.0F;
    if (i % 3 == 1) f.clear(static_cast<Joint>(i % kJointCount));          // missing in this frame only
    if (i >= 10 && i < 20) f.clear(Joint::LWrist);                           // missing for a while
    if (i == 30)
      for (Joint j : kAllJoints) f.clear(j);                                 // nobody seen
    const std::uint64_t sequence = i == 25 ? 18446744073709551615ULL : i + 1;
    const std::string_view written = writer.write(f, sequence);
    ASSERT_EQ(written, datagram_by_hand(f, sequence)) << "frame " << i;
    ASSERT_EQ(encode_skeleton_datagram(f, sequence), written) << "frame " << i;
    InboundMessage m;
    ASSERT_FALSE(decode_inbound_datagram(written, m).has_value()) << "frame " << i;
    EXPECT_EQ(m.sequence, sequence);
    EXPECT_EQ(m.frame.timestamp, f.timestamp);
    for (Joint j : kAllJoints) {
      ASSERT_EQ(m.frame[j].missing(), f[j].missing()) << "frame " << i << ", joint " << index(j);
      if (f[j].present()) {
        ASSERT_EQ(m.frame[j].position, f[j].position);
      }
    }
  }
}

}  // namespace
}  // namespace sweepwatch
