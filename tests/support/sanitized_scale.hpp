#pragma once

// How much of a costly randomised or sampled oracle test runs. The Release suite (the README's
// test command) runs all of it; the sanitizer job (scripts/test_sanitized.sh) runs the same code
// several times slower, to find memory and undefined-behaviour errors rather than to widen the
// oracle's sample, so it runs a stated part (ROBUSTNESS.md).

namespace sweepwatch::test {

#ifdef SWEEPWATCH_TESTS_SANITIZED
inline constexpr bool kSanitized = true;
#else
inline constexpr bool kSanitized = false;
#endif

/// `release` in the Release suite, `sanitized` under the sanitizers.
constexpr int scaled(int release, int sanitized) noexcept { return kSanitized ? sanitized : release; }

}  // namespace sweepwatch::test
