// The calibration journal (calibrate/journal.hpp): finished virtual tests survive the process,
// a rerun recalls them bit for bit instead of simulating them, and a torn last record (kill -9
// while writing) costs that one test only.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>

#include "calibrate/calibrate.hpp"
#include "calibrate/journal.hpp"
#include "small_mix.hpp"

namespace mc = mdem::calibrate;
namespace fs = std::filesystem;

namespace {

mc::Mix two_seed_mix() { return mdem::test::small_mix({1, 2}); }

void expect_same(const mc::Evaluation& a, const mc::Evaluation& b) {
  ASSERT_EQ(a.tests.size(), b.tests.size());
  for (std::size_t k = 0; k < a.tests.size(); ++k) {
    EXPECT_EQ(a.tests[k].compression.peak_stress, b.tests[k].compression.peak_stress);
    EXPECT_EQ(a.tests[k].tension.peak_stress, b.tests[k].tension.peak_stress);
    EXPECT_EQ(a.tests[k].compression.curve.stress, b.tests[k].compression.curve.stress);
    EXPECT_EQ(a.tests[k].tension.curve.cracks_tension, b.tests[k].tension.curve.cracks_tension);
  }
  EXPECT_EQ(a.measured.compressive_strength.mean, b.measured.compressive_strength.mean);
}

}  // namespace

TEST(Journal, RerunRecallsFinishedTestsAndATornRecordCostsOneTest) {
  // Named with the pid: two build trees may run this test at the same time.
  const fs::path path = fs::temp_directory_path() / ("mdem-test-journal-" + std::to_string(::getpid()) + ".journal");
  fs::remove(path);
  const mc::Mix mix = two_seed_mix();
  const std::vector<mc::LabSpecimen> specimens = mc::make_specimens(mix, 1);
  const mdem::solver::Material m = mc::material_from_elastic(mc::calibration_input(mix, specimens, 1.5));
  mc::CalibrationOptions o;
  o.threads = 2;

  mc::Evaluation first;
  std::size_t tests = 0;
  {  // the interrupted run: its tests are on disk when the process goes
    mc::LabJournal journal(path.string());
    EXPECT_EQ(journal.loaded(), 0u);
    o.journal = &journal;
    first = mc::evaluate(specimens, m, mix, o);
    tests = static_cast<std::size_t>(first.simulations);
    EXPECT_EQ(journal.recalled(), 0);
  }
  ASSERT_GE(tests, 4u);  // compression and tension of two seeds (a retried test counts twice)
  {
    mc::LabJournal journal(path.string());
    EXPECT_EQ(journal.loaded(), tests);
    o.journal = &journal;
    const mc::Evaluation again = mc::evaluate(specimens, m, mix, o);
    EXPECT_EQ(journal.recalled(), static_cast<int64_t>(tests)) << "nothing simulated twice";
    expect_same(first, again);
  }
  // kill -9 while the last record was written: its last 5 bytes never reached the disk.
  fs::resize_file(path, fs::file_size(path) - 5);
  {
    mc::LabJournal journal(path.string());
    EXPECT_EQ(journal.loaded(), tests - 1);
    o.journal = &journal;
    const mc::Evaluation again = mc::evaluate(specimens, m, mix, o);
    EXPECT_EQ(journal.recalled(), static_cast<int64_t>(tests - 1));
    expect_same(first, again);
  }
  EXPECT_EQ(mc::LabJournal(path.string()).loaded(), tests) << "the torn record was cut off and written again";
  // A file that is not a journal is refused, not overwritten.
  std::ofstream(path) << "material: c30\n";
  EXPECT_THROW(mc::LabJournal(path.string()), std::runtime_error);
  fs::remove(path);
}

TEST(Journal, KeyChangesWithEveryInput) {
  const mc::Mix mix = two_seed_mix();
  const std::vector<mc::LabSpecimen> specimens = mc::make_specimens(mix, 1);
  const mdem::solver::Material m = mc::material_from_elastic(mc::calibration_input(mix, specimens, 1.5));
  mc::LabSettings ls;
  ls.strain_rate = 1.0;
  const uint64_t base = mc::LabJournal::key(specimens[0], m, mc::LabTestKind::compression, ls);
  EXPECT_EQ(base, mc::LabJournal::key(specimens[0], m, mc::LabTestKind::compression, ls));
  EXPECT_NE(base, mc::LabJournal::key(specimens[1], m, mc::LabTestKind::compression, ls));
  EXPECT_NE(base, mc::LabJournal::key(specimens[0], m, mc::LabTestKind::tension, ls));
  mdem::solver::Material m2 = m;
  m2.cohesion = std::nextafter(m.cohesion, 1e300);  // one ulp: a different test
  EXPECT_NE(base, mc::LabJournal::key(specimens[0], m2, mc::LabTestKind::compression, ls));
  mc::LabSettings ls2 = ls;
  ls2.strain_rate = 2.0;
  EXPECT_NE(base, mc::LabJournal::key(specimens[0], m, mc::LabTestKind::compression, ls2));
  ls2 = ls;
  ls2.threads = 2;  // does not change a result, so not the key
  EXPECT_EQ(base, mc::LabJournal::key(specimens[0], m, mc::LabTestKind::compression, ls2));
}
