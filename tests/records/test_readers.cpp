// Record readers on the bundled files and on broken ones.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "mdem/input_error.hpp"
#include "record_files.hpp"
#include "records/readers.hpp"
#include "records/scaling.hpp"
#include "records/units.hpp"

using namespace mdem::records;
using mdem::InputError;
using mdem::records::testing::bundled;
using mdem::records::testing::TempFile;

namespace {

// SOURCES.md gives the PGAs to 5 significant digits (the files print 7 for the AT2
// records, 4 decimals for Northridge.dat): half a unit of the 5th digit is 5e-6 g.
constexpr double pga_tolerance_g = 5e-6;
// DT is printed to 4–5 digits; parsing gives the nearest double, 1e-15 s.
constexpr double dt_tolerance = 1e-15;

// The message of the InputError thrown by f, or "" if none was thrown.
template <class F>
std::string input_error_of(F&& f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

}  // namespace

TEST(PeerAt2, ElCentroHeaderAndPga) {
  const Record r = read_peer_at2(bundled("ElCentro1940_IELC180.AT2"));
  EXPECT_EQ(r.npts, 4000u);
  EXPECT_EQ(r.acceleration.values.size(), 4000u);
  EXPECT_NEAR(r.dt, 0.01, dt_tolerance);
  EXPECT_NEAR(r.acceleration.dt, 0.01, dt_tolerance);
  EXPECT_NEAR(peak_abs(r.acceleration) / standard_gravity, 0.31288, pga_tolerance_g);
  // The peak is −0.31288 g at t = 2.15 s (SOURCES.md): sample 215.
  EXPECT_NEAR(r.acceleration.values[215] / standard_gravity, -0.31288, pga_tolerance_g);
  EXPECT_NE(r.description.find("EL CENTRO ARRAY #9"), std::string::npos);
  EXPECT_EQ(r.acceleration.after_end, TimeSeries::AfterEnd::zero);
}

TEST(PeerAt2, LomaPrietaNewHeaderStyle) {
  const Record r = read_peer_at2(bundled("LOMAP-A02043.at2"));
  EXPECT_EQ(r.npts, 7165u);
  EXPECT_EQ(r.acceleration.values.size(), 7165u);
  EXPECT_NEAR(r.dt, 0.005, dt_tolerance);
  EXPECT_NEAR(peak_abs(r.acceleration) / standard_gravity, 0.27352, pga_tolerance_g);
  EXPECT_NE(r.description.find("APEEL2 REDWOOD CITY"), std::string::npos);
}

TEST(TwoColumn, NorthridgeRowsDtAndPga) {
  const Record r = read_two_column(bundled("Northridge.dat"), acceleration_unit("g"));
  EXPECT_EQ(r.npts, 3989u);
  // dt is (39.88 − 0)/3988 from printed times: exact to a few ulps of 0.01.
  EXPECT_NEAR(r.dt, 0.01, 1e-14);
  EXPECT_NEAR(r.acceleration.t0, 0.0, 0.0);
  EXPECT_NEAR(peak_abs(r.acceleration) / standard_gravity, 0.5683, pga_tolerance_g);
  EXPECT_NE(r.description.find("CDMG STATION 24278"), std::string::npos);
}

TEST(PeerAt2, CentimetreUnitsAndFortranExponent) {
  TempFile f(".at2",
             "PEER TEST\nEVENT, STATION\nACCELERATION TIME HISTORY IN UNITS OF CM/S^2\n"
             "NPTS=  3, DT= .02000 SEC\n  1.0D+02  -50.0\n +2.5E1\n");
  const Record r = read_peer_at2(f.path());
  ASSERT_EQ(r.npts, 3u);
  // 100 cm/s² = 1 m/s² etc.: one multiplication by 0.01, 1 ulp.
  EXPECT_NEAR(r.acceleration.values[0], 1.0, 1e-15);
  EXPECT_NEAR(r.acceleration.values[1], -0.5, 1e-15);
  EXPECT_NEAR(r.acceleration.values[2], 0.25, 1e-15);
  EXPECT_NEAR(r.dt, 0.02, dt_tolerance);
}

TEST(PeerAt2, CmPerSecondPerSecondUnits) {
  TempFile f(".at2", "T\nE\nACCELERATION IN UNITS OF CM/S/S\n2 0.01 NPTS, DT\n100 200\n");
  const Record r = read_peer_at2(f.path());
  EXPECT_NEAR(r.acceleration.values[1], 2.0, 1e-15);  // one multiplication, 1 ulp
}

TEST(PeerAt2, MissingFileNamesTheFile) {
  const std::string path = "/nonexistent/dir/no_such_record.AT2";
  const std::string msg = input_error_of([&] { read_peer_at2(path); });
  EXPECT_NE(msg.find(path), std::string::npos) << msg;
}

TEST(PeerAt2, TooFewValuesForNptsGivesFileAndLine) {
  TempFile f(".at2", "PEER\nEVENT\nACCELERATION TIME HISTORY IN UNITS OF G\nNPTS=  6, DT= .01000 SEC\n1 2 3\n4 5\n");
  const std::string msg = input_error_of([&] { read_peer_at2(f.path()); });
  EXPECT_NE(msg.find(f.path() + ":6"), std::string::npos) << msg;  // last data line
  EXPECT_NE(msg.find("NPTS = 6"), std::string::npos) << msg;
  EXPECT_NE(msg.find("found 5"), std::string::npos) << msg;
}

TEST(PeerAt2, TooManyValuesForNptsGivesFileLineAndColumn) {
  TempFile f(".at2", "PEER\nEVENT\nACCELERATION TIME HISTORY IN UNITS OF G\n4 0.01 NPTS, DT\n1 2 3\n4 5\n");
  const std::string msg = input_error_of([&] { read_peer_at2(f.path()); });
  EXPECT_NE(msg.find(f.path() + ":6:3:"), std::string::npos) << msg;  // the 5th value
}

TEST(PeerAt2, NonNumericValueGivesFileLineAndColumn) {
  TempFile f(".at2", "PEER\nEVENT\nACCELERATION TIME HISTORY IN UNITS OF G\nNPTS= 4, DT= .01 SEC\n1 2\n3 x4\n");
  const std::string msg = input_error_of([&] { read_peer_at2(f.path()); });
  EXPECT_NE(msg.find(f.path() + ":6:3:"), std::string::npos) << msg;
  EXPECT_NE(msg.find("\"x4\""), std::string::npos) << msg;
}

TEST(PeerAt2, GarbledOrMissingHeader) {
  TempFile garbled(".at2", "PEER\nEVENT\nACCELERATION TIME HISTORY IN UNITS OF G\nPOINTS 4000 STEP 0.01\n1\n");
  std::string msg = input_error_of([&] { read_peer_at2(garbled.path()); });
  EXPECT_NE(msg.find(garbled.path() + ":4:"), std::string::npos) << msg;
  EXPECT_NE(msg.find("NPTS"), std::string::npos) << msg;

  TempFile short_file(".at2", "PEER\nEVENT\n");
  msg = input_error_of([&] { read_peer_at2(short_file.path()); });
  EXPECT_NE(msg.find(short_file.path() + ":3:"), std::string::npos) << msg;

  TempFile no_units(".at2", "PEER\nEVENT\nACCELERATION TIME HISTORY\nNPTS= 1, DT= .01 SEC\n1\n");
  msg = input_error_of([&] { read_peer_at2(no_units.path()); });
  EXPECT_NE(msg.find(no_units.path() + ":3:"), std::string::npos) << msg;

  TempFile velocity(".vt2", "PEER\nEVENT\nVELOCITY TIME HISTORY IN UNITS OF CM/S\nNPTS= 1, DT= .01 SEC\n1\n");
  msg = input_error_of([&] { read_peer_at2(velocity.path()); });
  EXPECT_NE(msg.find("VELOCITY"), std::string::npos) << msg;

  TempFile bad_dt(".at2", "PEER\nEVENT\nACCELERATION IN UNITS OF G\nNPTS= 1, DT= -.01 SEC\n1\n");
  msg = input_error_of([&] { read_peer_at2(bad_dt.path()); });
  EXPECT_NE(msg.find(bad_dt.path() + ":4:14: DT"), std::string::npos) << msg;
}

TEST(TwoColumn, CsvWithHeaderAndGalUnits) {
  TempFile f(".csv", "time,acc\n# comment\n0.0,100\n0.1,-200\n\n0.2,  50\n");
  const Record r = read_two_column(f.path(), acceleration_unit("gal"));
  ASSERT_EQ(r.npts, 3u);
  EXPECT_NEAR(r.dt, 0.1, 1e-15);  // (0.2 − 0)/2: 1 ulp
  EXPECT_NEAR(r.acceleration.values[1], -2.0, 1e-15);
  EXPECT_EQ(r.description, "time,acc");
}

TEST(TwoColumn, NonNumericValueGivesFileAndLine) {
  TempFile f(".txt", "t a\n0 1\n0.01 2\n0.02 abc\n");
  const std::string msg = input_error_of([&] { read_two_column(f.path(), 1.0); });
  EXPECT_NE(msg.find(f.path() + ":4:6:"), std::string::npos) << msg;
  EXPECT_NE(msg.find("\"abc\""), std::string::npos) << msg;
}

TEST(TwoColumn, WrongColumnCountGivesFileAndLine) {
  TempFile f(".txt", "0 1\n0.01 2 3\n");
  const std::string msg = input_error_of([&] { read_two_column(f.path(), 1.0); });
  EXPECT_NE(msg.find(f.path() + ":2:"), std::string::npos) << msg;
  EXPECT_NE(msg.find("2 columns"), std::string::npos) << msg;
}

TEST(TwoColumn, MissingFileNamesTheFile) {
  const std::string path = "/nonexistent/Northridge.dat";
  EXPECT_NE(input_error_of([&] { read_two_column(path, 1.0); }).find(path), std::string::npos);
}

TEST(TwoColumn, UnevenStepRejectedAtItsLine) {
  TempFile f(".txt", "0 0\n0.01 1\n0.02 2\n0.04 3\n0.05 4\n");
  const std::string msg = input_error_of([&] { read_two_column(f.path(), 1.0); });
  EXPECT_NE(msg.find(f.path() + ":4:1:"), std::string::npos) << msg;
  EXPECT_NE(msg.find("uniform time step"), std::string::npos) << msg;
}

TEST(TwoColumn, UnevenStepResampledOnRequest) {
  TempFile f(".txt", "0 0\n0.01 1\n0.02 2\n0.04 4\n0.05 5\n");
  const Record r = read_two_column(f.path(), 1.0, UnevenStep::resample);
  ASSERT_EQ(r.npts, 6u);  // 0 … 0.05 at the smallest step 0.01
  EXPECT_NEAR(r.dt, 0.01, 1e-15);
  // a = 100 t is linear, so linear interpolation is exact up to round-off.
  EXPECT_NEAR(r.acceleration.values[3], 3.0, 1e-12);
}

TEST(TwoColumn, DecreasingTimeRejected) {
  TempFile f(".txt", "0 0\n0.02 1\n0.01 2\n");
  const std::string msg = input_error_of([&] { read_two_column(f.path(), 1.0); });
  EXPECT_NE(msg.find(f.path() + ":3:1:"), std::string::npos) << msg;
}

TEST(TwoColumn, PrintRoundOffOfTimesIsAccepted) {
  // dt = 1/300 s printed to 4 decimals: steps 0.0033/0.0034, each time within 5e-5 s.
  std::string text;
  for (int k = 0; k <= 30; ++k) {
    char line[64];
    std::snprintf(line, sizeof line, "%.4f %d\n", k / 300.0, k);
    text += line;
  }
  TempFile f(".txt", text);
  const Record r = read_two_column(f.path(), 1.0);
  EXPECT_NEAR(r.dt, 1.0 / 300, 1e-6);  // from (0.1000 − 0)/30, printed to 1e-4 / 30
}

TEST(SingleColumn, ValuesAtGivenDt) {
  TempFile f(".txt", "acceleration [g]\n0.1\n-0.2\n0.3\n");
  const Record r = read_single_column(f.path(), 0.02, acceleration_unit("g"));
  ASSERT_EQ(r.npts, 3u);
  EXPECT_NEAR(r.dt, 0.02, 0.0);
  EXPECT_NEAR(r.acceleration.values[1], -0.2 * standard_gravity, 1e-15);  // one product
  EXPECT_NEAR(r.acceleration.end_time(), 0.04, 1e-15);
}

TEST(SingleColumn, NonNumericAndExtraColumnGiveLine) {
  TempFile f(".txt", "0.1\n0.2\nfoo\n");
  std::string msg = input_error_of([&] { read_single_column(f.path(), 0.01, 1.0); });
  EXPECT_NE(msg.find(f.path() + ":3:1:"), std::string::npos) << msg;
  TempFile g(".txt", "0.1\n0.2 0.3\n");
  msg = input_error_of([&] { read_single_column(g.path(), 0.01, 1.0); });
  EXPECT_NE(msg.find(g.path() + ":2:"), std::string::npos) << msg;
}

TEST(AccelerationUnit, KnownAndUnknownNames) {
  EXPECT_EQ(acceleration_unit("g"), 9.80665);
  EXPECT_EQ(acceleration_unit("G"), 9.80665);
  EXPECT_EQ(acceleration_unit("gal"), 0.01);
  EXPECT_EQ(acceleration_unit("cm/s2"), 0.01);
  EXPECT_EQ(acceleration_unit("CM/S/S"), 0.01);
  EXPECT_EQ(acceleration_unit("cm/s^2"), 0.01);
  EXPECT_EQ(acceleration_unit("m/s2"), 1.0);
  EXPECT_EQ(acceleration_unit("mm/s2"), 0.001);
  const std::string msg = input_error_of([] { acceleration_unit("furlong"); });
  EXPECT_NE(msg.find("\"furlong\""), std::string::npos) << msg;
}
