// run.h5 follows docs/output.md, run.xdmf names only datasets that exist with their shapes,
// and 1 and 2 threads give bit-identical datasets.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>

#include "h5_read.hpp"
#include "solver/run.hpp"
#include "test_models.hpp"

using namespace mdem;

namespace {

solver::Model compressed_block(int threads) { return fixtures::compressed_block(threads, 30.0, 0.0, 4e-4); }

std::string run_to(const std::string& name, int threads) {
  const auto path = (std::filesystem::temp_directory_path() / name).string();
  solver::Simulation sim(compressed_block(threads));
  solver::RunOptions opt;
  opt.output = path;
  opt.frames_every = 5e-5;
  opt.series_every = 1e-5;
  const auto outcome = solver::run(sim, opt);
  EXPECT_EQ(outcome.status, "finished");
  return path;
}


}  // namespace

TEST(RunFile, HoldsEveryContractDatasetWithItsShape) {
  const std::string path = run_to("mdem_contract.h5", 1);
  const auto n = fixtures::read_dataset(path, "/particles/radius").dims.at(0);
  const auto m = fixtures::read_dataset(path, "/bonds/i").dims.at(0);
  const auto f = fixtures::read_dataset(path, "/frames/time").dims.at(0);
  const auto s = fixtures::read_dataset(path, "/series/time").dims.at(0);
  const auto k = fixtures::read_dataset(path, "/cracks/time").dims.at(0);
  EXPECT_EQ(n, 32u * 20u);  // 30 rows of block and one platen row at each end
  EXPECT_GT(m, 1000u);
  // Rows at t = 0, every whole number of steps nearest the cadence, and the last step.
  const double dt = fixtures::read_attr_double(path, "/meta", "dt");
  const auto total = static_cast<hsize_t>(std::ceil(4e-4 / dt - 1e-9));
  auto rows = [&](double every) {
    const auto e = static_cast<hsize_t>(std::llround(every / dt));
    return 1 + total / e + (total % e != 0 ? 1 : 0);
  };
  EXPECT_EQ(f, rows(5e-5));
  EXPECT_EQ(s, rows(1e-5));
  EXPECT_GT(k, 0u) << "the block should crack under this compression";
  for (const auto& name : fixtures::kContractDatasets) EXPECT_TRUE(fixtures::read_dataset(path, name).exists) << name;
  using V = std::vector<hsize_t>;
  EXPECT_EQ(fixtures::read_dataset(path, "/particles/initial_position").dims, (V{n, 2}));
  EXPECT_EQ(fixtures::read_dataset(path, "/frames/position").dims, (V{f, n, 2}));
  EXPECT_EQ(fixtures::read_dataset(path, "/frames/velocity").dims, (V{f, n, 2}));
  EXPECT_EQ(fixtures::read_dataset(path, "/frames/rotation").dims, (V{f, n}));
  EXPECT_EQ(fixtures::read_dataset(path, "/frames/bond_state").dims, (V{f, m}));
  EXPECT_EQ(fixtures::read_dataset(path, "/frames/bond_normal_force").dims, (V{f, m}));
  EXPECT_EQ(fixtures::read_dataset(path, "/frames/contact_offset").dims, (V{f + 1}));
  EXPECT_EQ(fixtures::read_dataset(path, "/bonds/connectivity").dims, (V{m, 2}));
  EXPECT_EQ(fixtures::read_dataset(path, "/series/division_cracks_tension").dims, (V{s, 2}));
  for (const char* c : {"/cracks/bond", "/cracks/cause", "/cracks/x", "/cracks/z"})
    EXPECT_EQ(fixtures::read_dataset(path, c).dims, (V{k})) << c;
  EXPECT_FALSE(std::filesystem::exists(path + ".partial"));

  // XDMF: every HDF reference exists, and the Dimensions written beside it match the dataset.
  std::ifstream in(std::filesystem::path(path).replace_extension(".xdmf"));
  ASSERT_TRUE(in.good());
  std::stringstream text;
  text << in.rdbuf();
  const std::string xml = text.str();
  EXPECT_EQ(xml.rfind("<?xml", 0), 0u);
  EXPECT_NE(xml.find("</Xdmf>"), std::string::npos);
  const std::regex ref("<DataItem Dimensions=\"([0-9 ]+)\"[^>]*Format=\"HDF\">([^:<]+):([^<]+)</DataItem>");
  int refs = 0;
  for (std::sregex_iterator it(xml.begin(), xml.end(), ref), end; it != end; ++it) {
    ++refs;
    std::istringstream dims_text((*it)[1].str());
    V dims;
    for (hsize_t v; dims_text >> v;) dims.push_back(v);
    EXPECT_EQ((*it)[2].str(), std::filesystem::path(path).filename().string());
    const auto ds = fixtures::read_dataset(path, (*it)[3].str());
    EXPECT_TRUE(ds.exists) << (*it)[3].str();
    EXPECT_EQ(ds.dims, dims) << (*it)[3].str();
  }
  EXPECT_GT(refs, 9 * 4);
  // Tags balance (well-formed enough for a reader that streams it).
  auto count = [&](const std::string& s) {
    std::size_t c = 0;
    for (std::size_t p = xml.find(s); p != std::string::npos; p = xml.find(s, p + 1)) ++c;
    return c;
  };
  EXPECT_EQ(count("<Grid "), count("</Grid>"));
  EXPECT_EQ(count("<DataItem "), count("</DataItem>"));
  EXPECT_EQ(count("<Attribute "), count("</Attribute>"));
}

