// libFuzzer harness for the mix.yaml loader (app/mix_file.hpp, parse_mix): YAML text → calibrate::Mix.
// Parsing only (no calibration runs), so no size guard is needed.
#include "app/mix_file.hpp"
#include "fuzz_common.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  mdem::fuzz::expect_input_error_only("parse_mix",
                                      [&] { (void)mdem::app::parse_mix(text, MDEM_SOURCE_DIR "/materials/fuzz.mix.yaml"); });
  return 0;
}
