// Nothing wrong passes as a result (issue 15): output paths checked before any work, locks that
// keep two processes off one output, numbers checked at their key. The mdem binary is run on
// small generated inputs in the test's scratch folder; each refusal must exit 2 with one located
// line naming the key or path, leave no output behind and leave existing files byte-identical.
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/file.h>
#include <sys/resource.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <fcntl.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <sstream>
#include <thread>

#include "app/yaml_reader.hpp"
#include "h5/file.hpp"
#include "mdem/input_error.hpp"
#include "scratch_dir.hpp"

namespace fs = std::filesystem;

namespace {

const fs::path kSource = fs::path(MDEM_TEST_DATA).parent_path().parent_path();

std::string read_text(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

std::string replaced(std::string text, const std::string& from, const std::string& to) {
  const auto at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  if (at != std::string::npos) text.replace(at, from.size(), to);
  return text;
}

// A checksum of the file's bytes and its kind (so a device replaced by a file shows too).
std::string fingerprint(const fs::path& p) {
  struct stat st {};
  if (::lstat(p.c_str(), &st) != 0) return "missing";
  if (!S_ISREG(st.st_mode)) return "mode " + std::to_string(st.st_mode & S_IFMT);
  const std::string bytes = read_text(p);
  return "file " + std::to_string(bytes.size()) + " " + std::to_string(std::hash<std::string>{}(bytes));
}

struct Cli {
  int status = -1;
  std::string err, out;
};

// Runs `mdem ARGS` in `dir` (the shell's cwd), stdout and stderr into files of the scratch folder.
Cli run_mdem(const mdem::test::ScratchDir& dir, const std::string& args) {
  const std::string cmd = "cd " + dir.path().string() + " && " + std::string(MDEM_BINARY) + " " + args + " > " +
                          (dir / "stdout.txt").string() + " 2> " + (dir / "stderr.txt").string() + " < /dev/null";
  const int status = std::system(cmd.c_str());
  Cli c;
  c.status = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  c.err = read_text(dir / "stderr.txt");
  c.out = read_text(dir / "stdout.txt");
  fs::remove(dir / "stderr.txt");
  fs::remove(dir / "stdout.txt");
  return c;
}

// tests/data/block-inline.yaml: 240 discs between platens, 0.4 ms in well under a second.
std::string block() { return read_text(fs::path(MDEM_TEST_DATA) / "block-inline.yaml"); }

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

// A soft block of 70 discs on shaking ground (Δt ≈ 2e-5 s, as in test_sweep.cpp), 2 ms long;
// its ground motion on line 10.
std::string soft_block(const std::string& motion) {
  return "name: soft block\n"
         "seed: 1\n"
         "structure: {template: block, nx: 5, nz: 14, diameter: 50 mm, thickness: 0.1 m, support: ground}\n"
         "materials:\n"
         "  block: {density: 2400 kg/m3, kn_pore: 2e7 N/m, ks_pore: 0.8e7 N/m, kn_contact: 2e7 N/m,\n"
         "          ks_contact: 0.8e7 N/m, alpha: 1.05, beta: 1.002, cohesion: 300 N, pore_friction: 0.5,\n"
         "          contact_friction: 0.5, dashpot_ratio: 0.05}\n"
         "load:\n"
         "  gravity: on\n"
         "  ground_motion: " + motion + "\n"
         "duration: 2 ms\n"
         "output: {frames_every: 1 ms, series_every: 1 ms}\n";
}

// Every file in the folder, so that "nothing left behind" means nothing, lock files included.
std::vector<std::string> listing(const fs::path& dir) {
  std::vector<std::string> names;
  for (const auto& e : fs::directory_iterator(dir)) names.push_back(e.path().filename().string());
  std::sort(names.begin(), names.end());
  return names;
}

std::string joined(const std::vector<std::string>& v) {
  std::string s;
  for (const auto& x : v) s += x + " ";
  return s;
}

// One refusal: the command, the status, what the one line must contain (each piece).
struct Case {
  const char* name;
  std::string input_name, input_text;  // written into the scratch folder first ("" for none)
  std::string args;
  std::vector<std::string> says;
  int status = 2;
  int lines = 1;  // 2 for a record: its "as read" line comes before a refusal that needs Δt
};

void expect_refusal(const mdem::test::ScratchDir& dir, const Case& c) {
  if (!c.input_name.empty()) std::ofstream(dir / c.input_name) << c.input_text;
  const std::vector<std::string> before = listing(dir.path());
  const Cli r = run_mdem(dir, c.args);
  EXPECT_EQ(r.status, c.status) << c.name << ": mdem " << c.args << "\n" << r.err;
  // One line: the message, and nothing printed before it (no run started).
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), c.lines) << c.name << "\n" << r.err;
  for (const std::string& piece : c.says) EXPECT_NE(r.err.find(piece), std::string::npos) << c.name << ": " << r.err;
  EXPECT_EQ(joined(listing(dir.path())), joined(before)) << c.name << ": files appeared or went";
}

}  // namespace

