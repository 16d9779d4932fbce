// libFuzzer harness for the text record readers (records/readers.hpp): two columns, with the
// uneven-step policy both ways, and one column at a fixed dt. The same bytes feed all three,
// since a single-column file is a two-column file with one field less.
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
  mdem::fuzz::expect_input_error_only("read_single_column", [&] { (void)read_single_column(path, 0.01, g); });
  return 0;
}
