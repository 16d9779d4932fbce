// libFuzzer harness for the text record readers (records/readers.hpp): two columns, with the
// uneven-step policy both ways; several columns, one chosen by number or by header name, and
// resampled to a given step; one column at a fixed dt. The same bytes feed them all, since a
// single-column file is a two-column file with one field less.
#include "fuzz_common.hpp"
#include "mdem/constants.hpp"
#include "records/readers.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  using namespace mdem::records;
  static mdem::fuzz::ScratchFile file("input.csv");
  const std::string& path = file.write(data, size);
  constexpr double g = mdem::standard_gravity;  // the factor of a file in g, the commonest unit
  mdem::fuzz::expect_input_error_only("read_two_column(reject)",
                                      [&] { (void)read_two_column(path, g, UnevenStep::reject); });
  mdem::fuzz::expect_input_error_only("read_two_column(resample)",
                                      [&] { (void)read_two_column(path, g, UnevenStep::resample); });
  TextRecordOptions by_number;
  by_number.column.number = 3;
  mdem::fuzz::expect_input_error_only("read_time_columns(column 3)",
                                      [&] { (void)read_time_columns(path, g, by_number); });
  TextRecordOptions by_name;
  by_name.column.name = "EW";
  by_name.resample_dt = 0.005;
  mdem::fuzz::expect_input_error_only("read_time_columns(EW, resample 5 ms)",
                                      [&] { (void)read_time_columns(path, g, by_name); });
  mdem::fuzz::expect_input_error_only("read_single_column", [&] { (void)read_single_column(path, 0.01, g); });
  return 0;
}
