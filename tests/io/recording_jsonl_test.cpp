#include "sweepwatch/io/recording_jsonl.hpp"

#include <gtest/gtest.h>

#include "sweepwatch/core/input_error.hpp"
#include "test_support.hpp"

namespace sweepwatch {
namespace {

const std::string kNulls18 = "null,null,null,null,null,null,null,null,null,null,null,null,null,null,null,null,null,null";

std::string recording_error(const std::string& text) {
  test::TempDir dir;
  test::write_file(dir / "r.jsonl", text);
  try {
    read_recording_jsonl(dir / "r.jsonl");
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

std::string line(double t, const std::string& joints = kNulls18) {
  std::ostringstream s;
  s << "{\"t\":" << t << ",\"camera\":0,\"joints\":[" << joints << "]}\n";
  return s.str();
}

TEST(RecordingJsonl, RealFramesRoundTripExactly) {
  test::TempDir dir;
  Recording r = test::cmu_walk();
  r.frames[3].clear(Joint::LWrist);
  r.frames[3][Joint::Neck].confidence = 0.8F;
  write_recording_jsonl(r, dir / "walk.jsonl");
  const Recording back = read_recording_jsonl(dir / "walk.jsonl");
  ASSERT_EQ(back.frames.size(), r.frames.size());
  for (std::size_t i = 0; i < r.frames.size(); ++i) {
    ASSERT_EQ(back.frames[i].timestamp, r.frames[i].timestamp);
    for (Joint j : kAllJoints) {
      ASSERT_EQ(back.frames[i][j].status, r.frames[i][j].status);
      if (r.frames[i][j].present()) {
        ASSERT_EQ(back.frames[i][j].position, r.frames[i][j].position);
      }
      ASSERT_EQ(back.frames[i][j].confidence, r.frames[i][j].confidence);
    }
  }
  EXPECT_TRUE(back.frames[3][Joint::LWrist].missing());
  // Same frames → same bytes.
  write_recording_jsonl(back, dir / "again.jsonl");
  EXPECT_EQ(test::read_file(dir / "walk.jsonl"), test::read_file(dir / "again.jsonl"));
}

TEST(RecordingJsonl, TruncatedLine) {
  // Cut after a comma: the error is at the end of the record, one past its 24 bytes.
  const std::string e = recording_error(line(0.0) + line(0.1) + "{\"t\":0.2,\"joints\":[null,");
  EXPECT_NE(e.find("r.jsonl:3: column 25: not valid JSON: "), std::string::npos) << e;
  EXPECT_NE(e.find("unexpected end of input"), std::string::npos) << e;
  // Cut inside a literal: "nu" is no literal, found when the record ends (byte 27).
  const std::string lit = recording_error(line(0.0) + line(0.1) + "{\"t\":0.2,\"joints\":[null,nu");
  EXPECT_NE(lit.find("r.jsonl:3: column 27: not valid JSON: "), std::string::npos) << lit;
}

TEST(RecordingJsonl, SyntaxErrorGivesItsColumn) {
  // "t" misspelt as a bare word: the parser stops at its first letter, byte 6 of the record.
  const std::string bad = std::string("{\"t\":oops,\"joints\":[") + kNulls18 + "]}\n";
  const std::string e = recording_error(line(0.0) + bad);
  EXPECT_NE(e.find("r.jsonl:2: column 6: not valid JSON: "), std::string::npos) << e;
}

TEST(RecordingJsonl, DuplicateKeysAreRefused) {
  // nlohmann's parser keeps one of the two; which one the monitor saw would be an accident.
  const std::string twice = std::string("{\"t\":99,\"t\":0,\"joints\":[") + kNulls18 + "]}\n";
  const std::string e = recording_error(line(0.0) + twice);
  EXPECT_NE(e.find("r.jsonl:2: t: column 9: duplicate key"), std::string::npos) << e;
  // In a nested object too, and with an escaped quote inside the key (the column is the key's).
  const std::string nested = std::string("{\"t\":1,\"x\":{\"a\\\"b\":1,\"a\\\"b\":2},\"joints\":[") + kNulls18 + "]}\n";
  const std::string n = recording_error(line(0.0) + nested);
  EXPECT_NE(n.find("r.jsonl:2: a\"b: column 22: duplicate key"), std::string::npos) << n;
  // The same key in two different objects is no duplicate.
  const std::string apart = std::string("{\"t\":1,\"x\":{\"t\":2},\"joints\":[") + kNulls18 + "]}\n";
  EXPECT_EQ(recording_error(line(0.0) + apart), "");
  SkeletonFrame f;
  LineError le;
  EXPECT_FALSE(parse_recording_line(twice, f, le));
  EXPECT_EQ(le.field, "t");
  EXPECT_EQ(le.column, 9U);
}

TEST(RecordingJsonl, WrongJointCount) {
  const std::string e = recording_error(line(0.0, "null,null"));
  EXPECT_NE(e.find("r.jsonl:1: joints: expected 18 joints (COCO-18), got 2"), std::string::npos) << e;
}

TEST(RecordingJsonl, WrongValueCountAndBadConfidence) {
  std::string j = kNulls18;
  j.replace(0, 4, "[1,2,3]");
  EXPECT_NE(recording_error(line(0.0, j)).find("joints[0] (nose): expected null or [x, y, z, confidence]"), std::string::npos);
  std::string c = kNulls18;
  c.replace(5, 4, "[1,2,3,1.5]");
  EXPECT_NE(recording_error(line(0.0, c)).find("joints[1] (neck): confidence outside [0, 1]"), std::string::npos) << recording_error(line(0.0, c));
}

TEST(RecordingJsonl, NanAndInfAreRefused) {
  std::string n = kNulls18;
  n.replace(0, 4, "[NaN,0,0,1]");
  EXPECT_NE(recording_error(line(0.0, n)).find("not valid JSON"), std::string::npos);
  std::string inf = kNulls18;
  inf.replace(0, 4, "[1e999,0,0,1]");
  // JSON has no Inf; an overflowing literal is refused by the parser.
  const std::string e = recording_error(line(0.0, inf));
  EXPECT_NE(e.find("r.jsonl:1: column "), std::string::npos) << e;
  EXPECT_NE(e.find(": not valid JSON: number overflow parsing '1e999'"), std::string::npos) << e;
}

TEST(RecordingJsonl, TimestampGoingBackwards) {
  const std::string e = recording_error(line(1.0) + line(2.0) + line(1.5));
  EXPECT_NE(e.find("r.jsonl:3: t: timestamp 1.500000 s does not increase"), std::string::npos) << e;
  // Another camera has its own clock order.
  EXPECT_EQ(recording_error(line(1.0) + "{\"t\":0.5,\"camera\":1,\"joints\":[" + kNulls18 + "]}\n"), "");
}

TEST(RecordingJsonl, MissingTimeAndEmptyFile) {
  EXPECT_NE(recording_error("{\"joints\":[]}\n").find("r.jsonl:1: t: missing"), std::string::npos);
  EXPECT_NE(recording_error("").find("empty: no frames"), std::string::npos);
  EXPECT_NE(recording_error("\n  \n").find("empty: no frames"), std::string::npos);
}

TEST(RecordingJsonl, LenientPolicyCountsRejectionsByReason) {
  test::TempDir dir;
  test::write_file(dir / "r.jsonl", line(0.0) + "garbage\n" + line(0.1) + line(0.05) + line(0.2, "null"));
  const Recording r = read_recording_jsonl(dir / "r.jsonl", ReadPolicy::Lenient);
  EXPECT_EQ(r.frames.size(), 2U);
  EXPECT_EQ(r.stats.rejected(), 3U);
  EXPECT_EQ(r.stats.rejected_by_reason.size(), 3U);
  std::size_t syntax = 0;  // reasons group by message: the column is left out of them
  for (const auto& [reason, count] : r.stats.rejected_by_reason) {
    if (reason.rfind("not valid JSON: ", 0) == 0) syntax += count;
    EXPECT_EQ(reason.find("column"), std::string::npos) << reason;
  }
  EXPECT_EQ(syntax, 1U);
}

TEST(RecordingJsonl, ParseLineReportsField) {
  SkeletonFrame f;
  LineError e;
  EXPECT_FALSE(parse_recording_line("{\"t\":\"soon\",\"joints\":[]}", f, e));
  EXPECT_EQ(e.field, "t");
  EXPECT_FALSE(parse_recording_line("[1,2]", f, e));
  EXPECT_FALSE(parse_recording_line("{\"t\":1,\"camera\":-1,\"joints\":[]}", f, e));
  EXPECT_EQ(e.field, "camera");
}

}  // namespace
}  // namespace sweepwatch
