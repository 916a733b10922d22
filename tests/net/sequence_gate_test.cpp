#include "sweepwatch/net/sequence_gate.hpp"

#include <gtest/gtest.h>

namespace sweepwatch {
namespace {

TEST(SequenceGate, RepeatsAndReorderingsAreRefusedPerSource) {
  SequenceGate g;
  EXPECT_FALSE(g.admit(1, 10).has_value());
  EXPECT_FALSE(g.admit(2, 3).has_value());  // another source keeps its own order
  EXPECT_EQ(g.admit(1, 10), DatagramRejection::RepeatedSequence);
  EXPECT_EQ(g.admit(1, 9), DatagramRejection::ReorderedSequence);
  EXPECT_FALSE(g.admit(1, 12).has_value());  // a gap is a loss, not a fault
  EXPECT_EQ(g.admit(1, 11), DatagramRejection::ReorderedSequence);
  EXPECT_FALSE(g.admit(2, 4).has_value());
}

TEST(SequenceGate, TheNumbersASourceSkippedAreCounted) {
  SequenceGate g;
  EXPECT_FALSE(g.admit(1, 10).has_value());  // a source's first number skips nothing
  EXPECT_FALSE(g.admit(1, 11).has_value());
  EXPECT_EQ(g.skipped(), 0U);
  EXPECT_FALSE(g.admit(1, 14).has_value());  // 12, 13
  EXPECT_FALSE(g.admit(2, 1).has_value());
  EXPECT_FALSE(g.admit(2, 3).has_value());  // 2
  EXPECT_EQ(g.admit(1, 12), DatagramRejection::ReorderedSequence);  // late: still counted as skipped
  EXPECT_EQ(g.skipped(), 3U);
  EXPECT_FALSE(g.admit(1, 14 + SequenceGate::kRestartGap + 1).has_value());  // a new start, not a loss
  EXPECT_EQ(g.skipped(), 3U);
}

TEST(SequenceGate, ASenderThatStartsAgainIsAcceptedFromItsNewNumbers) {
  SequenceGate g;
  EXPECT_FALSE(g.admit(1, 5000).has_value());
  EXPECT_EQ(g.admit(1, 5000 - SequenceGate::kRestartGap), DatagramRejection::ReorderedSequence);
  EXPECT_FALSE(g.admit(1, 0).has_value());  // more than the gap below: a restart
  EXPECT_FALSE(g.admit(1, 1).has_value());
}

TEST(SequenceGate, TheTableOfSourcesIsBounded) {
  SequenceGate g;
  for (std::uint64_t s = 0; s < SequenceGate::kCapacity; ++s) ASSERT_FALSE(g.admit(s, 0).has_value());
  EXPECT_EQ(g.admit(SequenceGate::kCapacity, 0), DatagramRejection::TooManySources);
  EXPECT_FALSE(g.admit(0, 1).has_value());  // the known sources go on
  EXPECT_EQ(g.sources(), SequenceGate::kCapacity);
}

}  // namespace
}  // namespace sweepwatch
