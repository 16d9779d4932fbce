// Node: typed YAML access whose every error names the file, line, column and key path exactly.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <functional>
#include <numbers>
#include <string>

#include "app/yaml_reader.hpp"

namespace mdem::app {
namespace {

// Columns below are 1-based, counted from the first character of each line.
const char* const kScenario =
    "name: pier\n"                                  // 1
    "durtion: 1.0 s\n"                              // 2
    "load:\n"                                       // 3
    "  gravity: on\n"                               // 4
    "  ground_motion: {kind: sin, scale: -1}\n"     // 5  `{` at 18, `sin` at 25, `-1` at 37
    "  sine:\n"                                     // 6
    "    amplitude: 980\n"                          // 7  `980` at 16
    "    period: 0.2 s\n"                           // 8
    "    phase: 30 MPa\n"                           // 9  `30 MPa` at 12
    "seeds: [1, 2, 2.5]\n"                          // 10 `[` at 8, `2.5` at 15
    "output:\n"                                     // 11 (empty value)
    "materials:\n"                                  // 12
    "  concrete: ../materials/c30.material.yaml\n"  // 13
    "  rebar: 3\n";                                 // 14 `3` at 10

Node scenario() { return Node::load_string(kScenario, "runs/scenario.yaml"); }

std::string error_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.what();
  }
  return "(no error)";
}

TEST(YamlReader, ReadsTypedValuesInSi) {
  const Node root = scenario();
  EXPECT_EQ(root["name"].text(), "pier");
  EXPECT_TRUE(root["load"]["gravity"].boolean());
  EXPECT_DOUBLE_EQ(root["load"]["sine"]["period"].quantity(Dimension::time), 0.2);
  EXPECT_EQ(root["load"]["ground_motion"]["kind"].text(), "sin");
  EXPECT_EQ(root["load"]["ground_motion"]["scale"].number(), -1);
  EXPECT_EQ(root["seeds"].items()[1].integer(), 2);
  EXPECT_EQ(root["materials"]["rebar"].integer(), 3);
}

TEST(YamlReader, PathsAndMarksOfNestedValues) {
  const Node root = scenario();
  const Node scale = root["load"]["ground_motion"]["scale"];
  EXPECT_EQ(scale.path(), "load.ground_motion.scale");
  EXPECT_EQ(scale.file(), "runs/scenario.yaml");
  EXPECT_EQ(scale.line(), 5);
  EXPECT_EQ(scale.column(), 37);
  EXPECT_EQ(root.path(), "");
  EXPECT_EQ(root.line(), 1);
  EXPECT_EQ(root.column(), 1);
}

// Each end open or closed, as the key's Range says (app/input_ranges.hpp).
TEST(YamlReader, RangeErrorIsOneLocatedLine) {
  const Node root = scenario();
  const Node scale = root["load"]["ground_motion"]["scale"], rebar = root["materials"]["rebar"];
  EXPECT_EQ(error_of([&] { scale.number(mdem::app::Range{0, 10, true, false}); }),
            "runs/scenario.yaml:5:37: load.ground_motion.scale: expected a positive number up to 10, got \"-1\"");
  EXPECT_EQ(error_of([&] { scale.number(mdem::app::Range{0, 10, false, true}); }),
            "runs/scenario.yaml:5:37: load.ground_motion.scale: expected a non-negative number below 10, got \"-1\"");
  EXPECT_EQ(error_of([&] { rebar.number(mdem::app::Range{-1, 0.5, true, true}); }),
            "runs/scenario.yaml:14:10: materials.rebar: expected a number in (-1, 0.5), got \"3\"");
  EXPECT_EQ(error_of([&] { rebar.number(mdem::app::Range{-1, 1}); }),
            "runs/scenario.yaml:14:10: materials.rebar: expected a number from -1 to 1, got \"3\"");
  EXPECT_EQ(rebar.number(mdem::app::Range{0, 3, true, false}), 3);
  EXPECT_EQ(error_of([&] { rebar.number(mdem::app::Range{0, 3, true, true}); }),
            "runs/scenario.yaml:14:10: materials.rebar: expected a positive number below 3, got \"3\"");
  EXPECT_EQ(error_of([&] { rebar.integer(4, 10); }),
            "runs/scenario.yaml:14:10: materials.rebar: expected a whole number from 4 to 10, got \"3\"");
  EXPECT_EQ(rebar.integer(3, 3), 3);
}

