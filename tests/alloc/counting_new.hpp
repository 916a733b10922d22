#pragma once
// Global operator new, counted (counting_new.cpp replaces it for the whole test program).

#include <cstddef>

namespace sweepwatch::test {

/// Calls of any global operator new so far, on any thread.
std::size_t allocation_count() noexcept;

}  // namespace sweepwatch::test