TEST(RunFile, SameResultForOneAndTwoThreads) {
  // Three threads on two cores as well: their measured speeds differ wildly, so the shares of
  // the discs move (solver/thread_shares.hpp) while the run goes on; the result must not.
  const std::string one = run_to("mdem_threads1.h5", 1);
  const std::string two = run_to("mdem_threads2.h5", 2);
  const std::string three = run_to("mdem_threads3.h5", 3);
  int compared = 0;
  for (const auto& name : fixtures::kContractDatasets) {
    const auto a = fixtures::read_dataset(one, name);
    const auto b = fixtures::read_dataset(two, name);
    const auto c = fixtures::read_dataset(three, name);
    ASSERT_TRUE(a.exists && b.exists && c.exists) << name;
    EXPECT_EQ(a.dims, b.dims) << name;
    EXPECT_TRUE(a.bytes == b.bytes) << name << " differs between 1 and 2 threads";
    EXPECT_TRUE(a.bytes == c.bytes) << name << " differs between 1 and 3 threads";
    compared += a.bytes.empty() ? 0 : 1;
  }
  EXPECT_GT(compared, 30);
  EXPECT_GT(fixtures::read_dataset(one, "/cracks/time").dims.at(0), 0u);
}

// run.h5 is in the HDF5 1.10 format that SWMR needs (docs/output.md, "Looking at a running run"),
// and a file in the old format (a checkpoint of an earlier mdem, resumed) is written on without
// SWMR rather than refused.
TEST(RunFile, InTheFormatSwmrNeedsAndOlderFilesStillWrite) {
  const std::string run = run_to("mdem_swmr_format.h5", 1);
  auto superblock = [](const std::string& path) {
    const h5::File f(path, h5::File::Mode::read);
    H5F_info2_t info{};
    EXPECT_GE(H5Fget_info2(f.id(), &info), 0);
    return info.super.version;
  };
  EXPECT_EQ(superblock(run), 3u);
  const auto dir = std::filesystem::temp_directory_path();
  for (const auto& [mode, swmr] : {std::pair{h5::File::Mode::create, false}, std::pair{h5::File::Mode::create_swmr, true}}) {
    const std::string path = (dir / (swmr ? "mdem_swmr_new.h5" : "mdem_swmr_old.h5")).string();
    {
      h5::File f(path, mode);
      auto rows = h5::Appendable::create<double>(f, "/x", {}, 16, false);
      const double one[] = {1.0, 2.0};
      rows.append(one, 1);
      EXPECT_EQ(f.start_swmr_write(), swmr) << path;
      rows.append(one + 1, 1);  // appends go on either way
      f.flush();
      rows.close();
      f.close();
    }
    EXPECT_EQ(superblock(path), swmr ? 3u : 0u);
    {
      const h5::File f(path, h5::File::Mode::read);  // closed: an ordinary file again
      EXPECT_EQ(f.read<double>("/x"), (std::vector<double>{1.0, 2.0})) << path;
    }
    std::filesystem::remove(path);
  }
}
