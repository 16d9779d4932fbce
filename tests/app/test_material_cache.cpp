// A mix.yaml as a member's material: `mdem run` calibrates it for the member's packing and disc
// size and keeps the result under $XDG_CACHE_HOME/mdem (app/material_cache.hpp). A tiny mix (one
// seed, a 5 × 8 disc specimen) calibrates in seconds.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <csignal>
#include <cstring>
#include <cstdlib>
#include <thread>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "app/material_cache.hpp"
#include "app/mix_file.hpp"
#include "app/scenario.hpp"
#include "scratch_dir.hpp"

using namespace mdem;
namespace fs = std::filesystem;

namespace {

std::string read_text(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

const std::string kTinyMix =
    "mix: tiny\n"
    "youngs_modulus: 30 GPa\n"
    "poisson_ratio: 0.2\n"
    "density: 2400 kg/m3\n"
    "compressive_strength: 30 MPa\n"
    "tensile_strength: 3 MPa\n"
    "gravel: {packing: triangular, diameter: 10 mm}\n"
    "specimen: {width: 50 mm, height: 80 mm, thickness: 100 mm}\n"
    "seeds: [1]\n";

// A lattice block of 10 mm discs between platens made of the mix.
const std::string kScenario =
    "name: mix as material\n"
    "structure: {template: block, nx: 8, nz: 8, diameter: 10 mm, thickness: 0.1 m, support: platens}\n"
    "materials: {concrete: tiny.mix.yaml}\n"
    "load: {gravity: off, platen: {velocity: 0.1 m/s}}\n"
    "duration: 0.1 ms\n";

// The complete entries (folders not ending in .partial) of a cache folder.
std::vector<fs::path> entries(const fs::path& cache) {
  std::vector<fs::path> out;
  if (!fs::exists(cache)) return out;
  for (const auto& e : fs::directory_iterator(cache))
    if (e.is_directory() && e.path().extension() != ".partial") out.push_back(e.path());
  return out;
}

// `mdem run` with XDG_CACHE_HOME and HOME in the scratch folder; stderr in *err. --force: the
// tests run the scenario again into the same run.h5 to see the cache hit.
int run_with_cache(const test::ScratchDir& dir, std::string* err) {
  const std::string cmd = "XDG_CACHE_HOME=" + (dir / "xdg").string() + " HOME=" + (dir / "home").string() + " " +
                          std::string(MDEM_BINARY) + " run " + (dir / "s.yaml").string() + " -q --force --threads 1 -o " +
                          (dir / "run.h5").string() + " > " + (dir / "out.txt").string() + " 2> " +
                          (dir / "err.txt").string();
  const int status = std::system(cmd.c_str());
  *err = read_text(dir / "err.txt");
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

// Starts the same `mdem run` as run_with_cache in the background (stdout and stderr to a file).
pid_t spawn_with_cache(const test::ScratchDir& dir) {
  const pid_t pid = ::fork();
  if (pid == 0) {
    const std::string cmd = "XDG_CACHE_HOME=" + (dir / "xdg").string() + " HOME=" + (dir / "home").string() +
                            " exec " + std::string(MDEM_BINARY) + " run " + (dir / "s.yaml").string() +
                            " -q --threads 1 -o " + (dir / "run.h5").string() + " > " +
                            (dir / "killed.txt").string() + " 2>&1";
    ::execl("/bin/sh", "sh", "-c", cmd.c_str(), static_cast<char*>(nullptr));
    ::_exit(127);
  }
  return pid;
}

}  // namespace

// Killed (SIGKILL) while it calibrates: no entry is left that a later run would trust, only the
// .partial folder with the journal of the finished virtual tests; the next run recalls them and
// completes the entry.
TEST(MaterialCache, KilledCalibrationLeavesNoEntryAndResumesFromItsJournal) {
  test::ScratchDir dir;
  std::ofstream(dir / "tiny.mix.yaml") << kTinyMix;
  std::ofstream(dir / "s.yaml") << kScenario;
  const fs::path cache = dir / "xdg" / "mdem";
  const pid_t pid = spawn_with_cache(dir);
  // Wait for one whole journal record (calibrate/journal.cpp: an 8-byte magic, then
  // [u64 payload size][u64 key][payload][u64 checksum]): a record cut by the kill is dropped.
  const auto one_record = [](const fs::path& p) {
    std::ifstream in(p, std::ios::binary);
    char head[16];
    if (!in.read(head, sizeof head)) return false;
    uint64_t payload = 0;
    std::memcpy(&payload, head + 8, 8);
    std::error_code ec;
    return fs::file_size(p, ec) >= 32 + payload;
  };
  fs::path journal;
  const auto until = std::chrono::steady_clock::now() + std::chrono::seconds(60);
  while (journal.empty() && std::chrono::steady_clock::now() < until) {
    std::error_code ec;
    if (fs::exists(cache, ec))
      for (const auto& e : fs::directory_iterator(cache, ec))
        if (e.path().extension() == ".partial" && one_record(e.path() / "calibration.journal"))
          journal = e.path() / "calibration.journal";
    if (journal.empty()) std::this_thread::sleep_for(std::chrono::milliseconds(2));
  }
  ::kill(pid, SIGKILL);
  int status = 0;
  ::waitpid(pid, &status, 0);
  ASSERT_FALSE(journal.empty()) << read_text(dir / "killed.txt");
  if (!entries(cache).empty()) GTEST_SKIP() << "the calibration finished before the kill; nothing to resume";
  ASSERT_TRUE(WIFSIGNALED(status)) << read_text(dir / "killed.txt");
  EXPECT_TRUE(fs::exists(journal));

  std::string err;
  ASSERT_EQ(run_with_cache(dir, &err), 0) << err;
  EXPECT_NE(err.find("resuming: "), std::string::npos) << err;
  EXPECT_NE(err.find("finished virtual tests in " + journal.string() + " are recalled"), std::string::npos) << err;
  ASSERT_EQ(entries(cache).size(), 1u);
  EXPECT_TRUE(fs::exists(entries(cache)[0] / "material.yaml"));
  EXPECT_FALSE(fs::exists(journal.parent_path())) << "the .partial folder became the entry";
}

// First run: one entry made (and said so); second run: the same entry, not recalibrated (its
// material.yaml untouched, stderr says "cached"); a changed mix: a second entry. All under
// $XDG_CACHE_HOME/mdem, nothing under $HOME/.cache.
TEST(MaterialCache, MixMaterialIsCalibratedOnceAndReused) {
  test::ScratchDir dir;
  std::ofstream(dir / "tiny.mix.yaml") << kTinyMix;
  std::ofstream(dir / "s.yaml") << kScenario;
  const fs::path cache = dir / "xdg" / "mdem";

  std::string err;
  ASSERT_EQ(run_with_cache(dir, &err), 0) << err;
  EXPECT_NE(err.find("calibrating " + (dir / "tiny.mix.yaml").string() + " on a triangular lattice of 10 mm discs"),
            std::string::npos)
      << err;
  EXPECT_NE(err.find("virtual tests"), std::string::npos) << err;
  std::vector<fs::path> made = entries(cache);
  ASSERT_EQ(made.size(), 1u) << err;
  const fs::path material = made[0] / "material.yaml";
  ASSERT_TRUE(fs::exists(material));
  EXPECT_FALSE(fs::exists(made[0] / "calibration.journal")) << "the journal goes once the entry is complete";
  EXPECT_FALSE(fs::exists(dir / "home" / ".cache")) << "XDG_CACHE_HOME wins over HOME";
  const auto written = fs::last_write_time(material);
  const std::string content = read_text(material);
  EXPECT_NE(content.find("packing: triangular"), std::string::npos);
  EXPECT_NE(content.find("mean_diameter: 0.01 m"), std::string::npos) << "calibrated at the member's disc size";

  ASSERT_EQ(run_with_cache(dir, &err), 0) << err;
  EXPECT_NE(err.find("using cached material " + material.string()), std::string::npos) << err;
  EXPECT_EQ(err.find("calibrating"), std::string::npos) << err;
  EXPECT_EQ(entries(cache).size(), 1u);
  EXPECT_EQ(fs::last_write_time(material), written) << "not recalibrated";
  EXPECT_EQ(read_text(material), content);

  // Another tensile strength: another key, another entry; the first stays.
  std::string changed = kTinyMix;
  changed.replace(changed.find("3 MPa"), 5, "2.8 MPa");
  std::ofstream(dir / "tiny.mix.yaml") << changed;
  ASSERT_EQ(run_with_cache(dir, &err), 0) << err;
  EXPECT_NE(err.find("calibrating"), std::string::npos) << err;
  EXPECT_EQ(entries(cache).size(), 2u);
  EXPECT_EQ(fs::last_write_time(material), written);
}

// The key: the mix's bytes, the packing, the member's disc size and grading relative to it, and
// the physics version; the calibration's specimen keeps the mix's size in disc diameters.
TEST(MaterialCache, KeyAndScaledSpecimen) {
  const calibrate::Mix mix = app::parse_mix(kTinyMix, "tiny.mix.yaml");
  const auto lattice10 = structures::PackingSpec::triangular_lattice(0.010);
  const auto lattice20 = structures::PackingSpec::triangular_lattice(0.020);
  const auto random = structures::PackingSpec::random_sizes(0.008, 0.012);
  const auto random_wide = structures::PackingSpec::random_sizes(0.006, 0.014);
  const uint64_t k = app::cache_key(kTinyMix, lattice10);
  EXPECT_EQ(app::cache_key(kTinyMix, lattice10), k);
  EXPECT_NE(app::cache_key(kTinyMix + "# a comment\n", lattice10), k);
  EXPECT_NE(app::cache_key(kTinyMix, lattice20), k);
  EXPECT_NE(app::cache_key(kTinyMix, random), k);
  EXPECT_NE(app::cache_key(kTinyMix, random_wide), app::cache_key(kTinyMix, random));  // same mean, other grading

  const calibrate::Mix at20 = app::mix_for_packing(mix, lattice20);
  EXPECT_TRUE(at20.specimen.triangular);
  EXPECT_DOUBLE_EQ(at20.specimen.diameter, 0.020);
  EXPECT_DOUBLE_EQ(at20.specimen.width, 0.100);   // 5 diameters, as the mix
  EXPECT_DOUBLE_EQ(at20.specimen.height, 0.160);  // 8 diameters
  EXPECT_DOUBLE_EQ(at20.specimen.thickness, mix.specimen.thickness);
  const calibrate::Mix rnd = app::mix_for_packing(mix, random);
  EXPECT_FALSE(rnd.specimen.triangular);
  EXPECT_DOUBLE_EQ(rnd.specimen.sizes.min_diameter, 0.008);
  EXPECT_DOUBLE_EQ(rnd.specimen.sizes.max_diameter, 0.012);
  EXPECT_DOUBLE_EQ(rnd.specimen.width, 0.050);  // mean 10 mm, as the mix's lattice
}

// `packing: {diameter: D}` with a mix material: the mix's gravel scaled by D / (its mean), for the
// member and for the calibration alike (8–10 mm at D = 18 mm: 16–20 mm), the specimen scaled by
// the same factor (50 × 80 mm → 100 × 160 mm); the material is used at the size it was
// calibrated at, so there is nothing to warn of.
TEST(MaterialCache, DefaultPackingOfAMixIsItsGradingScaled) {
  test::ScratchDir dir;
  std::string mix = kTinyMix;
  mix.replace(mix.find("{packing: triangular, diameter: 10 mm}"), 38, "{min_diameter: 8 mm, max_diameter: 10 mm}");
  std::ofstream(dir / "random.mix.yaml") << mix;
  const std::string scenario =
      "structure: {template: specimen, width: 100 mm, height: 200 mm, thickness: 100 mm, packing: {diameter: 18 mm}}\n"
      "materials: {concrete: random.mix.yaml}\n"
      "load: {gravity: off, platen: {velocity: 0.1 m/s}}\n"
      "duration: 0.1 ms\n";
  app::ScenarioOptions options;
  options.cache_dir = (dir / "cache").string();
  std::vector<std::string> notes;
  options.note = [&](const std::string& s) { notes.push_back(s); };
  const app::Scenario sc = app::load_scenario_text(scenario, (dir / "s.yaml").string(), options);
  ASSERT_FALSE(notes.empty());
  EXPECT_NE(notes[0].find("on a random packing of 16 mm to 20 mm discs (mean 18 mm) (specimen 100 mm x 160 mm"),
            std::string::npos)
      << notes[0];
  const solver::Assembly& a = sc.model.assembly;
  const int32_t specimen = static_cast<int32_t>(
      std::find(a.division_names.begin(), a.division_names.end(), "specimen") - a.division_names.begin());
  int n = 0;
  for (std::size_t k = 0; k < a.size(); ++k)
    if (a.division[k] == specimen) {
      EXPECT_GE(2.0 * a.radius[k], 0.016 * (1 - 1e-9));
      EXPECT_LE(2.0 * a.radius[k], 0.020 * (1 + 1e-9));
      ++n;
    }
  EXPECT_GT(n, 40);
  EXPECT_TRUE(sc.warnings.empty()) << sc.warnings.front();
  const std::vector<fs::path> made = entries(dir / "cache");
  ASSERT_EQ(made.size(), 1u);
  const std::string text = read_text(made[0] / "material.yaml");
  EXPECT_NE(text.find("packing: random"), std::string::npos);
  EXPECT_NE(text.find("specimen: {width: 0.1 m, height: 0.16 m}"), std::string::npos) << text;
}
