#include "sweepwatch/eval/run_outcome.hpp"

#include <string>

#include <gtest/gtest.h>

namespace sweepwatch {
namespace {

TEST(RunOutcome, WithATrueContact) {
  // A stop for a predicted collision before the contact at 2.0 s.
  EXPECT_EQ(classify_run({.first_contact_s = 2.0, .first_stop_s = 1.5, .stop_in_force_at_contact = true}), RunOutcome::PredictedInTime);
  EXPECT_EQ(classify_run({.first_contact_s = 2.0, .first_stop_s = 1.999, .stop_in_force_at_contact = false}),
            RunOutcome::PredictedInTime);  // that stop need not still hold at the contact
  // No predicted stop before it, but a (no data) stop in force at the contact.
  EXPECT_EQ(classify_run({.first_contact_s = 2.0, .first_stop_s = std::nullopt, .stop_in_force_at_contact = true}),
            RunOutcome::StoppedBlind);
  EXPECT_EQ(classify_run({.first_contact_s = 2.0, .first_stop_s = 2.3, .stop_in_force_at_contact = true}), RunOutcome::StoppedBlind);
  // Neither.
  EXPECT_EQ(classify_run({.first_contact_s = 2.0, .first_stop_s = std::nullopt, .stop_in_force_at_contact = false}), RunOutcome::Missed);
  EXPECT_EQ(classify_run({.first_contact_s = 2.0, .first_stop_s = 2.3, .stop_in_force_at_contact = false}), RunOutcome::Missed);
}

TEST(RunOutcome, AStopAtTheMomentOfContactIsNotInTime) {
  EXPECT_EQ(classify_run({.first_contact_s = 2.0, .first_stop_s = 2.0, .stop_in_force_at_contact = false}), RunOutcome::Missed);
  EXPECT_EQ(classify_run({.first_contact_s = 2.0, .first_stop_s = 2.0, .stop_in_force_at_contact = true}), RunOutcome::StoppedBlind);
  EXPECT_EQ(classify_run({.first_contact_s = 0.0, .first_stop_s = 0.0, .stop_in_force_at_contact = false}), RunOutcome::Missed);
}

TEST(RunOutcome, WithoutATrueContact) {
  EXPECT_EQ(classify_run({.first_contact_s = std::nullopt, .first_stop_s = std::nullopt, .stop_in_force_at_contact = false}),
            RunOutcome::Clear);
  EXPECT_EQ(classify_run({.first_contact_s = std::nullopt, .first_stop_s = 4.2, .stop_in_force_at_contact = false}), RunOutcome::FalseAlarm);
  // Without a contact a stop "in force at contact" means nothing: only a predicted stop is an alarm.
  EXPECT_EQ(classify_run({.first_contact_s = std::nullopt, .first_stop_s = std::nullopt, .stop_in_force_at_contact = true}),
            RunOutcome::Clear);
}

TEST(RunOutcome, NamesAreTheDemosOutcomeColumn) {
  EXPECT_EQ(std::string(to_string(RunOutcome::PredictedInTime)), "collision predicted in time");
  EXPECT_EQ(std::string(to_string(RunOutcome::StoppedBlind)), "stopped blind: a no-data stop in force at contact");
  EXPECT_EQ(std::string(to_string(RunOutcome::Missed)), "MISSED: no stop before contact");
  EXPECT_EQ(std::string(to_string(RunOutcome::Clear)), "clear, as it should be");
  EXPECT_EQ(std::string(to_string(RunOutcome::FalseAlarm)), "false alarm: stop without contact");
}

}  // namespace
}  // namespace sweepwatch
