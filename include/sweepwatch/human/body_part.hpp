#pragma once
/// \file
/// Body parts named in collision reports, and the label encoding of human curve segments.

#include <cstdint>
#include <string_view>

namespace sweepwatch {

enum class BodyPart : std::uint8_t {
  Head = 0,
  Torso,
  RUpperArm,
  RForearm,
  RHand,
  LUpperArm,
  LForearm,
  LHand,
  RThigh,
  RShin,
  RFoot,
  LThigh,
  LShin,
  LFoot,
};

inline constexpr std::size_t kBodyPartCount = 14;

/// snake_case name, e.g. "r_forearm".
std::string_view body_part_name(BodyPart p) noexcept;

/// The label a human curve segment carries into the sweep: curve index, segment index within the
/// curve and body part, packed into 32 bits (curve << 16 | segment << 8 | part).
constexpr std::uint32_t human_label(std::uint32_t curve, std::uint32_t segment, BodyPart part) noexcept {
  return (curve << 16) | ((segment & 0xFFU) << 8) | static_cast<std::uint32_t>(part);
}
constexpr std::uint32_t label_curve(std::uint32_t label) noexcept { return label >> 16; }
constexpr std::uint32_t label_segment(std::uint32_t label) noexcept { return (label >> 8) & 0xFFU; }
constexpr BodyPart label_body_part(std::uint32_t label) noexcept { return static_cast<BodyPart>(label & 0xFFU); }

}  // namespace sweepwatch
