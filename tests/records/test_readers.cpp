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

// Line ends as records arrive from agencies and mail: LF, CR LF, CR CR LF and a lone CR (old
// Mac) give the same values as the original file (issue 15: CR CR LF was refused).
TEST(LineEnds, EveryReaderAcceptsCrCrLfCrLfAndCr) {
  const std::string at2 =
      "PEER NGA STRONG MOTION DATABASE RECORD\nEVENT, STATION\nACCELERATION TIME HISTORY IN UNITS OF G\n"
      "NPTS=    5, DT=   .0050 SEC\n  .1469841E-02  .1473186E-02  .1467156E-02\n  .1450529E-02  .1425613E-02\n";
  const std::string two = "time,acc\n0.00,0.1\n0.01,0.2\n0.02,-0.3\n";
  const std::string one = "acc [g]\n0.1\n0.2\n-0.3\n";
  auto with_ends = [](const std::string& text, const std::string& end) {
    std::string out;
    for (char c : text) out += c == '\n' ? end : std::string(1, c);
    return out;
  };
  const Record at2_lf = read_peer_at2(TempFile(".AT2", at2).path());
  const Record two_lf = read_two_column(TempFile(".csv", two).path(), 1.0);
  const Record one_lf = read_single_column(TempFile(".txt", one).path(), 0.01, 1.0);
  ASSERT_EQ(at2_lf.npts, 5u);
  for (const std::string end : {"\r\n", "\r\r\n", "\r"}) {
    const TempFile a(".AT2", with_ends(at2, end)), b(".csv", with_ends(two, end)), c(".txt", with_ends(one, end));
    const Record ra = read_peer_at2(a.path());
    EXPECT_EQ(ra.acceleration.values, at2_lf.acceleration.values) << int(end.size());
    EXPECT_EQ(ra.dt, at2_lf.dt);
    EXPECT_EQ(ra.description, at2_lf.description);  // no CR left in the header text
    const Record rb = read_two_column(b.path(), 1.0);
    EXPECT_EQ(rb.acceleration.values, two_lf.acceleration.values) << int(end.size());
    EXPECT_EQ(rb.description, "time,acc");
    EXPECT_EQ(read_single_column(c.path(), 0.01, 1.0).acceleration.values, one_lf.acceleration.values);
  }
  // Line numbers count CR CR LF as one line end: the bad value is on line 3.
  const TempFile bad(".csv", with_ends("time,acc\n0.00,0.1\n0.01,x\n", "\r\r\n"));
  const std::string msg = input_error_of([&] { read_two_column(bad.path(), 1.0); });
  EXPECT_NE(msg.find(bad.path() + ":3:6:"), std::string::npos) << msg;
}

// A UTF-8 byte order mark (Excel's "CSV UTF-8") is not part of the first line: a file whose
// first line is data keeps that row (issue 15: it became a header), and a header stays a header.
TEST(ByteOrderMark, Utf8BomIsDroppedAndUtf16Refused) {
  const Record plain = read_two_column(TempFile(".csv", "0.00,0.1\n0.01,0.2\n0.02,0.3\n").path(), 1.0);
  const Record bom = read_two_column(TempFile(".csv", "\xEF\xBB\xBF" "0.00,0.1\n0.01,0.2\n0.02,0.3\n").path(), 1.0);
  ASSERT_EQ(bom.npts, 3u);
  EXPECT_EQ(bom.acceleration.values, plain.acceleration.values);
  EXPECT_EQ(bom.description, plain.description);  // the file name: no header line
  const Record header = read_two_column(TempFile(".csv", "\xEF\xBB\xBFtime,acc\n0,1\n0.1,2\n").path(), 1.0);
  EXPECT_EQ(header.description, "time,acc");
  const Record at2 = read_peer_at2(TempFile(".AT2", "\xEF\xBB\xBFPEER\nE\nACCELERATION IN UNITS OF G\n2 0.01 NPTS, DT\n1 2\n").path());
  EXPECT_EQ(at2.npts, 2u);
  const TempFile utf16(".csv", std::string("\xFF\xFE" "0\0,\0" "1\0", 8));
  const std::string msg = input_error_of([&] { read_two_column(utf16.path(), 1.0); });
  EXPECT_NE(msg.find(utf16.path() + ":1:1:"), std::string::npos) << msg;
  EXPECT_NE(msg.find("UTF-16"), std::string::npos) << msg;
}

namespace {

// t, NS, EW, UD: each component a different linear function of t, so a wrong column shows.
std::string three_components(const std::string& header) {
  std::string text = header;
  for (int k = 0; k <= 4; ++k) {
    char line[96];
    std::snprintf(line, sizeof line, "%.2f, %d, %d, %d\n", 0.01 * k, k, 10 * k, 100 * k);
    text += line;
  }
  return text;
}

Record read_column(const std::string& path, int number, const std::string& name) {
  TextRecordOptions o;
  o.column.number = number;
  o.column.name = name;
  return read_time_columns(path, 1.0, o);
}

}  // namespace