TEST(YamlReader, MissingKeyIsReportedAtTheParent) {
  const Node root = scenario();
  EXPECT_EQ(error_of([&] { root["structure"]; }), "runs/scenario.yaml:1:1: missing required key `structure`");
  EXPECT_EQ(error_of([&] { root["load"]["ground_motion"]["cycles"]; }),
            "runs/scenario.yaml:5:18: load.ground_motion: missing required key `cycles`");
}

TEST(YamlReader, HasAndOptional) {
  const Node root = scenario();
  EXPECT_TRUE(root.has("load"));
  EXPECT_FALSE(root.has("duration"));
  EXPECT_FALSE(root.optional("duration").has_value());
  ASSERT_TRUE(root["load"].optional("gravity").has_value());
  EXPECT_EQ(root["load"].optional("gravity")->path(), "load.gravity");
  EXPECT_FALSE(root["name"].has("x"));
  EXPECT_EQ(error_of([&] { root["name"].optional("x"); }),
            "runs/scenario.yaml:1:7: name: expected a map, got \"pier\"");
}

TEST(YamlReader, UnknownKeySuggestsTheNearest) {
  const Node root = scenario();
  EXPECT_EQ(error_of([&] { root.allow_only({"name", "duration", "load", "seeds", "output", "materials"}); }),
            "runs/scenario.yaml:2:1: unknown key `durtion`; did you mean `duration`?");
  EXPECT_EQ(error_of([&] { root["load"].allow_only({"gravity", "ground_motion"}); }),
            "runs/scenario.yaml:6:3: load: unknown key `sine`; valid keys are: gravity, ground_motion");
  EXPECT_NO_THROW(root["load"].allow_only({"gravity", "ground_motion", "sine"}));
}

TEST(YamlReader, QuantityErrorsAreLocated) {
  const Node sine = scenario()["load"]["sine"];
  EXPECT_EQ(error_of([&] { sine["amplitude"].quantity(Dimension::acceleration); }),
            "runs/scenario.yaml:7:16: load.sine.amplitude: expected an acceleration with a unit, e.g. `9.81 m/s2`, "
            "got \"980\"");
  EXPECT_EQ(error_of([&] { sine["phase"].quantity(Dimension::angle); }),
            "runs/scenario.yaml:9:12: load.sine.phase: expected an angle (rad, deg), got \"30 MPa\", which is a "
            "pressure");
  EXPECT_EQ(error_of([&] { sine.quantity(Dimension::length); }),
            "runs/scenario.yaml:7:5: load.sine: expected a length, got a map");
}

// The message writes the range in the key's unit (SI value / scale).
TEST(YamlReader, QuantitiesInRange) {
  const Node root = Node::load_string("a: -5 mm\nb: 0 s\nc: 2 kN\nd: -1 %\ne: 20 m\n", "q.yaml");
  const mdem::app::Range mm{1e-3, 10.0, false, false, "mm", 1e-3};
  EXPECT_EQ(error_of([&] { root["a"].quantity(Dimension::length, mm); }),
            "q.yaml:1:4: a: expected a length from 1 to 10000 mm, got \"-5 mm\"");
  EXPECT_EQ(error_of([&] { root["e"].quantity(Dimension::length, mm); }),
            "q.yaml:5:4: e: expected a length from 1 to 10000 mm, got \"20 m\"");
  EXPECT_EQ(error_of([&] { root["b"].quantity(Dimension::time, {0.0, 1e6, true, false, "s", 1.0}); }),
            "q.yaml:2:4: b: expected a positive time up to 1e+06 s, got \"0 s\"");
  EXPECT_EQ(root["b"].quantity(Dimension::time, {0.0, 1e6, false, false, "s", 1.0}), 0);
  EXPECT_EQ(root["c"].quantity(Dimension::force, {0.0, 1e10, false, false, "N", 1.0}), 2000);
  EXPECT_EQ(error_of([&] { root["d"].quantity(Dimension::dimensionless, {0.0, 1.0, true, false}); }),
            "q.yaml:4:4: d: expected a positive number up to 1, got \"-1 %\"");
}

TEST(YamlReader, SequencesAreIndexedInPaths) {
  const Node root = scenario();
  const auto seeds = root["seeds"].items();
  ASSERT_EQ(seeds.size(), 3u);
  EXPECT_EQ(seeds[2].path(), "seeds[2]");
  EXPECT_EQ(error_of([&] { seeds[2].integer(); }),
            "runs/scenario.yaml:10:15: seeds[2]: expected a whole number, got \"2.5\"");
  EXPECT_EQ(error_of([&] { root["load"].items(); }), "runs/scenario.yaml:4:3: load: expected a list, got a map");

  const Node nested = Node::load_string("walls:\n  - {height: 3 m}\n  - {height: 3}\n", "w.yaml");
  EXPECT_EQ(error_of([&] { nested["walls"].items()[1]["height"].quantity(Dimension::length); }),
            "w.yaml:3:14: walls[1].height: expected a length with a unit, e.g. `25 mm`, got \"3\"");
}

