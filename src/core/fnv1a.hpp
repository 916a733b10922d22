#pragma once
// Private helper: FNV-1a, 64 bit (offset basis 0xcbf29ce484222325, prime 0x100000001b3), the one
// hash of the robot sweep cache's checksum and keys (trajectory, geometry). Not cryptographic:
// it finds corruption and mismatched inputs, not tampering.

#include <cstddef>
#include <cstdint>

namespace sweepwatch::detail {

inline constexpr std::uint64_t kFnv1aOffsetBasis = 0xcbf29ce484222325ULL;

/// `h` continued over the `n` bytes at `data` (start with the offset basis).
[[nodiscard]] inline std::uint64_t fnv1a(const void* data, std::size_t n, std::uint64_t h = kFnv1aOffsetBasis) noexcept {
  const auto* bytes = static_cast<const unsigned char*>(data);
  for (std::size_t i = 0; i < n; ++i) {
    h ^= bytes[i];
    h *= 0x100000001b3ULL;
  }
  return h;
}

}  // namespace sweepwatch::detail
