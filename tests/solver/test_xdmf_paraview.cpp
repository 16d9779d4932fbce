// run.xdmf loads in ParaView's three XDMF readers (Xdmf3ReaderS, Xdmf3ReaderT and the legacy
// XDMFReader) without a crash or a message, and each shows, at every frame of run.h5, its time,
// one vertex cell per disc and one line per pore-spring at that frame's positions; every dataset
// of run.h5 carries `units` and `description`. ParaView runs as pvpython (Debian's
// python3-paraview, in the Makefile's DEBIAN_PACKAGES) on tests/solver/xdmf_frames.py.
#include <gtest/gtest.h>
#include <hdf5.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <regex>
#include <sstream>
#include <sys/wait.h>

#include "h5/file.hpp"
#include "solver/run.hpp"
#include "solver/run_writer.hpp"
#include "test_models.hpp"

using namespace mdem;
namespace fs = std::filesystem;

namespace {

const std::string kScript = std::string(MDEM_TEST_DATA) + "/../solver/xdmf_frames.py";

struct ReaderOutput {
  int status = -1;   // exit status of pvpython; 77: ParaView's modules are not importable
  std::string out, err;
};

std::string slurp(const std::string& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

bool pvpython_on_path() { return std::system("command -v pvpython >/dev/null 2>&1") == 0; }

ReaderOutput read_with_paraview(const std::string& xdmf) {
  ReaderOutput r;
  const std::string out = xdmf + ".readers.out", err = xdmf + ".readers.err";
  const std::string cmd = "pvpython --no-mpi '" + kScript + "' '" + fs::absolute(xdmf).string() + "' >'" + out +
                          "' 2>'" + err + "'";
  const int st = std::system(cmd.c_str());
  r.status = WIFEXITED(st) ? WEXITSTATUS(st) : 128 + (WIFSIGNALED(st) ? WTERMSIG(st) : 0);
  r.out = slurp(out);
  r.err = slurp(err);
  return r;
}

struct Line {
  std::string reader;
  double time;
  int grid;
  long points, cells;
  double xmin, xmax;
};

std::vector<Line> parse(const std::string& out) {
  std::vector<Line> lines;
  std::istringstream in(out);
  for (std::string s; std::getline(in, s);) {
    std::istringstream w(s);
    Line l;
    std::string second;
    w >> l.reader >> second;
    if (second == "steps") continue;
    l.time = std::strtod(second.c_str(), nullptr);
    if (w >> l.grid >> l.points >> l.cells >> l.xmin >> l.xmax) lines.push_back(l);
  }
  return lines;
}

// Every message a reader prints goes to stderr ("ERR| ... Cannot find DataItem element in geometry
// xml", "Skipping unrecognized array type", HDF5-DIAG); a clean load prints nothing there.
void expect_clean(const ReaderOutput& r) {
  EXPECT_EQ(r.status, 0) << "pvpython died (a reader crashed?)\n" << r.err;
  for (const char* bad : {"ERR", "rror", "arning", "Skipping", "HDF5-DIAG"})
    EXPECT_EQ(r.err.find(bad), std::string::npos) << "a reader complained:\n" << r.err;
}

// Every dataset of the file, by H5Ovisit.
std::vector<std::string> all_datasets(const std::string& file) {
  std::vector<std::string> out;
  const hid_t f = H5Fopen(file.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  EXPECT_GE(f, 0) << file;
  if (f < 0) return out;
  H5Ovisit(
      f, H5_INDEX_NAME, H5_ITER_NATIVE,
      [](hid_t, const char* name, const H5O_info_t* info, void* data) -> herr_t {
        if (info->type == H5O_TYPE_DATASET) static_cast<std::vector<std::string>*>(data)->push_back(std::string("/") + name);
        return 0;
      },
      &out);
  H5Fclose(f);
  return out;
}

std::string run_small(const std::string& name) {
  const auto path = (fs::temp_directory_path() / name).string();
  solver::Simulation sim(fixtures::compressed_block(1, 30.0, 0.0, 4e-4));
  solver::RunOptions opt;
  opt.output = path;
  opt.frames_every = 5e-5;
  opt.series_every = 1e-5;
  EXPECT_EQ(solver::run(sim, opt).status, "finished");
  return path;
}

}  // namespace

TEST(RunFile, EveryDatasetHasUnitsAndDescription) {
  const std::string path = run_small("mdem_units.h5");
  const auto sets = all_datasets(path);
  ASSERT_GT(sets.size(), 40u);
  const h5::File f(path, h5::File::Mode::read);
  std::size_t views = 0;
  for (const auto& s : sets) {
    const auto units = f.attr_string(s, "units");
    const auto description = f.attr_string(s, "description");
    EXPECT_TRUE(units && !units->empty()) << s << " has no units";
    EXPECT_TRUE(description && !description->empty()) << s << " has no description";
    views += s.rfind("/xdmf/", 0) == 0;
  }
  // The frame views: five arrays (position, velocity, rotation, bond state and force) per frame.
  EXPECT_EQ(views, 5 * f.dims("/frames/time").at(0));
  // Units as docs/output.md gives them, "1" where there are none.
  const std::map<std::string, std::string> expected = {
      {"/frames/position", "m"},   {"/frames/velocity", "m/s"},       {"/frames/rotation", "rad"},
      {"/frames/bond_state", "1"}, {"/frames/bond_normal_force", "N"}, {"/series/ground_acceleration", "m/s^2"},
      {"/particles/mass", "kg"},   {"/series/kinetic_energy", "J"},    {"/xdmf/position/0", "m"}};
  for (const auto& [s, u] : expected) EXPECT_EQ(f.attr_string(s, "units").value_or("?"), u) << s;
}

TEST(Xdmf, ParaViewReadersShowEveryFrameOfRunH5) {
  if (!pvpython_on_path()) GTEST_SKIP() << "pvpython is not installed (Debian: apt-get install python3-paraview)";
  const std::string path = run_small("mdem_paraview.h5");
  const std::string xdmf = fs::path(path).replace_extension(".xdmf").string();
  const ReaderOutput r = read_with_paraview(xdmf);
  if (r.status == 77) GTEST_SKIP() << "ParaView's Python modules are not importable: " << r.err;
  expect_clean(r);

  const h5::File f(path, h5::File::Mode::read);
  const auto times = f.read<double>("/frames/time");
  const hsize_t n = f.dims("/particles/radius").at(0), m = f.dims("/bonds/i").at(0);
  const auto position = f.read<double>("/frames/position");
  ASSERT_GT(times.size(), 5u);
  const auto lines = parse(r.out);
  for (const char* reader : {"Xdmf3ReaderS", "Xdmf3ReaderT", "XDMFReader"}) {
    std::vector<Line> mine;
    std::copy_if(lines.begin(), lines.end(), std::back_inserter(mine), [&](const Line& l) { return l.reader == reader; });
    ASSERT_EQ(mine.size(), 2 * times.size()) << reader << ": two grids at each frame\n" << r.out;
    for (std::size_t fr = 0; fr < times.size(); ++fr) {
      // x-range of the discs' centres at this frame, as run.h5 has them.
      double lo = 1e300, hi = -1e300;
      for (hsize_t k = 0; k < n; ++k) {
        lo = std::min(lo, position[(fr * n + k) * 2]);
        hi = std::max(hi, position[(fr * n + k) * 2]);
      }
      for (int grid = 0; grid < 2; ++grid) {
        const Line& l = mine[2 * fr + static_cast<std::size_t>(grid)];
        EXPECT_EQ(l.time, times[fr]) << reader << " frame " << fr;  // written and printed with 17 digits
        EXPECT_EQ(l.grid, grid);
        EXPECT_EQ(l.points, static_cast<long>(n)) << reader << " frame " << fr << " grid " << grid;
        EXPECT_EQ(l.cells, static_cast<long>(grid == 0 ? n : m)) << reader << " frame " << fr << " grid " << grid;
        EXPECT_EQ(l.xmin, lo) << reader << " frame " << fr;
        EXPECT_EQ(l.xmax, hi) << reader << " frame " << fr;
      }
    }
  }
}

// Two frames 20 µs apart at 40 s (the demo's last two) are two time steps in every reader.
TEST(Xdmf, FramesCloseInTimeStayDistinct) {
  const std::string path = (fs::temp_directory_path() / "mdem_close_frames.h5").string();
  const std::vector<double> times = {0.0, 39.99998, 40.0};
  const std::size_t n = 3, m = 2, frames = times.size();
  {
    h5::File f(path, h5::File::Mode::create);
    for (const char* g : {"/divisions", "/particles", "/bonds", "/frames"}) f.group(g);
    f.write_strings("/divisions/name", {"wall", "footing"});
    f.write("/particles/radius", std::vector<double>(n, 0.01));
    f.write("/particles/division", std::vector<int32_t>{0, 0, 1});
    f.write("/particles/index", std::vector<int32_t>{0, 1, 2});
    f.write("/bonds/connectivity", std::vector<int32_t>{0, 1, 1, 2}, {m, 2});
    f.write("/bonds/division", std::vector<int32_t>{0, 0});
    f.write("/frames/time", times);
    std::vector<double> xz;
    for (std::size_t fr = 0; fr < frames; ++fr)
      for (std::size_t k = 0; k < n; ++k) xz.insert(xz.end(), {0.02 * static_cast<double>(k) + 1e-3 * static_cast<double>(fr), 0.01});
    f.write("/frames/position", xz, {frames, n, 2});
    f.write("/frames/velocity", std::vector<double>(frames * n * 2, 0.0), {frames, n, 2});
    f.write("/frames/rotation", std::vector<double>(frames * n, 0.0), {frames, n});
    f.write("/frames/bond_state", std::vector<uint8_t>{0, 0, 1, 0, 1, 2}, {frames, m});
    f.write("/frames/bond_normal_force", std::vector<double>(frames * m, 0.0), {frames, m});
    solver::write_frame_views(f);
  }
  {  // Each view is its frame's row, read through HDF5 like any dataset.
    const h5::File f(path, h5::File::Mode::read);
    const std::vector<double> xz = f.read<double>("/frames/position");
    for (std::size_t fr = 0; fr < frames; ++fr) {
      const std::string view = "/xdmf/position/" + std::to_string(fr);
      EXPECT_EQ(f.dims(view), (std::vector<hsize_t>{n, 2})) << view;
      const std::vector<double> row(xz.begin() + static_cast<std::ptrdiff_t>(fr * n * 2),
                                    xz.begin() + static_cast<std::ptrdiff_t>((fr + 1) * n * 2));
      EXPECT_EQ(f.read<double>(view), row) << view;
    }
    EXPECT_EQ(f.read<uint8_t>("/xdmf/bond_state/2"), (std::vector<uint8_t>{1, 2}));
  }
  const std::string xdmf = fs::path(path).replace_extension(".xdmf").string();
  solver::write_xdmf(path, xdmf);
  const std::string xml = slurp(xdmf);
  const std::regex time_re("<Time Value=\"([^\"]+)\"");
  std::vector<double> written;
  for (std::sregex_iterator it(xml.begin(), xml.end(), time_re), end; it != end; ++it)
    written.push_back(std::strtod((*it)[1].str().c_str(), nullptr));
  ASSERT_EQ(written.size(), 2 * frames);  // discs and pore-springs
  for (std::size_t fr = 0; fr < frames; ++fr) {
    EXPECT_EQ(written[fr], times[fr]) << "discs, frame " << fr;
    EXPECT_EQ(written[frames + fr], times[fr]) << "pore-springs, frame " << fr;
  }
  EXPECT_NE(xml.find("<Information Name=\"division\" Value=\"0 wall; 1 footing\""), std::string::npos) << xml;
  EXPECT_EQ(xml.find("HyperSlab"), std::string::npos);

  if (!pvpython_on_path()) GTEST_SKIP() << "pvpython is not installed (Debian: apt-get install python3-paraview)";
  const ReaderOutput r = read_with_paraview(xdmf);
  if (r.status == 77) GTEST_SKIP() << "ParaView's Python modules are not importable: " << r.err;
  expect_clean(r);
  for (const char* reader : {"Xdmf3ReaderS", "Xdmf3ReaderT", "XDMFReader"})
    EXPECT_NE(r.out.find(std::string(reader) + " steps 3"), std::string::npos) << r.out;
  const auto lines = parse(r.out);
  EXPECT_EQ(lines.size(), 3u * 2u * frames);
  for (const Line& l : lines) {
    EXPECT_TRUE(std::find(times.begin(), times.end(), l.time) != times.end()) << l.reader << " " << l.time;
    EXPECT_EQ(l.cells, l.grid == 0 ? 3 : 2) << l.reader;
  }
}