TEST(YamlReader, WrongTypeIsAnError) {
  const Node root = scenario();
  EXPECT_EQ(error_of([&] { root["load"].text(); }), "runs/scenario.yaml:4:3: load: expected a text value, got a map");
  EXPECT_EQ(error_of([&] { root["seeds"].number(); }), "runs/scenario.yaml:10:8: seeds: expected a number, got a list");
  EXPECT_EQ(error_of([&] { root["name"].number(); }), "runs/scenario.yaml:1:7: name: expected a number, got \"pier\"");
  EXPECT_EQ(error_of([&] { root["name"]["x"]; }), "runs/scenario.yaml:1:7: name: expected a map, got \"pier\"");
  EXPECT_EQ(error_of([&] { root["load"]["sine"]["period"].boolean(); }),
            "runs/scenario.yaml:8:13: load.sine.period: expected yes or no (true/false, on/off), got \"0.2 s\"");
}

TEST(YamlReader, EmptyValueIsReportedOnItsKeyLine) {
  const Node root = scenario();
  EXPECT_TRUE(root["output"].is_null());
  EXPECT_EQ(error_of([&] { root["output"]["frames_every"]; }),
            "runs/scenario.yaml:11:1: output: expected a map, got nothing");
  EXPECT_EQ(error_of([&] { root["output"].text(); }),
            "runs/scenario.yaml:11:1: output: expected a text value, got nothing");
}

TEST(YamlReader, ChoiceListsOptionsAndSuggests) {
  const Node gm = scenario()["load"]["ground_motion"];
  EXPECT_EQ(error_of([&] { gm["kind"].choice({"sine", "record", "impulse"}); }),
            "runs/scenario.yaml:5:25: load.ground_motion.kind: expected one of sine, record, impulse, got \"sin\"; "
            "did you mean `sine`?");
  EXPECT_EQ(error_of([&] { gm["kind"].choice({"triangular", "random"}); }),
            "runs/scenario.yaml:5:25: load.ground_motion.kind: expected one of triangular, random, got \"sin\"");
  EXPECT_EQ(gm["kind"].choice({"sin", "cos"}), "sin");
}

TEST(YamlReader, NumbersIntegersBooleans) {
  const Node root = Node::load_string(
      "a: 1.5e3\nb: +2\nc: 12 mm\nd: .inf\ne: 7\nf: 1e3\ng: Yes\nh: off\ni: FALSE\nj: 99999999999999999999\n", "n.yaml");
  EXPECT_EQ(root["a"].number(), 1500);
  EXPECT_EQ(root["b"].number(), 2);
  EXPECT_EQ(root["b"].integer(), 2);
  EXPECT_EQ(error_of([&] { root["c"].number(); }), "n.yaml:3:4: c: expected a number, got \"12 mm\"");
  EXPECT_EQ(error_of([&] { root["d"].number(); }), "n.yaml:4:4: d: expected a number, got \".inf\"");
  EXPECT_EQ(root["e"].integer(), 7);
  EXPECT_EQ(error_of([&] { root["f"].integer(); }), "n.yaml:6:4: f: expected a whole number, got \"1e3\"");
  EXPECT_TRUE(root["g"].boolean());
  EXPECT_FALSE(root["h"].boolean());
  EXPECT_FALSE(root["i"].boolean());
  EXPECT_EQ(error_of([&] { root["j"].integer(); }),
            "n.yaml:10:4: j: expected a whole number, got \"99999999999999999999\"");
}

TEST(YamlReader, EntriesKeepFileOrder) {
  const Node root = Node::load_string("divisions:\n  wall: 1\n  column: 2\n  beam: 3\n", "d.yaml");
  const auto entries = root["divisions"].entries();
  ASSERT_EQ(entries.size(), 3u);
  EXPECT_EQ(entries[0].first, "wall");
  EXPECT_EQ(entries[1].first, "column");
  EXPECT_EQ(entries[2].first, "beam");
  EXPECT_EQ(entries[1].second.path(), "divisions.column");
  EXPECT_EQ(entries[2].second.line(), 4);
  EXPECT_EQ(entries[2].second.column(), 9);
}

