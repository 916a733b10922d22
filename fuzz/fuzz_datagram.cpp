/// \file
/// libFuzzer harness: the bytes as one datagram a live cell receives (decode_inbound_datagram,
/// net/inbound_datagram.hpp) and one a robot-side adapter receives (decode_verdict_datagram).
/// Neither may throw (both are noexcept: an exception would terminate) and a decoded message must
/// come back the same after encoding it again: a skeleton frame or joint state that survives the
/// decoder is one the sender could have meant, and a verdict that survives it reads back the same
/// from the writer's datagram (VerdictDatagramWriter). ROBUSTNESS.md.

#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string_view>

#include "sweepwatch/net/inbound_datagram.hpp"
#include "sweepwatch/net/skeleton_datagram.hpp"
#include "sweepwatch/net/verdict_datagram.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace sweepwatch;
  const std::string_view bytes(reinterpret_cast<const char*>(data), size);
  InboundMessage m;
  if (!decode_inbound_datagram(bytes, m).has_value()) {
    const std::string again = m.kind == InboundKind::Skeleton ? encode_skeleton_datagram(m.frame, m.sequence)
                                                               : encode_joint_state_datagram(m.joints, m.sequence);
    InboundMessage back;
    if (decode_inbound_datagram(again, back).has_value() || back.kind != m.kind || back.sequence != m.sequence) std::abort();
    if (m.kind == InboundKind::JointState && (back.joints.q != m.joints.q || back.joints.qdot != m.joints.qdot)) std::abort();
    if (m.kind == InboundKind::Skeleton && back.frame.timestamp != m.frame.timestamp) std::abort();
  }
  VerdictMessage v;
  if (!decode_verdict_datagram(bytes, v).has_value()) {
    if (!(v.speed_scale >= 0.0 && v.speed_scale <= 1.0)) std::abort();
    static VerdictDatagramWriter writer;
    VerdictMessage back;
    if (decode_verdict_datagram(writer.write(v), back).has_value() || back.sequence != v.sequence || back.time_s != v.time_s ||
        back.verdict != v.verdict || back.reason != v.reason || back.speed_scale != v.speed_scale ||
        back.time_to_contact_s != v.time_to_contact_s || back.body_part != v.body_part || back.link != v.link)
      std::abort();
  }
  return 0;
}
