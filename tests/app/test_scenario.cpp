// scenario.yaml → Model, and the CLI's answer to bad input: one located line, exit status 2.
#include <gtest/gtest.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <memory>
#include <regex>
#include <sstream>

#include "app/scenario.hpp"
#include "mdem/input_error.hpp"
#include "scratch_dir.hpp"

using namespace mdem;

namespace {

std::string read_file(const std::string& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

const std::string kBlock = read_file(std::string(MDEM_TEST_DATA) + "/block-inline.yaml");

std::string replaced(std::string text, const std::string& from, const std::string& to) {
  const auto p = text.find(from);
  EXPECT_NE(p, std::string::npos) << from;
  if (p != std::string::npos) text.replace(p, from.size(), to);
  return text;
}

// Runs the mdem binary; returns its exit status and fills `err` with stderr (and `out` with
// stdout when given). The files are in the test's own scratch folder: ctest runs these tests
// side by side (a shared name once let one test read the other's, empty, stderr).
int run_cli(const mdem::test::ScratchDir& dir, const std::string& args, std::string* err, std::string* out = nullptr) {
  const auto log = dir / "stderr.txt", said = dir / "stdout.txt";
  const std::string cmd = std::string(MDEM_BINARY) + " " + args + " > " + said.string() + " 2> " + log.string();
  const int status = std::system(cmd.c_str());
  *err = read_file(log.string());
  if (out) *out = read_file(said.string());
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

std::string write_temp(const mdem::test::ScratchDir& dir, const std::string& name, const std::string& text) {
  const auto path = dir / name;
  std::ofstream(path) << text;
  return path.string();
}

std::string error_of(const std::string& text) {
  try {
    app::load_scenario_text(text, "s.yaml");
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

}  // namespace

TEST(Scenario, InlineBlockBuildsTheModel) {
  const app::Scenario sc = app::load_scenario_text(kBlock, "block.yaml");
  EXPECT_EQ(sc.model.name, "inline block compression");
  EXPECT_EQ(sc.model.settings.seed, 3u);
  EXPECT_DOUBLE_EQ(sc.model.settings.duration, 0.4e-3);
  EXPECT_DOUBLE_EQ(sc.frames_every, 1e-4);
  EXPECT_DOUBLE_EQ(sc.model.loads.gravity, 0.0);
  EXPECT_EQ(sc.model.materials.size(), sc.model.assembly.division_names.size());
  EXPECT_DOUBLE_EQ(sc.model.materials[0].kn_pore, 1.6e9);
  EXPECT_DOUBLE_EQ(sc.model.materials[0].cohesion, 800.0);
  EXPECT_GT(sc.model.assembly.size(), 12u * 20u);
  bool platen_moves = false;
  for (std::size_t k = 0; k < sc.model.assembly.support_names.size(); ++k)
    if (sc.model.assembly.support_names[k] == "platen_top")
      platen_moves = sc.model.loads.supports[k].vz == -0.5;
  EXPECT_TRUE(platen_moves);
}

TEST(Scenario, BadInputNamesFileLineColumnAndKey) {
  // Unknown key, with a suggestion.
  EXPECT_EQ(error_of(replaced(kBlock, "duration: 0.4 ms", "durtion: 0.4 ms")),
            "s.yaml:27:1: unknown key `durtion`; did you mean `duration`?");
  // Missing key: reported at the map that should hold it.
  EXPECT_NE(error_of(replaced(kBlock, "duration: 0.4 ms\n", "")).find("missing required key `duration`"),
            std::string::npos);
  // Wrong type.
  EXPECT_EQ(error_of(replaced(kBlock, "nx: 12", "nx: twelve")).rfind("s.yaml:6:7: structure.nx: expected", 0), 0u);
  // Negative density, negative radius (diameter).
  EXPECT_EQ(error_of(replaced(kBlock, "density: 2400 kg/m3", "density: -2400 kg/m3")).rfind(
                "s.yaml:13:14: materials.concrete.density: expected", 0),
            0u);
  EXPECT_EQ(error_of(replaced(kBlock, "diameter: 10 mm", "diameter: -10 mm")).rfind(
                "s.yaml:8:13: structure.diameter: expected", 0),
            0u);
  // A length without its unit.
  EXPECT_NE(error_of(replaced(kBlock, "diameter: 10 mm", "diameter: 10")).find("s.yaml:8:13"), std::string::npos);
}

TEST(Scenario, CliExitsWithStatusTwoAndOneLine) {
  const mdem::test::ScratchDir dir;
  std::string err;
  const std::string bad = write_temp(dir, "mdem_bad_scenario.yaml", replaced(kBlock, "duration: 0.4 ms", "durtion: 0.4 ms"));
  const auto out = dir / "bad.h5";
  EXPECT_EQ(run_cli(dir, "run " + bad + " -o " + out.string(), &err), 2);
  EXPECT_EQ(std::count(err.begin(), err.end(), '\n'), 1) << err;
  EXPECT_NE(err.find("mdem_bad_scenario.yaml:27:1: unknown key `durtion`"), std::string::npos) << err;
  EXPECT_FALSE(std::filesystem::exists(out));
}

TEST(Scenario, CliRunsAndReportsThroughput) {
  const mdem::test::ScratchDir dir;
  std::string err, said;
  const auto out = dir / "block.h5";
  ASSERT_EQ(run_cli(dir, "run " + std::string(MDEM_TEST_DATA) + "/block-inline.yaml -o " + out.string() + " --threads 2",
                    &err, &said),
            0)
      << err;
  EXPECT_TRUE(std::filesystem::exists(out));
  EXPECT_TRUE(std::filesystem::exists(std::filesystem::path(out).replace_extension(".xdmf")));
  // The summary: "N discs, B pore-springs", "S steps to", "finished after S steps",
  // "step loop T s: R M particle-steps/s, I M interaction-steps/s".
  std::smatch m;
  const std::string num = "([0-9.eE+-]+)";
  ASSERT_TRUE(std::regex_search(said, m, std::regex("([0-9]+) discs, ([0-9]+) pore-springs"))) << said;
  const double discs = std::stod(m[1]), bonds = std::stod(m[2]);
  ASSERT_TRUE(std::regex_search(said, m, std::regex("([0-9]+) steps to"))) << said;
  const double planned = std::stod(m[1]);
  ASSERT_TRUE(std::regex_search(said, m, std::regex("finished after ([0-9]+) steps"))) << said;
  const double steps = std::stod(m[1]);
  ASSERT_TRUE(std::regex_search(said, m, std::regex("step loop " + num + " s: " + num + " M particle-steps/s, " + num +
                                                    " M interaction-steps/s")))
      << said;
  const double seconds = std::stod(m[1]), rate = std::stod(m[2]) * 1e6, pair_rate = std::stod(m[3]) * 1e6;
  EXPECT_EQ(steps, planned);  // 0.4 ms at the Δt it printed, all of them run
  ASSERT_GT(seconds, 0.0);
  // The rate is discs × steps / step-loop time; each number is printed to 6 significant
  // digits (≤ 5e-6 relative each), so 1e-4 is ample.
  EXPECT_NEAR(rate / (discs * steps / seconds), 1.0, 1e-4) << said;
  // Interactions per disc (bonds, cracked or not, and contacts) are at least the bonds per disc.
  EXPECT_GE(pair_rate / rate, bonds / discs) << said;
}

TEST(Scenario, BadRecordsAreOneLineErrorsWithStatusTwo) {
  const std::string with_record = replaced(
      kBlock, "  platen: {velocity: 0.5 m/s}",
      "  ground_motion: {apply: body, kind: record, file: RECORD, format: FORMAT, unit: g, dt: 0.01 s}");
  auto scenario_for = [&](const std::string& record, const std::string& format) {
    return replaced(replaced(with_record, "RECORD", record), "FORMAT", format);
  };
  // Missing file.
  EXPECT_NE(error_of(scenario_for("/nonexistent/quake.AT2", "at2")).find("/nonexistent/quake.AT2"), std::string::npos);
  // NPTS not matching the values.
  const mdem::test::ScratchDir dir;
  const std::string short_at2 = write_temp(dir, "mdem_short.AT2",
                                           "PEER\nX\nACCELERATION TIME HISTORY IN UNITS OF G\n"
                                           "NPTS=  10, DT= .01000 SEC\n  .1E-01  .2E-01\n");
  const std::string e1 = error_of(scenario_for(short_at2, "at2"));
  EXPECT_NE(e1.find("mdem_short.AT2:"), std::string::npos) << e1;
  EXPECT_NE(e1.find("NPTS"), std::string::npos) << e1;
  // Non-numeric value in a text record, with its line.
  const std::string bad_csv = write_temp(dir, "mdem_bad.csv", "time,acc\n0.0,0.01\n0.01,abc\n");
  const std::string e2 = error_of(scenario_for(bad_csv, "csv"));
  EXPECT_NE(e2.find("mdem_bad.csv:3"), std::string::npos) << e2;
  // Through the CLI: status 2 and one line.
  std::string err;
  const std::string bad = write_temp(dir, "mdem_bad_record.yaml", scenario_for(bad_csv, "csv"));
  EXPECT_EQ(run_cli(dir, "run " + bad + " -o " + (dir / "bad_record.h5").string(), &err), 2);
  EXPECT_EQ(std::count(err.begin(), err.end(), '\n'), 1) << err;
}

TEST(Scenario, BadCommandLineIsOneLineWithStatusTwo) {
  const mdem::test::ScratchDir dir;
  std::string err;
  EXPECT_EQ(run_cli(dir, "run /nonexistent/scenario.yaml", &err), 2);
  EXPECT_EQ(std::count(err.begin(), err.end(), '\n'), 1) << err;
  EXPECT_NE(err.find("/nonexistent/scenario.yaml"), std::string::npos) << err;
  EXPECT_EQ(run_cli(dir, "run --threads 0 " + std::string(MDEM_TEST_DATA) + "/block-inline.yaml", &err), 2);
  EXPECT_EQ(run_cli(dir, "--help", &err), 0);
}
