#include "core/yaml_reader.hpp"

#include <gtest/gtest.h>

#include <functional>
#include <string>

#include "sweepwatch/core/input_error.hpp"
#include "test_support.hpp"

namespace sweepwatch {
namespace {

using detail::YamlReader;

// A YAML file in a fresh folder and its reader.
class YamlFile {
 public:
  explicit YamlFile(const std::string& text) : reader_((dir_ / "c.yaml").string()) { test::write_file(dir_ / "c.yaml", text); }
  [[nodiscard]] const YamlReader& reader() const { return reader_; }
  [[nodiscard]] std::filesystem::path folder() const { return dir_.path(); }

 private:
  test::TempDir dir_;
  YamlReader reader_;
};

// The InputError `f` throws.
InputError error_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const InputError& e) {
    return e;
  }
  ADD_FAILURE() << "no InputError";
  return InputError("", 0, "", "");
}

void expect_error(const InputError& e, const YamlReader& y, std::size_t line, const std::string& field, const std::string& message) {
  EXPECT_EQ(e.file(), y.file());
  EXPECT_EQ(e.line(), line) << e.what();
  EXPECT_EQ(e.field(), field) << e.what();
  std::string expected = y.file();
  if (line > 0) expected.append(":").append(std::to_string(line));  // no line: none printed
  expected.append(": ").append(field).append(": ").append(message);
  EXPECT_EQ(std::string(e.what()), expected);
}

TEST(YamlReader, LoadNamesFileAndLineOfASyntaxError) {
  const YamlFile f("a: 1\nb: 2\n- 3\n");  // a list item where line 3 should hold a key
  const InputError e = error_of([&] { (void)f.reader().load(); });
  EXPECT_EQ(e.file(), f.reader().file());
  EXPECT_EQ(e.line(), 3U) << e.what();
  EXPECT_EQ(e.field(), "");
  const YamlFile scalar("just text\n");
  EXPECT_EQ(std::string(error_of([&] { (void)scalar.reader().load(); }).what()), scalar.reader().file() + ": expected a YAML mapping");
  const YamlReader absent((f.folder() / "absent.yaml").string());
  EXPECT_EQ(std::string(error_of([&] { (void)absent.load(); }).what()), absent.file() + ": cannot open");
}

TEST(YamlReader, MissingKeyIsNamedAtItsParentsLine) {
  const YamlFile f("a: 1\nsection:\n  b: 2\n");
  const YamlReader& y = f.reader();
  const YAML::Node root = y.load();
  EXPECT_EQ(y.number(root, "a", "a"), 1.0);
  const YAML::Node section = y.require(root, "section", "section");
  expect_error(error_of([&] { (void)y.require(section, "c", "section.c"); }), y, 3, "section.c", "missing");
  expect_error(error_of([&] { (void)y.positive(section, "c", "section.c"); }), y, 3, "section.c", "missing");
}

TEST(YamlReader, WrongTypeSaysWhatWasExpected) {
  const YamlFile f("name: [1, 2]\nflag: maybe\n");
  const YamlReader& y = f.reader();
  const YAML::Node root = y.load();
  expect_error(error_of([&] { (void)y.as<std::string>(root["name"], "name", "a string"); }), y, 1, "name", "expected a string");
  expect_error(error_of([&] { (void)y.as<bool>(root["flag"], "flag", "true or false"); }), y, 2, "flag", "expected true or false");
  expect_error(error_of([&] { (void)y.number(root["name"], "name"); }), y, 1, "name", "expected a number");
}

TEST(YamlReader, NumbersMustBeFiniteAndPositiveWhereAsked) {
  const YamlFile f("a: .nan\nb: -.inf\nc: abc\nd: 0\ne: 2.5\n");
  const YamlReader& y = f.reader();
  const YAML::Node root = y.load();
  expect_error(error_of([&] { (void)y.number(root["a"], "a"); }), y, 1, "a", "not finite");
  expect_error(error_of([&] { (void)y.number_or(root, "b", "b", 1.0); }), y, 2, "b", "not finite");
  expect_error(error_of([&] { (void)y.number_or(root, "c", "c", 1.0); }), y, 3, "c", "expected a number");
  expect_error(error_of([&] { (void)y.positive_or(root, "d", "d", 1.0); }), y, 4, "d", "must be > 0");
  EXPECT_EQ(y.positive_or(root, "e", "e", 1.0), 2.5);
  EXPECT_EQ(y.number_or(root, "z", "z", -4.0), -4.0);    // absent: the fallback
  EXPECT_EQ(y.positive_or(root, "z", "z", 0.75), 0.75);
}

