#include "sweepwatch/net/verdict_datagram.hpp"

#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

#include "sweepwatch/human/body_part.hpp"
#include "sweepwatch/net/inbound_datagram.hpp"

namespace sweepwatch {
namespace {

MonitorEvent slow_for_a_predicted_contact() {
  MonitorEvent e;
  e.sequence = 17;
  e.time = 2.5;
  e.has_frame = true;
  e.verdict = Verdict::Slow;
  e.reason = VerdictReason::CollisionPredicted;
  e.speed_scale = 0.25;
  e.collision.collision = true;
  e.collision.time = 2.75;
  e.collision.human_label = human_label(2, 3, BodyPart::LHand);
  e.collision.robot_label = 4;  // link 5
  e.time_to_contact_s = 0.25;
  return e;
}

// The datagram (README "Datagrams"), its bytes worked out by hand from the event: the fields in order, the
// contact's three null without one.
TEST(VerdictDatagram, WritesTheVerdictsFieldsAndNothingElse) {
  VerdictDatagramWriter writer;
  VerdictMessage m;
  verdict_message_of(slow_for_a_predicted_contact(), m);
  EXPECT_EQ(writer.write(m),
            R"({"seq":17,"t":2.5,"verdict":"slow","speed_scale":0.25,"reason":"collision predicted","time_to_contact":0.25,"body_part":"l_hand","link":5})");
  MonitorEvent clear;
  clear.sequence = 3;
  clear.time = 0.125;
  clear.verdict = Verdict::Clear;
  clear.reason = VerdictReason::NoCollision;
  clear.speed_scale = 1.0;
  clear.collision.collision = true;  // a collision the reason does not report is no contact
  verdict_message_of(clear, m);
  EXPECT_EQ(writer.write(m),
            R"({"seq":3,"t":0.125,"verdict":"clear","speed_scale":1.0,"reason":"no collision predicted","time_to_contact":null,"body_part":null,"link":null})");
  MonitorEvent unbounded = slow_for_a_predicted_contact();
  unbounded.time_to_contact_s = std::numeric_limits<double>::infinity();  // written null, as the events file writes it
  verdict_message_of(unbounded, m);
  EXPECT_EQ(writer.write(m),
            R"({"seq":17,"t":2.5,"verdict":"slow","speed_scale":0.25,"reason":"collision predicted","time_to_contact":null,"body_part":"l_hand","link":5})");
}

TEST(VerdictDatagram, ReadsBackWhatTheWriterWrites) {
  VerdictDatagramWriter writer;
  VerdictMessage sent;
  verdict_message_of(slow_for_a_predicted_contact(), sent);
  VerdictMessage m;
  ASSERT_FALSE(decode_verdict_datagram(writer.write(sent), m).has_value());
  EXPECT_EQ(m.sequence, 17U);
  EXPECT_EQ(m.time_s, 2.5);
  EXPECT_EQ(m.verdict, Verdict::Slow);
  EXPECT_EQ(m.reason, VerdictReason::CollisionPredicted);
  EXPECT_EQ(m.speed_scale, 0.25);
  EXPECT_EQ(m.time_to_contact_s, 0.25);
  EXPECT_EQ(m.link, 5);
  EXPECT_EQ(m.body_part, "l_hand");
}

TEST(VerdictDatagram, EveryReasonReadsBackAndNoRobotStateIsOne) {
  VerdictDatagramWriter writer;
  for (int r = 0; r < kVerdictReasonCount; ++r) {
    MonitorEvent e;
    e.reason = static_cast<VerdictReason>(r);
    VerdictMessage sent, m;
    verdict_message_of(e, sent);
    ASSERT_FALSE(decode_verdict_datagram(writer.write(sent), m).has_value()) << r;
    EXPECT_EQ(m.reason, e.reason);
    EXPECT_EQ(m.verdict, Verdict::Stop);
    EXPECT_EQ(m.time_to_contact_s, std::numeric_limits<double>::infinity());
    EXPECT_EQ(m.link, 0);
    EXPECT_TRUE(m.body_part.empty());
  }
  EXPECT_STREQ(to_string(VerdictReason::NoRobotState), "no robot state");
}

TEST(VerdictDatagram, TheFuzzSeedIsAVerdictOfTheCurrentFormat) {
  std::ifstream in(std::string(SWEEPWATCH_SOURCE_DIR) + "/fuzz/seeds/datagram/verdict.json");
  std::stringstream text;
  text << in.rdbuf();
  VerdictMessage m;
  ASSERT_FALSE(decode_verdict_datagram(text.str(), m).has_value()) << text.str();
  EXPECT_EQ(m.reason, VerdictReason::CollisionPredicted);
  EXPECT_GT(m.link, 0);
  VerdictDatagramWriter writer;
  EXPECT_EQ(writer.write(m), text.str());  // byte for byte what watch sends
}

TEST(VerdictDatagram, RefusesWhatAnAdapterMustNotActOn) {
  VerdictMessage m;
  const std::string head = R"({"seq":1,"t":0.5,"verdict":"clear","speed_scale":1.0,"reason":"no collision predicted",)";
  const std::string none = R"("time_to_contact":null,"body_part":null,"link":null})";
  ASSERT_FALSE(decode_verdict_datagram(head + none, m).has_value());
  EXPECT_EQ(m.verdict, Verdict::Clear);
  const std::string contact = R"({"seq":1,"t":0.5,"verdict":"slow","speed_scale":0.5,"reason":"collision predicted",)";
  ASSERT_FALSE(decode_verdict_datagram(contact + R"("time_to_contact":0.3,"body_part":"head","link":6})", m).has_value());
  EXPECT_EQ(m.link, 6);
  const auto refused = [&](const std::string& bytes) {
    VerdictMessage r;
    const auto why = decode_verdict_datagram(bytes, r);
    return why ? *why : DatagramRejection::SocketError;  // SocketError: accepted (never a decoder's reason)
  };
  const auto bad = DatagramRejection::BadField;
  EXPECT_EQ(refused(R"({"seq":1,"t":0.5,"verdict":"go","speed_scale":1.0,"reason":"no collision predicted",)" + none), bad);
  EXPECT_EQ(refused(R"({"seq":1,"t":0.5,"verdict":"clear","speed_scale":1.5,"reason":"no collision predicted",)" + none), bad);
  EXPECT_EQ(refused(R"({"seq":1,"t":0.5,"verdict":"clear","speed_scale":1.0,"reason":"fine",)" + none), bad);
  EXPECT_EQ(refused(R"({"seq":-1,"t":0.5,"verdict":"clear","speed_scale":1.0,"reason":"no collision predicted",)" + none), bad);
  EXPECT_EQ(refused(R"({"seq":1,"t":"0.5","verdict":"clear","speed_scale":1.0,"reason":"no collision predicted",)" + none), bad);
  EXPECT_EQ(refused(R"({"seq":1,"t":1e999,"verdict":"clear","speed_scale":1.0,"reason":"no collision predicted",)" + none),
            DatagramRejection::NotFinite);
  EXPECT_EQ(refused(head + R"("time_to_contact":null,"body_part":null})"), bad);                           // a field missing
  EXPECT_EQ(refused(head + R"("time_to_contact":null,"body_part":null,"lnk":null})"), bad);               // one unknown in its place
  EXPECT_EQ(refused(head + R"("time_to_contact":null,"body_part":null,"link":null,"kind":"frame"})"), bad);  // one more
  EXPECT_EQ(refused(R"({"seq":1,"t":0.5,"verdict":"clear"})"), bad);
  EXPECT_EQ(refused(contact + R"("time_to_contact":0.3,"body_part":"elbow","link":2})"), bad);  // no such body part
  EXPECT_EQ(refused(contact + R"("time_to_contact":0.3,"body_part":"head","link":7})"), bad);   // no such link
  EXPECT_EQ(refused(contact + R"("time_to_contact":0.3,"body_part":"head","link":0})"), bad);
  EXPECT_EQ(refused(contact + R"("time_to_contact":0.3,"body_part":"head","link":2.0})"), bad);
  EXPECT_EQ(refused(contact + R"("time_to_contact":0.3,"body_part":"head","link":null})"), bad);  // a contact in part
  EXPECT_EQ(refused(contact + R"("time_to_contact":0.3,"body_part":null,"link":null})"), bad);
  EXPECT_EQ(refused(contact + R"("time_to_contact":"soon","body_part":"head","link":2})"), bad);
  EXPECT_EQ(refused(contact + R"("time_to_contact":-1e999,"body_part":"head","link":2})"), DatagramRejection::NotFinite);
  // A contact the reason does not report (a clear or a no-data verdict naming a link).
  EXPECT_EQ(refused(head + R"("time_to_contact":0.3,"body_part":"head","link":2})"), bad);
  EXPECT_EQ(refused(head + R"("time_to_contact":null,"body_part":"head","link":2})"), bad);
  EXPECT_EQ(refused(head + R"("time_to_contact":null,"body_part":null,"link":null,"link":null})"), DatagramRejection::BadJson);
  EXPECT_EQ(refused("[1,2,3,4,5,6,7,8]"), bad);
  EXPECT_EQ(refused("{"), DatagramRejection::BadJson);
  EXPECT_EQ(refused(std::string(kMaxDatagramBytes + 1, ' ')), DatagramRejection::Oversize);
  // The whole event line (what the datagram was before the compact message) is refused, not half read.
  EXPECT_EQ(refused(R"({"seq":1,"t":0.5,"kind":"tick","camera":0,"verdict":"stop","speed_scale":0.0,"reason":"no data","accepted":false,"since_accepted":null,"collision":null})"),
            bad);
}

}  // namespace
}  // namespace sweepwatch