// The numbers of issue 15, each refused at its key with a location, before a file is written.
TEST(CheckedNumbers, AbsurdValuesAreRefusedAtTheirKeyAndWriteNothing) {
  const mdem::test::ScratchDir dir;
  const std::string b = block();
  const std::vector<Case> cases = {
      {"duration 1e300 s", "a.yaml", replaced(b, "duration: 0.4 ms", "duration: 1e300 s"), "run a.yaml -q -o a.h5",
       {"a.yaml:27:11: duration: expected a positive time up to 1e+06 s, got \"1e300 s\""}},
      {"duration 1e6 s: too many steps", "a.yaml", replaced(b, "duration: 0.4 ms", "duration: 1e6 s"),
       "run a.yaml -q -o a.h5", {"a.yaml:27:11: duration: expected at most 1e+10 steps"}},
      {"--duration 1e13", "b.yaml", b, "run b.yaml -q -o b.h5 --duration 1e13", {"--duration: expected a positive time up to 1e+06 s"}},
      {"--duration nan", "c.yaml", b, "run c.yaml -q -o c.h5 --duration nan", {"--duration", "nan"}},
      {"--duration inf", "c.yaml", b, "run c.yaml -q -o c.h5 --duration inf", {"--duration", "inf"}},
      {"time_step.dt 1e-300 s", "d.yaml", b + "time_step: {dt: 1e-300 s}\n", "run d.yaml -q -o d.h5",
       {"d.yaml:29:17: time_step.dt: expected a time from 1e-12 to 1 s, got \"1e-300 s\""}},
      {"time_step.dt 1e-9 s: too many steps", "d.yaml",
       replaced(b, "duration: 0.4 ms", "duration: 100 s") + "time_step: {dt: 1e-9 s}\n", "run d.yaml -q -o d.h5",
       {"d.yaml:29:17: time_step.dt: expected at most 1e+10 steps"}},
      {"density 1e-300 kg/m3", "e.yaml", replaced(b, "density: 2400 kg/m3", "density: 1e-300 kg/m3"),
       "run e.yaml -q -o e.h5", {"e.yaml:13:14: materials.concrete.density: expected a density from 100 to"}},
      {"--checkpoint-every 1", "f.yaml", b, "run f.yaml -q -o f.h5 --checkpoint-every 1",
       {"--checkpoint-every: expected at least 100 steps"}},
      {"--checkpoint-every 0.1s", "f.yaml", b, "run f.yaml -q -o f.h5 --checkpoint-every 0.1s",
       {"--checkpoint-every: expected at least"}},
      {"frames_every: a frame a step for 1e13 s", "g.yaml",
       replaced(replaced(b, "duration: 0.4 ms", "duration: 1 s"), "frames_every: 0.1 ms", "frames_every: 1e-8 s"),
       "run g.yaml -q -o g.h5", {"g.yaml:28:24: output.frames_every: expected at most 1e+05 frames"}},
      {"series_every: 1 us for 1000 s", "gs.yaml",
       replaced(replaced(b, "duration: 0.4 ms", "duration: 1000 s"), "frames_every: 0.1 ms, series_every: 10 us",
                "frames_every: 1 s, series_every: 1 us"),
       "run gs.yaml -q -o gs.h5", {"gs.yaml:28:", "output.series_every: expected at most 1e+08 rows of time series"}},
      {"youngs_modulus 1e300 GPa in a mix", "h.mix.yaml", replaced(kTinyMix, "30 GPa", "1e300 GPa"),
       "calibrate h.mix.yaml -o h.material.yaml", {"h.mix.yaml:2:17: youngs_modulus: expected a pressure from"}},
      {"seeds [1, 1]", "i.mix.yaml", replaced(kTinyMix, "seeds: [1]", "seeds: [1, 1]"),
       "calibrate i.mix.yaml -o i.material.yaml", {"i.mix.yaml:9:12: seeds[1]: expected seeds that differ"}},
      {"a missing material file", "j.yaml",
       replaced(b, "  concrete:\n    density: 2400 kg/m3", "  concrete: nowhere.material.yaml\n  default:\n    density: 2400 kg/m3"),
       "run j.yaml -q -o j.h5", {"j.yaml:", "nowhere.material.yaml"}},
  };
  for (const Case& c : cases) expect_refusal(dir, c);
}

// The same on the RC pier of Fig. 10 (its bundled material by absolute path) and the block.
TEST(CheckedNumbers, TemplateAndLoadValuesAreRefusedAtTheirKey) {
  const mdem::test::ScratchDir dir;
  const std::string pier = replaced(read_text(kSource / "scenarios/paper/fig10-rc-short-rebars-sine.yaml"),
                                    "../../materials/", (kSource / "materials").string() + "/");
  const std::string b = block();
  const std::vector<Case> cases = {
      {"rebars.cover wider than half the pier", "c.yaml", replaced(pier, "cover: 125 mm", "cover: 600 mm"),
       "run c.yaml -q -o c.h5", {"c.yaml:15:", "structure.rebars.cover: expected less than half the width (0.5 m), got 600 mm"}},
      {"cycles 1e15", "y.yaml", replaced(pier, "cycles: 5,", "cycles: 1e15,"), "run y.yaml -q -o y.h5",
       {"y.yaml:22:", "load.ground_motion.cycles: expected a positive number up to 125000, got \"1e15\""}},
      {"sine period 1e-300 s", "q.yaml", replaced(pier, "period: 0.2 s", "period: 1e-300 s"), "run q.yaml -q -o q.h5",
       {"q.yaml:22:", "load.ground_motion.period: expected a time from 0.0001 to 10000 s"}},
      {"nx 1e9", "n.yaml", replaced(b, "nx: 12", "nx: 1000000000"), "run n.yaml -q -o n.h5",
       {"n.yaml:6:7: structure.nx: expected a whole number from 1 to 10000000"}},
      {"a mix of 1e300 GPa as a member's material", "m.yaml",
       replaced(pier, (kSource / "materials/c30-triangular.material.yaml").string(), "x.mix.yaml"),
       "run m.yaml -q -o m.h5", {"x.mix.yaml:2:17: youngs_modulus: expected a pressure from 0.01 to 1000 GPa"}},
  };
  std::ofstream(dir / "x.mix.yaml") << replaced(kTinyMix, "30 GPa", "1e300 GPa");
  for (const Case& c : cases) expect_refusal(dir, c);
}

// A frame cadence below Δt is allowed (a frame every step) but said, at its key.
TEST(CheckedNumbers, FramesEveryBelowTheTimeStepIsAWarning) {
  const mdem::test::ScratchDir dir;
  std::ofstream(dir / "s.yaml") << replaced(block(), "frames_every: 0.1 ms", "frames_every: 1e-8 s");
  const Cli r = run_mdem(dir, "run s.yaml -q -o s.h5");
  EXPECT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.err.find("warning: s.yaml:28:24: output.frames_every: 1e-08 s is shorter than dt"), std::string::npos)
      << r.err;
  EXPECT_TRUE(fs::exists(dir / "s.h5"));
}