TEST(MultiColumn, ColumnChosenByNumberOrHeaderName) {
  const TempFile f(".csv", three_components("# station XYZ, units g\ntime [s], NS [g], EW [g], UD [g]\n"));
  for (int number : {2, 3, 4}) {
    const Record r = read_column(f.path(), number, "");
    ASSERT_EQ(r.npts, 5u);
    EXPECT_NEAR(r.dt, 0.01, 1e-15);
    EXPECT_EQ(r.acceleration.values[3], 3.0 * std::pow(10.0, number - 2)) << number;
  }
  // By name: the whole field or its first word, in any case.
  EXPECT_EQ(read_column(f.path(), 0, "EW").acceleration.values[4], 40.0);
  EXPECT_EQ(read_column(f.path(), 0, "ud [g]").acceleration.values[4], 400.0);
  EXPECT_EQ(read_column(f.path(), 0, "ns").acceleration.values[4], 4.0);
  // A header separated by spaces.
  const TempFile g(".txt", three_components("t NS EW UD\n"));
  EXPECT_EQ(read_column(g.path(), 0, "UD").acceleration.values[2], 200.0);
}

TEST(MultiColumn, WrongOrMissingChoiceIsALocatedError) {
  const TempFile f(".csv", three_components("t, NS, EW, UD\n"));
  // No choice: the two-column reader says how to choose, at the third field of the first row.
  std::string msg = input_error_of([&] { read_two_column(f.path(), 1.0); });
  EXPECT_NE(msg.find(f.path() + ":2:"), std::string::npos) << msg;
  EXPECT_NE(msg.find("`column`"), std::string::npos) << msg;
  // A number out of range, the time column, an unknown and an absent header name.
  msg = input_error_of([&] { read_column(f.path(), 5, ""); });
  EXPECT_NE(msg.find(f.path() + ":2: column: expected a column from 2 to 4"), std::string::npos) << msg;
  msg = input_error_of([&] { read_column(f.path(), 1, ""); });
  EXPECT_NE(msg.find("column 1 is time"), std::string::npos) << msg;
  msg = input_error_of([&] { read_column(f.path(), 0, "Z"); });
  EXPECT_NE(msg.find(f.path() + ":1: column: expected one of the header's names (t, NS, EW, UD), got \"Z\""),
            std::string::npos) << msg;
  msg = input_error_of([&] { read_column(f.path(), 0, "t"); });
  EXPECT_NE(msg.find("got column 1 (time)"), std::string::npos) << msg;
  const TempFile bare(".csv", three_components(""));
  msg = input_error_of([&] { read_column(bare.path(), 0, "EW"); });
  EXPECT_NE(msg.find(bare.path() + ":1: column \"EW\": expected a header line naming the 4 columns"),
            std::string::npos) << msg;
  // A row with a field missing.
  const TempFile ragged(".csv", "t,NS,EW\n0,1,2\n0.01,1\n");
  msg = input_error_of([&] { read_column(ragged.path(), 3, ""); });
  EXPECT_NE(msg.find(ragged.path() + ":3: expected 3 columns as on line 2, got 2 field(s)"), std::string::npos) << msg;
}

// `resample: dt` (TextRecordOptions::resample_dt): uneven rows onto the asked step, exactly
// for a linear signal; the refusal of an uneven file names that key.
TEST(TwoColumn, UnevenStepResampledToTheAskedStep) {
  const TempFile f(".txt", "0 0\n0.01 1\n0.02 2\n0.04 4\n0.05 5\n");
  const std::string msg = input_error_of([&] { read_two_column(f.path(), 1.0); });
  EXPECT_NE(msg.find("`resample: <time step>`"), std::string::npos) << msg;
  TextRecordOptions o;
  o.resample_dt = 0.005;
  const Record r = read_time_columns(f.path(), 1.0, o);
  ASSERT_EQ(r.npts, 11u);  // 0 … 0.05 at 0.005
  EXPECT_EQ(r.dt, 0.005);
  for (std::size_t k = 0; k < r.npts; ++k)
    EXPECT_NEAR(r.acceleration.values[k], 0.5 * double(k), 1e-12) << k;  // a = 100 t
  // A step that does not divide the length: the last grid point lies past the last row, where
  // the record (after_end zero) is 0, as resampled() does.
  o.resample_dt = 0.02;
  const Record coarse = read_time_columns(f.path(), 1.0, o);
  ASSERT_EQ(coarse.npts, 4u);  // 0, 0.02, 0.04, 0.06
  EXPECT_NEAR(coarse.acceleration.values[2], 4.0, 1e-12);
  EXPECT_EQ(coarse.acceleration.values[3], 0.0);
  // Absurdly fine: refused, not allocated.
  o.resample_dt = 1e-9;
  EXPECT_NE(input_error_of([&] { read_time_columns(f.path(), 1.0, o); }).find("resample"), std::string::npos);
}

// AT2 unit and step are reported for the app's checks of `unit:` and `dt:`.
TEST(PeerAt2, ReportsTheUnitItRead) {
  const Record r = read_peer_at2(bundled("ElCentro1940_IELC180.AT2"));
  EXPECT_EQ(r.unit, "G");
  EXPECT_EQ(r.unit_to_si, standard_gravity);
  EXPECT_EQ(r.first_data_line, 5);
}