TEST(YamlReader, DuplicateAndComplexKeysRejectedAtLoad) {
  EXPECT_EQ(error_of([] { Node::load_string("a: 1\nb:\n  c: 1\n  c: 2\n", "dup.yaml"); }),
            "dup.yaml:4:3: b: duplicate key `c` (first given on line 3)");
  EXPECT_EQ(error_of([] { Node::load_string("? [x, y]\n: 1\n", "key.yaml"); }),
            "key.yaml:1:3: expected a plain key, got a list");
}

TEST(YamlReader, SyntaxErrorIsLocated) {
  EXPECT_EQ(error_of([] { Node::load_string("a: [1, 2\nb: 3\n", "bad.yaml"); }),
            "bad.yaml:2:2: invalid YAML: end of sequence flow not found");
  EXPECT_EQ(error_of([] { Node::load_string("a: 1\n b: 2\n", "bad.yaml"); }),
            "bad.yaml:2:3: invalid YAML: illegal map value");
}

TEST(YamlReader, EmptyDocumentIsNotAMap) {
  const Node root = Node::load_string("", "empty.yaml");
  EXPECT_EQ(error_of([&] { root["name"]; }), "empty.yaml:1:1: expected a map, got nothing");
}

TEST(YamlReader, LongAndMultilineValuesStayOnOneLine) {
  const Node root = Node::load_string("a: |\n  line one\n  line two\nb: " + std::string(80, 'x') + "\n", "m.yaml");
  EXPECT_EQ(error_of([&] { root["a"].number(); }),
            "m.yaml:1:4: a: expected a number, got \"line one\\nline two\\n\"");
  EXPECT_EQ(error_of([&] { root["b"].number(); }),
            "m.yaml:4:4: b: expected a number, got \"" + std::string(57, 'x') + "...\"");
}

TEST(YamlReader, FailUsesTheNodeLocation) {
  const Node root = scenario();
  EXPECT_EQ(error_of([&] { root["materials"]["concrete"].fail("file has no `stiffness` section"); }),
            "runs/scenario.yaml:13:13: materials.concrete: file has no `stiffness` section");
}

class YamlFile : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = std::filesystem::path(::testing::TempDir()) /
           ("mdem_yaml_" + std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()));
    std::filesystem::create_directories(dir_ / "runs");
  }
  void TearDown() override { std::filesystem::remove_all(dir_); }
  std::filesystem::path dir_;
};

TEST_F(YamlFile, LoadsAndResolvesRelativePaths) {
  const auto file = dir_ / "runs" / "scenario.yaml";
  std::ofstream(file) << kScenario;
  const Node root = Node::load_file(file.string());
  EXPECT_EQ(root.file(), file.string());
  const Node concrete = root["materials"]["concrete"];
  EXPECT_EQ(concrete.resolve_path(concrete.text()), (dir_ / "materials" / "c30.material.yaml").string());
  EXPECT_EQ(concrete.resolve_path("/abs/x.yaml"), "/abs/x.yaml");
  EXPECT_EQ(error_of([&] { root["seeds"].items()[2].integer(); }),
            file.string() + ":10:15: seeds[2]: expected a whole number, got \"2.5\"");
}

TEST_F(YamlFile, ResolvesAgainstTheNameOfAString) {
  const Node root = Node::load_string("f: data/a.csv\n", "runs/s.yaml");
  EXPECT_EQ(root["f"].resolve_path(root["f"].text()), "runs/data/a.csv");
  const Node bare = Node::load_string("f: a.csv\n", "s.yaml");
  EXPECT_EQ(bare.resolve_path("a.csv"), "a.csv");
}

TEST_F(YamlFile, MissingFileAndFolder) {
  const std::string missing = (dir_ / "nope.yaml").string();
  EXPECT_EQ(error_of([&] { Node::load_file(missing); }), missing + ": file not found");
  EXPECT_EQ(error_of([&] { Node::load_file(dir_.string()); }), dir_.string() + ": is a folder, not a file");
}

TEST_F(YamlFile, SyntaxErrorNamesTheFile) {
  const auto file = dir_ / "bad.yaml";
  std::ofstream(file) << "a: 1\nb: [\n";
  const std::string message = error_of([&] { Node::load_file(file.string()); });
  EXPECT_EQ(message.rfind(file.string() + ":", 0), 0u) << message;
  EXPECT_NE(message.find("invalid YAML"), std::string::npos) << message;
}

}  // namespace
}  // namespace mdem::app