TEST(CheckedNumbers, StagesNanIsRefused) {
  const mdem::test::ScratchDir dir;
  std::ofstream(dir / "s.yaml") << block();
  ASSERT_EQ(run_mdem(dir, "run s.yaml -q -o s.h5").status, 0);
  for (const char* bad : {"nan", "0.1,inf", "-1"}) {
    const Cli r = run_mdem(dir, std::string("report s.h5 -o rep --no-pdf --no-animation --stages ") + bad);
    EXPECT_EQ(r.status, 2) << bad << ": " << r.err;
    EXPECT_NE(r.err.find("--stages: expected times"), std::string::npos) << r.err;
    EXPECT_FALSE(fs::exists(dir / "rep")) << bad;
  }
}

// Output paths of `mdem run`: each refused at once, and whatever was there is left as it was.
TEST(OutputPaths, RunRefusesDevicesFoldersItsInputOtherKindsAndEarlierResultsWithoutForce) {
  const mdem::test::ScratchDir dir;
  std::ofstream(dir / "s.yaml") << block();
  ASSERT_EQ(::mkfifo((dir / "pipe.h5").c_str(), 0644), 0);
  fs::create_directories(dir / "folder");
  std::ofstream(dir / "notes.h5") << "my notes, not a run\n";
  std::ofstream(dir / "view.xdmf") << "<?xml version=\"1.0\"?><Xdmf/>\n";
  std::ofstream(dir / "scenario.h5") << block();  // a scenario that happens to end in .h5
  fs::create_symlink("/dev/null", dir / "null.h5");
  {
    mdem::h5::File foreign((dir / "foreign.h5").string(), mdem::h5::File::Mode::create);
    foreign.write<double>("/data", {1.0, 2.0, 3.0});
    foreign.close();
  }
  const struct {
    std::string args, path;
    std::vector<std::string> says;
  } cases[] = {
      {"run s.yaml -q -o /dev/null", "/dev/null", {"-o /dev/null: is a character device", "not replacing it"}},
      {"run s.yaml -q -o null.h5", "/dev/null", {"-o null.h5: is a character device"}},
      {"run s.yaml -q -o pipe.h5", (dir / "pipe.h5").string(), {"-o pipe.h5: is a FIFO"}},
      {"run s.yaml -q -o folder", (dir / "folder").string(), {"-o folder: is a folder"}},
      {"run scenario.h5 -q -o scenario.h5", (dir / "scenario.h5").string(), {"is the input file"}},
      {"run s.yaml -q -o view.xdmf", (dir / "view.xdmf").string(), {"-o view.xdmf: expected a NAME.h5 name"}},
      {"run s.yaml -q -o s.yaml", (dir / "s.yaml").string(), {"-o s.yaml: expected a NAME.h5 name"}},
      {"run s.yaml -q -o notes.h5 --force", (dir / "notes.h5").string(), {"-o notes.h5: exists and is not an HDF5 file"}},
      {"run s.yaml -q -o foreign.h5 --force", (dir / "foreign.h5").string(),
       {"-o foreign.h5: exists and is an HDF5 file that is not an mdem run"}},
  };
  for (const auto& c : cases) {
    const std::string before = fingerprint(c.path);
    const std::vector<std::string> files = listing(dir.path());
    const Cli r = run_mdem(dir, c.args);
    EXPECT_EQ(r.status, 2) << c.args << "\n" << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
    for (const auto& piece : c.says) EXPECT_NE(r.err.find(piece), std::string::npos) << c.args << ": " << r.err;
    EXPECT_EQ(fingerprint(c.path), before) << c.args;
    EXPECT_EQ(joined(listing(dir.path())), joined(files)) << c.args;
  }

  // An earlier run: refused without --force (byte-identical), replaced with it.
  ASSERT_EQ(run_mdem(dir, "run s.yaml -q -o run.h5").status, 0);
  const std::string run_before = fingerprint(dir / "run.h5"), xdmf_before = fingerprint(dir / "run.xdmf");
  const Cli again = run_mdem(dir, "run s.yaml -q -o run.h5");
  EXPECT_EQ(again.status, 2) << again.err;
  EXPECT_NE(again.err.find("-o run.h5: holds an mdem run already; not replacing it (--force replaces an existing result)"),
            std::string::npos)
      << again.err;
  EXPECT_EQ(fingerprint(dir / "run.h5"), run_before);
  EXPECT_EQ(fingerprint(dir / "run.xdmf"), xdmf_before);
  const Cli forced = run_mdem(dir, "run s.yaml -q -o run.h5 --force");
  EXPECT_EQ(forced.status, 0) << forced.err;
  EXPECT_FALSE(fs::exists(dir / "run.h5.lock"));
  // NAME.xdmf of another kind is refused even with --force; an XDMF alone (its run gone) is not
  // a result and is replaced.
  std::ofstream(dir / "other.xdmf") << "my notes\n";
  const std::string notes = fingerprint(dir / "other.xdmf");
  const Cli foreign_xdmf = run_mdem(dir, "run s.yaml -q -o other.h5 --force");
  EXPECT_EQ(foreign_xdmf.status, 2) << foreign_xdmf.err;
  EXPECT_NE(foreign_xdmf.err.find("-o other.xdmf: exists and is not an XDMF file"), std::string::npos) << foreign_xdmf.err;
  EXPECT_EQ(fingerprint(dir / "other.xdmf"), notes);
  EXPECT_FALSE(fs::exists(dir / "other.h5"));
  fs::remove(dir / "run.h5");
  EXPECT_EQ(run_mdem(dir, "run s.yaml -q -o run.h5").status, 0);
}