TEST(YamlReader, ListsHaveTheirLengthAndEveryElementIsChecked) {
  const YamlFile f("xyz: [1, 2]\nq: [1, .inf, 3]\np:\n  - 0.5\n  - x\ngood: [1, -2, 3.5]\nnot_a_list: 4\n");
  const YamlReader& y = f.reader();
  const YAML::Node root = y.load();
  expect_error(error_of([&] { (void)y.numbers(root["xyz"], "xyz", 3); }), y, 1, "xyz", "expected a list of 3 numbers");
  expect_error(error_of([&] { (void)y.vec3(root["xyz"], "xyz"); }), y, 1, "xyz", "expected a list of 3 numbers");
  expect_error(error_of([&] { (void)y.numbers(root["q"], "q", 3); }), y, 2, "q[1]", "not finite");
  expect_error(error_of([&] { (void)y.numbers(root["p"], "p", 2); }), y, 5, "p[1]", "expected a number");
  expect_error(error_of([&] { (void)y.numbers(root["absent"], "absent", 2); }), y, 0, "absent", "expected a list of 2 numbers");
  EXPECT_EQ(y.vec3(root["good"], "good"), Eigen::Vector3d(1.0, -2.0, 3.5));
  expect_error(error_of([&] { (void)y.list(root["not_a_list"], "not_a_list"); }), y, 7, "not_a_list", "expected a list");
  EXPECT_EQ(y.list(root["good"], "good").size(), 3U);
  EXPECT_FALSE(y.list(root["absent"], "absent"));
}

TEST(YamlReader, APathIsTakenRelativeToTheFile) {
  const YamlFile f("rel: data/q.csv\nabs: /tmp/q.csv\nbad: {a: 1}\n");
  const YamlReader& y = f.reader();
  const YAML::Node root = y.load();
  EXPECT_EQ(y.relative_path(root["rel"], "rel"), f.folder() / "data" / "q.csv");
  EXPECT_EQ(y.relative_path(root["abs"], "abs"), std::filesystem::path("/tmp/q.csv"));
  expect_error(error_of([&] { (void)y.relative_path(root["bad"], "bad"); }), y, 3, "bad", "expected a path");
}

TEST(YamlReader, AScalarWhereAMappingBelongsIsNamed) {
  // yaml-cpp throws BadSubscript when a key is looked up in a scalar.
  const YamlFile f("monitor: 5\nhuman:\n  tracker: on\n");
  const YamlReader& y = f.reader();
  const YAML::Node root = y.load();
  expect_error(error_of([&] { (void)y.number_or(root["monitor"], "grid", "monitor.grid", 0.01); }), y, 1, "monitor",
               "expected a mapping");
  expect_error(error_of([&] { (void)y.require(root["monitor"], "grid", "monitor.grid"); }), y, 1, "monitor", "expected a mapping");
  const YAML::Node human = y.section(root["human"], "human");
  expect_error(error_of([&] { (void)y.section(human["tracker"], "human.tracker"); }), y, 3, "human.tracker", "expected a mapping");
  EXPECT_FALSE(y.section(root["absent"], "absent"));
  // A list where a mapping belongs: its keys would all read absent, so defaults, silently.
  const YamlFile list("monitor: [1, 2]\nempty:\n");
  const YAML::Node lroot = list.reader().load();
  expect_error(error_of([&] { (void)list.reader().number_or(lroot["monitor"], "grid", "monitor.grid", 0.01); }), list.reader(), 1,
               "monitor", "expected a mapping");
  EXPECT_EQ(list.reader().number_or(lroot["empty"], "x", "empty.x", 3.0), 3.0);  // an empty section has no keys
  EXPECT_EQ(y.number_or(root["absent"], "x", "absent.x", 3.0), 3.0);  // an absent section has no keys
}

TEST(YamlReader, ADuplicateKeyIsRefusedAtItsSecondLine) {
  // A second `monitor:` block: yaml-cpp keeps both, and a lookup answers with one of them.
  const YamlFile top("monitor:\n  grid: 0.02\nname: x\nmonitor:\n  grid: 0.5\n");
  expect_error(error_of([&] { (void)top.reader().load(); }), top.reader(), 4, "monitor", "duplicate key (first at line 1)");
  // Nested, and inside a list: the field is the dotted path.
  const YamlFile nested("robot:\n  tasks:\n    - clip: a\n      start: 1\n      clip: b\n");
  expect_error(error_of([&] { (void)nested.reader().load(); }), nested.reader(), 5, "robot.tasks[0].clip",
               "duplicate key (first at line 3)");
  const YamlFile flow("a: {x: 1, y: 2, x: 3}\n");
  expect_error(error_of([&] { (void)flow.reader().load(); }), flow.reader(), 1, "a.x", "duplicate key (first at line 1)");
  // The same key in two mappings, and a mapping repeated by an alias, are no duplicates.
  const YamlFile apart("a: {x: 1}\nb: {x: 2}\nc: &m {k: 1}\nd: *m\ne: [*m, *m]\n");
  EXPECT_NO_THROW((void)apart.reader().load());
}

}  // namespace
}  // namespace sweepwatch
