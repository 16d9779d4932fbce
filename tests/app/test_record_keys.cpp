// The record keys of load.ground_motion (docs/input-format.md, "Ground motion"; issue 15,
// "Records as they come from the agencies"): column, resample, unit and dt checked against an
// AT2 header, a record that starts before t = 0, and the line mdem run says about what it read.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <sys/wait.h>

#include "app/scenario.hpp"
#include "h5/file.hpp"
#include "mdem/constants.hpp"
#include "mdem/input_error.hpp"
#include "scratch_dir.hpp"

using namespace mdem;

namespace {

const std::string kElCentro = std::string(MDEM_SOURCE_DIR) + "/records/data/ElCentro1940_IELC180.AT2";

// A small block on the ground under `motion` (the flow map of load.ground_motion, line 7).
std::string scenario(const std::string& motion) {
  return "name: record keys\n"
         "structure: {template: block, nx: 6, nz: 4, diameter: 20 mm, thickness: 0.1 m, support: ground}\n"
         "materials:\n"
         "  block: {density: 2400 kg/m3, kn_pore: 1.6e9 N/m, ks_pore: 0.6e9 N/m, kn_contact: 1.6e9 N/m,\n"
         "          ks_contact: 0.6e9 N/m, alpha: 1.05, beta: 1.0004, cohesion: 800 N, pore_friction: 0.5,\n"
         "          contact_friction: 0.5, dashpot_ratio: 0.05}\n"
         "load:\n"
         "  ground_motion: {apply: support, kind: record, " + motion + "}\n"
         "duration: 2 ms\n"
         "output: {frames_every: 1 ms, series_every: 1 ms}\n";
}

std::string error_of(const std::string& text) {
  try {
    app::load_scenario_text(text, "s.yaml");
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

std::string write(const test::ScratchDir& dir, const std::string& name, const std::string& text) {
  const auto path = dir / name;
  std::ofstream(path, std::ios::binary) << text;
  return path.string();
}

std::string read_file(const std::string& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// t, NS, EW, UD in m/s²: NS = t, EW = 10 t, UD = 100 t, so a wrong column shows at once.
std::string components() {
  std::string text = "time, NS, EW, UD\n";
  for (int k = 0; k <= 20; ++k) {
    char line[96];
    std::snprintf(line, sizeof line, "%.3f, %.3f, %.3f, %.3f\n", 0.001 * k, 0.001 * k, 0.01 * k, 0.1 * k);
    text += line;
  }
  return text;
}

}  // namespace

// unit and dt repeat an AT2 header or are refused at the key, naming what the header says.
TEST(RecordKeys, UnitAndDtOfAnAt2FileAreCheckedAgainstItsHeader) {
  EXPECT_EQ(error_of(scenario("file: " + kElCentro)), "");
  EXPECT_EQ(error_of(scenario("file: " + kElCentro + ", unit: g, dt: 0.01 s")), "");
  EXPECT_EQ(error_of(scenario("file: " + kElCentro + ", unit: G, dt: 10 ms")), "");
  std::string e = error_of(scenario("file: " + kElCentro + ", unit: gal"));
  EXPECT_NE(e.find("s.yaml:8:"), std::string::npos) << e;
  EXPECT_NE(e.find("load.ground_motion.unit: expected the unit the AT2 header states (G"), std::string::npos) << e;
  EXPECT_NE(e.find("got \"gal\""), std::string::npos) << e;
  e = error_of(scenario("file: " + kElCentro + ", dt: 0.02 s"));
  EXPECT_NE(e.find("load.ground_motion.dt: expected the DT the AT2 header states (0.01 s"), std::string::npos) << e;
  EXPECT_EQ(std::count(e.begin(), e.end(), '\n'), 0) << e;
  e = error_of(scenario("file: " + kElCentro + ", column: 2"));
  EXPECT_NE(e.find("load.ground_motion.column: expected only for a csv record"), std::string::npos) << e;
  e = error_of(scenario("file: " + kElCentro + ", resample: 5 ms"));
  EXPECT_NE(e.find("load.ground_motion.resample: expected only for a csv record"), std::string::npos) << e;
}

// column: by number or by header name; both give the EW component to the solver.
TEST(RecordKeys, ColumnChoosesTheComponent) {
  const test::ScratchDir dir;
  const std::string file = write(dir, "three.csv", components());
  for (const std::string choice : {"3", "EW", "ew"}) {
    app::Scenario sc = app::load_scenario_text(
        scenario("file: " + file + ", unit: m/s2, column: " + choice + ", baseline: no"), "s.yaml");
    const auto& x = sc.model.loads.ground.x;
    ASSERT_FALSE(x.empty()) << choice;
    EXPECT_NEAR(x.acc_at(0.010), 0.10, 1e-12) << choice;  // EW = 10 t
    EXPECT_NEAR(x.acc_at(0.020), 0.20, 1e-12) << choice;  // the last sample, not 0
  }
  std::string e = error_of(scenario("file: " + file + ", unit: m/s2"));
  EXPECT_NE(e.find("three.csv:2:"), std::string::npos) << e;
  EXPECT_NE(e.find("`column`"), std::string::npos) << e;
  e = error_of(scenario("file: " + file + ", unit: m/s2, column: 1"));
  EXPECT_NE(e.find("s.yaml:8:"), std::string::npos) << e;
  EXPECT_NE(e.find("load.ground_motion.column: expected a whole number from 2 to 1000, got \"1\""), std::string::npos) << e;
  // A header name the file does not have: at the YAML key (the scenario's line and column),
  // naming the file's columns and its header line.
  e = error_of(scenario("file: " + file + ", unit: m/s2, column: XY"));
  EXPECT_NE(e.find("s.yaml:8:"), std::string::npos) << e;
  EXPECT_NE(e.find("load.ground_motion.column: expected one of the header's names (time, NS, EW, UD), got \"XY\" "
                   "(three.csv line 1)"),
            std::string::npos)
      << e;
}

// resample: the refusal of an uneven file names the key that lets the user go on.
TEST(RecordKeys, ResampleReadsAnUnevenRecord) {
  const test::ScratchDir dir;
  const std::string file = write(dir, "uneven.csv", "0 0\n0.001 0.1\n0.002 0.2\n0.004 0.4\n0.005 0.5\n");
  std::string e = error_of(scenario("file: " + file + ", unit: m/s2"));
  EXPECT_NE(e.find("uneven.csv:4:1: expected a uniform time step"), std::string::npos) << e;
  EXPECT_NE(e.find("`resample: <time step>`"), std::string::npos) << e;
  app::Scenario sc =
      app::load_scenario_text(scenario("file: " + file + ", unit: m/s2, resample: 0.5 ms, baseline: no"), "s.yaml");
  EXPECT_NEAR(sc.model.loads.ground.x.acc_at(0.003), 0.3, 1e-12);  // a = 100 t, interpolated
  EXPECT_NEAR(sc.model.loads.ground.x.acc_at(0.0035), 0.35, 1e-12);
  // dt must agree with the step read (here the resampled one).
  e = error_of(scenario("file: " + file + ", unit: m/s2, resample: 0.5 ms, dt: 1 ms"));
  EXPECT_NE(e.find("load.ground_motion.dt: expected the step of the file's time column (0.0005 s, after `resample`)"),
            std::string::npos) << e;
  e = error_of(scenario("file: " + file + ", unit: m/s2, resample: -1 ms"));
  EXPECT_NE(e.find("load.ground_motion.resample:"), std::string::npos) << e;
}

// A record that starts before the solver's t = 0, and one too short to be a record: located
// at the key, with the record's own line.
TEST(RecordKeys, EarlyStartAndTooShortRecordsAreLocated) {
  const test::ScratchDir dir;
  const std::string early = write(dir, "early.csv", "time,acc\n-0.002,0\n-0.001,0.1\n0,0.2\n0.001,0\n");
  std::string e = error_of(scenario("file: " + early + ", unit: g"));
  EXPECT_NE(e.find("s.yaml:8:"), std::string::npos) << e;
  EXPECT_NE(e.find("load.ground_motion.file: expected a record starting at t >= 0, got a first time of -0.002 s "
                   "(early.csv line 2)"), std::string::npos) << e;
  // Three rows at 0.5 ms are three samples on the solver's load grid, too few for the
  // baseline correction (4 for order 2); without it they are a motion like any other.
  const std::string three = write(dir, "three_rows.csv", "0 0\n0.0005 1\n0.001 0\n");
  e = error_of(scenario("file: " + three + ", unit: g"));
  EXPECT_NE(e.find("s.yaml:8:"), std::string::npos) << e;
  EXPECT_NE(e.find("load.ground_motion.file: baseline: expected at least 4 samples"), std::string::npos) << e;
  EXPECT_NE(e.find("`baseline: no`"), std::string::npos) << e;
  EXPECT_EQ(error_of(scenario("file: " + three + ", unit: g, baseline: no")), "");
  // Through mdem run: exit status 2, one line (the record's fact is said only once the whole
  // file is read), and no output.
  for (const std::string& rec : {early, three}) {
    const std::string yaml = write(dir, "s.yaml", scenario("file: " + rec + ", unit: g"));
    const std::string h5 = (dir / "bad.h5").string();
    const std::string cmd = std::string(MDEM_BINARY) + " run " + yaml + " -o " + h5 + " --quiet > /dev/null 2> " +
                            (dir / "err.txt").string();
    const int status = std::system(cmd.c_str());
    const std::string err = read_file((dir / "err.txt").string());
    EXPECT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 2) << err;
    EXPECT_EQ(std::count(err.begin(), err.end(), '\n'), 1) << err;
    EXPECT_FALSE(std::filesystem::exists(h5));
  }
  const std::string one = write(dir, "one_row.csv", "0 0\n");
  e = error_of(scenario("file: " + one + ", unit: g"));
  EXPECT_NE(e.find("one_row.csv:1: expected at least 2 data rows"), std::string::npos) << e;
}

// scale: a factor beyond any record's is refused at the key (the watchdog would blame Δt).
TEST(RecordKeys, ScaleThatOverflowsIsRefused) {
  const std::string e = error_of(scenario("file: " + kElCentro + ", scale: 1e308"));
  EXPECT_NE(e.find("load.ground_motion.scale: expected a number from -1000 to 1000, got \"1e308\""), std::string::npos) << e;
}

// What was read, and what is applied, in one fact: NPTS, DT, duration and PGA of the file
// (SOURCES.md: 4000 × 0.01 s, duration (N − 1)·DT = 39.99 s, 0.31288 g at 2.15 s), then the PGA after scale_to_pga.
TEST(RecordKeys, TheRecordAsReadAndAsAppliedIsAFact) {
  std::vector<std::string> notes;
  app::ScenarioOptions o;
  o.note = [&](const std::string& s) { notes.push_back(s); };
  const app::Scenario sc =
      app::load_scenario_text(scenario("file: " + kElCentro + ", scale_to_pga: 0.5 g"), "s.yaml", o);
  std::string fact;
  for (const auto& f : sc.facts)
    if (f.starts_with("record ")) fact = f;
  ASSERT_FALSE(fact.empty());
  EXPECT_NE(fact.find("record ElCentro1940_IELC180.AT2 as read: NPTS 4000, DT 0.01 s, duration 39.99 s from t = 0 s, "
                      "PGA 0.31288 g"), std::string::npos) << fact;
  EXPECT_NE(fact.find("at 2.15 s"), std::string::npos) << fact;
  EXPECT_NE(fact.find("as applied: PGA 0.5 g (4.9033 m/s2)"), std::string::npos) << fact;
  ASSERT_EQ(notes.size(), 1u);  // mdem run prints it on stderr
  EXPECT_EQ(notes[0], fact);
  // A scale factor shows in the applied PGA: 2 × 0.31288 g.
  const app::Scenario twice = app::load_scenario_text(scenario("file: " + kElCentro + ", scale: 2"), "s.yaml");
  bool found = false;
  for (const auto& f : twice.facts) found |= f.find("as applied: PGA 0.62576 g") != std::string::npos;
  EXPECT_TRUE(found);
}

// Through mdem run: one line on stderr, and the same line in run.h5's /meta/facts.
TEST(RecordKeys, MdemRunSaysWhatItReadAndKeepsItInRunH5) {
  const test::ScratchDir dir;
  const std::string yaml = write(dir, "s.yaml", scenario("file: " + kElCentro + ", scale_to_pga: 0.5 g"));
  const std::string h5 = (dir / "run.h5").string();
  const std::string cmd = std::string(MDEM_BINARY) + " run " + yaml + " -o " + h5 + " --quiet > " +
                          (dir / "out.txt").string() + " 2> " + (dir / "err.txt").string();
  ASSERT_EQ(std::system(cmd.c_str()), 0) << read_file((dir / "err.txt").string());
  const std::string err = read_file((dir / "err.txt").string());
  const auto at = err.find("mdem run: record ElCentro1940_IELC180.AT2 as read: NPTS 4000");
  ASSERT_NE(at, std::string::npos) << err;
  const std::string line = err.substr(at + std::string("mdem run: ").size(),
                                      err.find('\n', at) - at - std::string("mdem run: ").size());
  const h5::File f(h5, h5::File::Mode::read);
  const std::vector<std::string> facts = f.read_strings("/meta/facts");
  EXPECT_NE(std::find(facts.begin(), facts.end(), line), facts.end()) << line;
}