// `mdem calibrate`: every file it would write is checked before the mix's first virtual test.
TEST(OutputPaths, CalibrateChecksEveryOutputBeforeTheFirstVirtualTest) {
  const mdem::test::ScratchDir dir;
  std::ofstream(dir / "q.mix.yaml") << kTinyMix;
  std::ofstream(dir / "other.yaml") << "hello: world\n";
  fs::copy_file(kSource / "materials/c30.material.yaml", dir / "c30.material.yaml");
  std::ofstream(dir / "d.curves.csv") << "my own table\n";
  fs::create_symlink("/dev/null", dir / "null.material.yaml");
  const struct {
    std::string args, path;
    std::vector<std::string> says;
  } cases[] = {
      {"calibrate q.mix.yaml -o /dev/null", "/dev/null", {"-o /dev/null: expected a NAME.material.yaml name"}},
      {"calibrate q.mix.yaml -o null.material.yaml", "/dev/null", {"-o null.material.yaml: is a character device"}},
      {"calibrate q.mix.yaml -o nowhere/q.material.yaml", (dir / "q.mix.yaml").string(),
       {"-o nowhere/q.material.yaml: the folder", "does not exist"}},
      {"calibrate q.mix.yaml -o q.mix.yaml", (dir / "q.mix.yaml").string(), {"-o q.mix.yaml: is the input file"}},
      {"calibrate q.mix.yaml -o .", (dir / "q.mix.yaml").string(), {"-o .: expected a NAME.material.yaml name"}},
      {"calibrate q.mix.yaml -o other.yaml --force", (dir / "other.yaml").string(),
       {"-o other.yaml: exists and is not an mdem material file"}},
      {"calibrate q.mix.yaml -o c30.material.yaml", (dir / "c30.material.yaml").string(),
       {"-o c30.material.yaml: holds an mdem material already", "--force replaces an existing result"}},
      {"calibrate q.mix.yaml -o d.material.yaml --force", (dir / "d.curves.csv").string(),
       {"-o d.curves.csv: exists and is not an mdem curves file"}},
  };
  for (const auto& c : cases) {
    const std::string before = fingerprint(c.path);
    const std::vector<std::string> files = listing(dir.path());
    const Cli r = run_mdem(dir, c.args);
    EXPECT_EQ(r.status, 2) << c.args << "\n" << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
    for (const auto& piece : c.says) EXPECT_NE(r.err.find(piece), std::string::npos) << c.args << ": " << r.err;
    EXPECT_EQ(fingerprint(c.path), before) << c.args;
    EXPECT_EQ(joined(listing(dir.path())), joined(files)) << c.args;
  }
}

// `mdem report` and `mdem demo` write folders: a file there, or an earlier result, is refused.
TEST(OutputPaths, ReportAndDemoRefuseAFileOrAnEarlierResultWithoutForce) {
  const mdem::test::ScratchDir dir;
  std::ofstream(dir / "s.yaml") << block();
  ASSERT_EQ(run_mdem(dir, "run s.yaml -q -o s.h5").status, 0);
  std::ofstream(dir / "notes.txt") << "not a folder\n";
  fs::create_directories(dir / "old");
  std::ofstream(dir / "old/report.html") << "<html>an earlier report</html>\n";
  fs::create_directories(dir / "demo");
  fs::copy_file(dir / "s.h5", dir / "demo/run.h5");
  const struct {
    std::string args, path;
    std::vector<std::string> says;
  } cases[] = {
      {"report s.h5 -o notes.txt --no-pdf --no-animation", (dir / "notes.txt").string(),
       {"-o notes.txt: exists and is a file, not a folder"}},
      {"report s.h5 -o /dev/null --no-pdf --no-animation", "/dev/null", {"-o /dev/null: is a character device"}},
      {"report s.h5 -o old --no-pdf --no-animation", (dir / "old/report.html").string(),
       {"-o old: holds an mdem report", "--force replaces an existing result"}},
      {"demo -o demo --duration 0.0001", (dir / "demo/run.h5").string(),
       {"-o demo: holds an mdem demo", "--force replaces an existing result"}},
      {"demo -o notes.txt --duration 0.0001", (dir / "notes.txt").string(), {"-o notes.txt: exists and is a file"}},
  };
  for (const auto& c : cases) {
    const std::string before = fingerprint(c.path);
    const Cli r = run_mdem(dir, c.args);
    EXPECT_EQ(r.status, 2) << c.args << "\n" << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
    for (const auto& piece : c.says) EXPECT_NE(r.err.find(piece), std::string::npos) << c.args << ": " << r.err;
    EXPECT_EQ(fingerprint(c.path), before) << c.args;
  }
  const std::string old_report = fingerprint(dir / "old/report.html");
  const Cli forced = run_mdem(dir, "report s.h5 -o old --no-pdf --no-animation --force");
  EXPECT_EQ(forced.status, 0) << forced.err;
  EXPECT_NE(fingerprint(dir / "old/report.html"), old_report);
}

// A run.h5 whose discs are nowhere (NaN) is not reported as undamaged.
TEST(OutputPaths, ReportRefusesARunWithNonFinitePositions) {
  const mdem::test::ScratchDir dir;
  std::ofstream(dir / "s.yaml") << block();
  ASSERT_EQ(run_mdem(dir, "run s.yaml -q -o s.h5").status, 0);
  {
    mdem::h5::File f((dir / "s.h5").string(), mdem::h5::File::Mode::write);
    const std::vector<hsize_t> dims = f.dims("/frames/position");
    ASSERT_EQ(dims.size(), 3u);
    std::vector<double> nan(dims[0] * dims[1] * dims[2], std::numeric_limits<double>::quiet_NaN());
    f.remove("/frames/position");
    f.write("/frames/position", nan, dims);
    f.close();
  }
  const Cli r = run_mdem(dir, "report s.h5 -o rep --no-pdf --no-animation");
  EXPECT_EQ(r.status, 2) << r.err << r.out;
  EXPECT_NE(r.err.find("s.h5: /frames/position: frame "), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("the run is not valid"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(dir / "rep/report.html"));
  EXPECT_FALSE(fs::exists(dir / "rep/summary.json"));
}

namespace {

pid_t spawn(const fs::path& dir, const std::vector<std::string>& args, const fs::path& log) {
  std::vector<std::string> all = {MDEM_BINARY};
  all.insert(all.end(), args.begin(), args.end());
  std::vector<char*> argv;
  for (auto& a : all) argv.push_back(a.data());
  argv.push_back(nullptr);
  const pid_t pid = ::fork();
  if (pid == 0) {  // only async-signal-safe calls until exec
    if (::chdir(dir.c_str()) != 0) ::_exit(126);
    const int fd = ::open(log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    if (fd >= 0) {
      ::dup2(fd, 1);
      ::dup2(fd, 2);
    }
    ::execv(argv[0], argv.data());
    ::_exit(127);
  }
  return pid;
}

int exit_code(pid_t pid) {
  int status = 0;
  ::waitpid(pid, &status, 0);
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

}  // namespace

// Two runs to one output started at the same instant: one runs, the other exits 2 at once with
// "another mdem run is writing it" (it used to lose the race inside HDF5 and exit 1, "is the
// folder writable?", having truncated the winner's NAME.partial).
TEST(OutputLock, TwoRunsStartedTogetherOneRunsTheOtherExitsTwo) {
  const mdem::test::ScratchDir dir;
  // block-inline for 20 ms at a tenth of the speed: ~45 000 steps, a second or more, so that
  // the two overlap whatever the machine's load.
  std::ofstream(dir / "s.yaml") << replaced(replaced(block(), "velocity: 0.5 m/s", "velocity: 0.05 m/s"),
                                            "duration: 0.4 ms", "duration: 20 ms");
  for (int round = 0; round < 3; ++round) {
    const pid_t a = spawn(dir.path(), {"run", "s.yaml", "-q", "--threads", "1", "-o", "run.h5", "--force"}, dir / "a.log");
    const pid_t b = spawn(dir.path(), {"run", "s.yaml", "-q", "--threads", "1", "-o", "run.h5", "--force"}, dir / "b.log");
    const int ca = exit_code(a), cb = exit_code(b);
    const std::string la = read_text(dir / "a.log"), lb = read_text(dir / "b.log");
    EXPECT_TRUE((ca == 0 && cb == 2) || (ca == 2 && cb == 0)) << "round " << round << ": " << ca << " " << cb << "\n"
                                                               << la << "\n" << lb;
    const std::string& loser = ca == 2 ? la : lb;
    EXPECT_NE(loser.find("run.h5: another mdem run is writing it"), std::string::npos) << loser;
    EXPECT_EQ(std::count(loser.begin(), loser.end(), '\n'), 1) << loser;
    EXPECT_FALSE(fs::exists(dir / "run.h5.lock"));
    EXPECT_FALSE(fs::exists(dir / "run.h5.partial"));
    EXPECT_TRUE(fs::exists(dir / "run.h5"));
  }
}

// A second calibration to the -o of one under way would share its journal: refused, whether the
// lock is held by a calibration (a tiny mix takes seconds; the lock is taken before the mix is
// read) or by anything else.
TEST(OutputLock, ASecondCalibrationToTheSameOutputExitsTwo) {
  const mdem::test::ScratchDir dir;
  std::ofstream(dir / "q.mix.yaml") << kTinyMix;
  {
    const int fd = ::open((dir / "q.lock").c_str(), O_RDWR | O_CREAT, 0644);
    ASSERT_GE(fd, 0);
    ASSERT_EQ(::flock(fd, LOCK_EX | LOCK_NB), 0);
    const Cli held = run_mdem(dir, "calibrate q.mix.yaml -o q.material.yaml");
    ::close(fd);
    EXPECT_EQ(held.status, 2) << held.err;
    EXPECT_NE(held.err.find("q.material.yaml: another mdem calibrate is writing it"), std::string::npos) << held.err;
    EXPECT_FALSE(fs::exists(dir / "q.journal"));
    fs::remove(dir / "q.lock");
  }
  const pid_t first = spawn(dir.path(), {"calibrate", "q.mix.yaml", "-o", "q.material.yaml"}, dir / "first.log");
  const auto until = std::chrono::steady_clock::now() + std::chrono::seconds(60);
  while (!fs::exists(dir / "q.journal") && std::chrono::steady_clock::now() < until)
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  ASSERT_TRUE(fs::exists(dir / "q.journal")) << read_text(dir / "first.log");
  const Cli second = run_mdem(dir, "calibrate q.mix.yaml -o q.material.yaml");
  const bool first_done = fs::exists(dir / "q.material.yaml");
  ::kill(first, SIGKILL);
  exit_code(first);
  ASSERT_FALSE(first_done) << "the first calibration ended before the second started; no overlap to test";
  EXPECT_EQ(second.status, 2) << second.err;
  EXPECT_NE(second.err.find("q.material.yaml: another mdem calibrate is writing it"), std::string::npos) << second.err;
}

// A full disk while calibrating (a file-size limit stands in for it): exit 5, documented, not 1;
// the lock is released and the journal kept for the same command to resume.
TEST(OutputLock, CalibrationOnAFullDiskExitsFive) {
  const mdem::test::ScratchDir dir;
  std::ofstream(dir / "q.mix.yaml") << kTinyMix;
  const pid_t pid = ::fork();
  if (pid == 0) {
    const rlimit lim{1024, 1024};
    ::setrlimit(RLIMIT_FSIZE, &lim);
    ::signal(SIGXFSZ, SIG_IGN);  // writes past the limit fail with EFBIG, as on a full disk
    if (::chdir(dir.path().c_str()) != 0) ::_exit(126);
    const int fd = ::open("log.txt", O_WRONLY | O_CREAT | O_TRUNC, 0644);
    if (fd >= 0) {
      ::dup2(fd, 1);
      ::dup2(fd, 2);
    }
    ::execl(MDEM_BINARY, MDEM_BINARY, "calibrate", "q.mix.yaml", "-o", "q.material.yaml", static_cast<char*>(nullptr));
    ::_exit(127);
  }
  const int code = exit_code(pid);
  const std::string log = read_text(dir / "log.txt");
  EXPECT_EQ(code, 5) << log;
  EXPECT_NE(log.find("mdem calibrate: output failed: q.journal: cannot write the calibration journal"),
            std::string::npos)
      << log;
  EXPECT_TRUE(fs::exists(dir / "q.journal"));
  EXPECT_FALSE(fs::exists(dir / "q.lock"));
  EXPECT_FALSE(fs::exists(dir / "q.material.yaml"));
}

// The alias bomb of issue 15: nine levels of nine aliases (9^9 values to walk) are refused at once.
TEST(YamlLimits, AnAliasBombIsRefusedWithALocatedError) {
  const std::string bomb = read_text(kSource / "fuzz/seeds/scenario/alias-bomb.yaml");
  ASSERT_NE(bomb.find("&a9"), std::string::npos);
  try {
    mdem::app::Node::load_string(bomb, "bomb.yaml");
    ADD_FAILURE() << "the bomb was accepted";
  } catch (const mdem::InputError& e) {
    const std::string what = e.what();
    EXPECT_EQ(what.rfind("bomb.yaml:", 0), 0u) << what;
    EXPECT_NE(what.find("alias bomb"), std::string::npos) << what;
  }
  // The same shape two levels deep is an ordinary file.
  EXPECT_NO_THROW(mdem::app::Node::load_string("a: &a [1, 2]\nb: [*a, *a]\n", "small.yaml"));
}

// Every key family goes through the one checked conversion (app/input_ranges.hpp): one case per
// family, each a slip of a unit or an exponent, refused at its key with file:line:column before
// anything is built or written.
TEST(CheckedNumbers, EveryKeyFamilyIsRangeCheckedAtItsKey) {
  const mdem::test::ScratchDir dir;
  const std::string b = block();
  const std::string pier = replaced(read_text(kSource / "scenarios/paper/fig10-rc-short-rebars-sine.yaml"),
                                    "../../materials/", (kSource / "materials").string() + "/");
  const std::string impulse = "  ground_motion: {apply: body, kind: impulse, amplitude: 1 g, duration: 1 ms}\n";
  const std::string with_impulse = replaced(b, "  platen: {velocity: 0.5 m/s}\n", "  platen: {velocity: 0.5 m/s}\n" + impulse);
  const std::string c30 = read_text(kSource / "materials/c30-triangular.material.yaml");
  std::ofstream(dir / "bad.material.yaml") << replaced(c30, "kn_pore: ", "kn_pore: 1e30 N/m #");
  const std::vector<Case> cases = {
      // scenario.yaml: lengths, counts, inline micro-parameters, loads, numerics, output.
      {"disc diameter 20 m", "a.yaml", replaced(b, "diameter: 10 mm", "diameter: 20 m"), "run a.yaml -q -o a.h5",
       {"a.yaml:8:13: structure.diameter: expected a length from 0.1 to 10000 mm, got \"20 m\""}},
      {"member thickness 1e5 m", "a.yaml", replaced(b, "thickness: 0.1 m", "thickness: 1e5 m"), "run a.yaml -q -o a.h5",
       {"a.yaml:9:14: structure.thickness: expected a length from 0.001 to 1000 m"}},
      {"seed -3", "a.yaml", replaced(b, "seed: 3", "seed: -3"), "run a.yaml -q -o a.h5",
       {"a.yaml:3:7: seed: expected a whole number from 0 to 9007199254740992"}},
      {"kn_pore 1.6e30 N/m", "a.yaml", replaced(b, "kn_pore: 1.6e9 N/m", "kn_pore: 1.6e30 N/m"), "run a.yaml -q -o a.h5",
       {"a.yaml:14:14: materials.concrete.kn_pore: expected a positive stiffness up to 1e+16 N/m"}},
      {"alpha 5", "a.yaml", replaced(b, "alpha: 1.05", "alpha: 5"), "run a.yaml -q -o a.h5",
       {"a.yaml:18:12: materials.concrete.alpha: expected a number from 1 to 3, got \"5\""}},
      {"pore_friction 1e9", "a.yaml", replaced(b, "pore_friction: 0.5", "pore_friction: 1e9"), "run a.yaml -q -o a.h5",
       {"a.yaml:21:20: materials.concrete.pore_friction: expected a non-negative number up to 10"}},
      {"gravity 1e5 m/s2", "a.yaml", replaced(b, "gravity: off", "gravity: 1e5 m/s2"), "run a.yaml -q -o a.h5",
       {"a.yaml:25:12: load.gravity: expected a non-negative acceleration up to 98.0665 m/s2"}},
      {"platen velocity 5 km/s", "a.yaml", replaced(b, "velocity: 0.5 m/s", "velocity: 5000 m/s"), "run a.yaml -q -o a.h5",
       {"a.yaml:26:22: load.platen.velocity: expected a positive velocity up to 100 m/s"}},
      {"impulse amplitude 100 g", "a.yaml", replaced(with_impulse, "amplitude: 1 g", "amplitude: 100 g"),
       "run a.yaml -q -o a.h5", {"a.yaml:27:", "load.ground_motion.amplitude: expected an acceleration from -10 to 10 g"}},
      {"damping ratio 2", "a.yaml", b + "damping: {ratio: 2}\n", "run a.yaml -q -o a.h5",
       {"a.yaml:29:18: damping.ratio: expected a non-negative number up to 1, got \"2\""}},
      {"time_step.safety 0", "a.yaml", b + "time_step: {safety: 0}\n", "run a.yaml -q -o a.h5",
       {"a.yaml:29:21: time_step.safety: expected a positive number up to 1"}},
      {"threads 5000", "a.yaml", b + "threads: 5000\n", "run a.yaml -q -o a.h5",
       {"a.yaml:29:10: threads: expected a whole number from 1 to 1024"}},
      {"pier bar_diameter 1 m", "p.yaml", replaced(pier, "bar_diameter: 25 mm", "bar_diameter: 1 m"),
       "run p.yaml -q -o p.h5", {"p.yaml:15:", "structure.rebars.bar_diameter: expected a length from 1 to 200 mm"}},
      {"pier top_mass 1e12 kg", "p.yaml", replaced(pier, "top_mass: 35000 kg", "top_mass: 1e12 kg"),
       "run p.yaml -q -o p.h5", {"p.yaml:21:13: load.top_mass: expected a mass from 0.001 to 1e+09 kg"}},
      {"pier scale_to_pga 50 g", "p.yaml", replaced(pier, "ramp_cycles: 1}", "ramp_cycles: 1, scale_to_pga: 50 g}"),
       "run p.yaml -q -o p.h5", {"p.yaml:22:", "load.ground_motion.scale_to_pga: expected a positive acceleration up to 10 g"}},
      {"pier damping frequency 1 GHz", "p.yaml", replaced(pier, "frequency: 5 Hz", "frequency: 1e9 Hz"),
       "run p.yaml -q -o p.h5", {"p.yaml:24:", "damping.frequency: expected a frequency from 0.001 to 1e+06 Hz"}},
      // material.yaml (the member's file), mix.yaml.
      {"material kn_pore 1e30 N/m", "m.yaml",
       replaced(pier, (kSource / "materials/c30-triangular.material.yaml").string(), "bad.material.yaml"),
       "run m.yaml -q -o m.h5", {"bad.material.yaml:", "micro.kn_pore: expected a positive stiffness up to 1e+16 N/m"}},
      {"mix poisson_ratio 0.6", "p.mix.yaml", replaced(kTinyMix, "poisson_ratio: 0.2", "poisson_ratio: 0.6"),
       "calibrate p.mix.yaml -o p.material.yaml", {"p.mix.yaml:3:16: poisson_ratio: expected a number in (-1, 0.5)"}},
      {"mix compressive_strength 1e12 MPa", "p.mix.yaml", replaced(kTinyMix, "30 MPa", "1e12 MPa"),
       "calibrate p.mix.yaml -o p.material.yaml",
       {"p.mix.yaml:5:23: compressive_strength: expected a positive pressure up to 10000 MPa"}},
      {"mix fracture_energy 1e9 J/m2", "p.mix.yaml", kTinyMix + "fracture_energy: 1e9 J/m2\n",
       "calibrate p.mix.yaml -o p.material.yaml",
       {"p.mix.yaml:10:18: fracture_energy: expected a non-negative energy per area up to 1e+06 J/m2"}},
      {"mix grading passing 150 %", "p.mix.yaml",
       replaced(kTinyMix, "gravel: {packing: triangular, diameter: 10 mm}",
                "gravel: {grading: [{diameter: 5 mm, passing: 0}, {diameter: 8 mm, passing: 150 %}]}"),
       "calibrate p.mix.yaml -o p.material.yaml", {"p.mix.yaml:7:", "gravel.grading[1].passing: expected a non-negative number up to 1"}},
  };
  for (const Case& c : cases) expect_refusal(dir, c);
}

// The disc-count bound holds for every structure template, not only the block: a packing that
// would fill the structure with more than 10^7 discs is refused at its diameter before anything
// is allocated (the refusal takes milliseconds, not the minutes or the memory of the packing).
TEST(CheckedNumbers, EveryTemplateBoundsItsDiscCountAtThePackingKey) {
  const mdem::test::ScratchDir dir;
  const auto bundled = [](const std::string& name) {  // its materials by absolute path
    std::string text = read_text(kSource / "scenarios/paper" / name);
    for (std::size_t at; (at = text.find("../../materials/")) != std::string::npos;)
      text.replace(at, 16, (kSource / "materials").string() + "/");
    return text;
  };
  const std::vector<Case> cases = {
      {"rc_pier at 0.2 mm", "p.yaml", replaced(bundled("fig10-rc-short-rebars-sine.yaml"), "diameter: 50 mm", "diameter: 0.2 mm"),
       "run p.yaml -q -o p.h5 --allow-uncalibrated", {"p.yaml:12:41: structure.packing.diameter: expected at most 1e+07 discs"}},
      {"frame at 0.5 mm", "f.yaml", replaced(bundled("fig5-frame-impulse.yaml"), "diameter: 50 mm", "diameter: 0.5 mm"),
       "run f.yaml -q -o f.h5 --allow-uncalibrated", {"f.yaml:13:41: structure.packing.diameter: expected at most 1e+07 discs"}},
      {"random wall at 0.5 mm", "w.yaml", replaced(bundled("fig7-wall-random-sine.yaml"), "diameter: 60 mm", "diameter: 0.5 mm"),
       "run w.yaml -q -o w.h5", {"w.yaml:12:", "structure.packing.diameter: expected at most 1e+07 discs"}},
      {"framed wall at 0.5 mm", "fw.yaml", replaced(bundled("fig8-framed-wall-sine.yaml"), "diameter: 60 mm", "diameter: 0.5 mm"),
       "run fw.yaml -q -o fw.h5 --allow-uncalibrated", {"fw.yaml:13:41: structure.packing.diameter: expected at most 1e+07 discs"}},
      {"calibration specimen of 1 km", "s.mix.yaml",
       replaced(kTinyMix, "specimen: {width: 50 mm, height: 80 mm", "specimen: {width: 1000 m, height: 1000 m"),
       "calibrate s.mix.yaml -o s.material.yaml", {"s.mix.yaml:8:11: specimen: expected at most 1e+07 discs"}},
  };
  for (const Case& c : cases) expect_refusal(dir, c);
}

// A load the run's Δt cannot represent is refused once Δt is known, at the key that sets it,
// naming both numbers: a sine period, an impulse duration, a record's step (its shortest period
// is two steps).
TEST(CheckedNumbers, LoadTimesShorterThanTwentyStepsAreRefusedAtTheirKey) {
  const mdem::test::ScratchDir dir;
  std::ofstream(dir / "ten.txt") << "0.1\n0.2\n0.3\n0.2\n0.1\n0\n-0.1\n-0.2\n-0.1\n0\n";
  const std::vector<Case> cases = {
      {"sine period 0.2 ms", "p.yaml", soft_block("{apply: support, kind: sine, amplitude: 1 g, period: 0.2 ms, cycles: 2}"),
       "run p.yaml -q -o p.h5",
       {"p.yaml:10:", "load.ground_motion.period: expected the sine's period of at least 20 time steps", "got 0.0002 s"}},
      {"impulse of 0.1 ms", "i.yaml", soft_block("{apply: body, kind: impulse, amplitude: 1 g, duration: 0.1 ms}"),
       "run i.yaml -q -o i.h5",
       {"i.yaml:10:", "load.ground_motion.duration: expected the impulse's duration of at least 20 time steps"}},
      {"record step of 1e-6 s", "r.yaml",
       soft_block("{apply: support, kind: record, format: single, file: ten.txt, unit: g, dt: 1e-6 s}"),
       "run r.yaml -q -o r.h5",
       {"r.yaml:10:", "load.ground_motion.dt: expected twice the record's step (1e-06 s, its shortest period) of at least 20"},
       2, 2},
  };
  for (const Case& c : cases) expect_refusal(dir, c);
  // At 1 ms (about 50 steps of the block's Δt) the same impulse runs.
  std::ofstream(dir / "ok.yaml") << replaced(soft_block("{apply: body, kind: impulse, amplitude: 1 g, duration: 1 ms}"),
                                             "duration: 2 ms", "duration: 2 ms");
  const Cli ok = run_mdem(dir, "run ok.yaml -q -o ok.h5");
  EXPECT_EQ(ok.status, 0) << ok.err;
}

// An unknown `column:` header name is the YAML key's error: located at the scenario's key.
TEST(CheckedNumbers, AnUnknownColumnNameIsLocatedAtTheScenarioKey) {
  const mdem::test::ScratchDir dir;
  std::ofstream(dir / "three.csv") << "time, NS, EW, UD\n0, 0, 0, 0\n0.01, 0.1, 0.2, 0.3\n0.02, 0.2, 0.4, 0.6\n";
  const std::string s = replaced(block(), "  platen: {velocity: 0.5 m/s}\n",
                                 "  platen: {velocity: 0.5 m/s}\n  ground_motion: {apply: body, kind: record, file: three.csv, "
                                 "unit: m/s2, column: XY}\n");
  expect_refusal(dir, {"column XY", "c.yaml", s, "run c.yaml -q -o c.h5",
                       {"c.yaml:27:", "load.ground_motion.column: expected one of the header's names (time, NS, EW, UD), "
                                      "got \"XY\" (three.csv line 1)"}});
}

// Calibrate reads its whole mix (every key, to the last line), its outputs and its lock before the
// first virtual test: a bad value on the mix's last line exits 2 and leaves no journal, no
// partial material, no curves and no lock behind.
TEST(CheckedNumbers, CalibrateRefusesABadLastLineBeforeAnyVirtualTest) {
  const mdem::test::ScratchDir dir;
  const std::vector<Case> cases = {
      {"model.dashpot_ratio 5 on the last line", "z.mix.yaml", kTinyMix + "model: {dashpot_ratio: 5}\n",
       "calibrate z.mix.yaml -o z.material.yaml", {"z.mix.yaml:10:24: model.dashpot_ratio: expected a non-negative number up to 0.7"}},
      {"priority misspelt on the last line", "z.mix.yaml", kTinyMix + "priority: tensil\n",
       "calibrate z.mix.yaml -o z.material.yaml", {"z.mix.yaml:10:11: priority: expected one of both, compressive, tensile"}},
      {"a seed written 1e3 on the last line", "z.mix.yaml", replaced(kTinyMix, "seeds: [1]", "seeds: [1, 1e3]"),
       "calibrate z.mix.yaml -o z.material.yaml", {"z.mix.yaml:9:12: seeds[1]: expected a whole number"}},
  };
  for (const Case& c : cases) expect_refusal(dir, c);
}

// `mdem report` and `mdem sweep` check their inputs and outputs as run and calibrate do: a
// device, a FIFO or a folder where a file goes is refused at once with one line, exit 2.
TEST(OutputPaths, ReportAndSweepRefuseDevicesAndFifosAsInputOrOutput) {
  const mdem::test::ScratchDir dir;
  ASSERT_EQ(::mkfifo((dir / "pipe.h5").c_str(), 0644), 0);
  ASSERT_EQ(::mkfifo((dir / "pipe.yaml").c_str(), 0644), 0);
  fs::create_directories(dir / "folder.h5");
  std::ofstream(dir / "s.yaml") << soft_block("{apply: support, kind: record, file: " +
                                               (kSource / "records/data/ElCentro1940_IELC180.AT2").string() + "}");
  std::ofstream(dir / "w.yaml") << "scenario: s.yaml\nrecords: [" << (kSource / "records/data/ElCentro1940_IELC180.AT2").string()
                                << "]\nintensity: {measure: PGA, levels: [0.1 g]}\n";
  std::ofstream(dir / "lv.yaml") << "scenario: s.yaml\nrecords: [" << (kSource / "records/data/ElCentro1940_IELC180.AT2").string()
                                 << "]\nintensity: {measure: PGA, levels: [50 g]}\n";
  const std::vector<Case> cases = {
      {"report of /dev/zero", "", "", "report /dev/zero -o rep --no-pdf --no-animation", {"/dev/zero: is a character device"}},
      {"report of a FIFO", "", "", "report pipe.h5 -o rep --no-pdf --no-animation", {"pipe.h5: is a FIFO"}},
      {"report of two, one a folder", "", "", "report folder.h5 folder.h5 -o rep --no-pdf --no-animation",
       {"folder.h5: is a folder, not a file"}},
      {"run of a FIFO scenario", "", "", "run pipe.yaml -q -o x.h5", {"pipe.yaml: is a device, FIFO or socket"}},
      {"sweep of a FIFO sweep file", "", "", "sweep pipe.yaml -o out", {"pipe.yaml: is a device, FIFO or socket"}},
      {"sweep into /dev/null", "", "", "sweep w.yaml -o /dev/null", {"-o /dev/null: not a folder"}},
      {"sweep into a FIFO", "", "", "sweep w.yaml -o pipe.h5", {"pipe.h5: not a folder"}},
      {"sweep level 50 g", "", "", "sweep lv.yaml -o out", {"lv.yaml:3:", "intensity.levels[0]: expected a positive acceleration up to 10 g"}},
  };
  for (const Case& c : cases) expect_refusal(dir, c);
}
