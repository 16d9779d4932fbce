// libFuzzer harness for the PEER AT2 reader (records/readers.hpp, read_peer_at2).
#include "fuzz_common.hpp"
#include "records/readers.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  static mdem::fuzz::ScratchFile file("input.AT2");
  const std::string& path = file.write(data, size);
  mdem::fuzz::expect_input_error_only("read_peer_at2", [&] { (void)mdem::records::read_peer_at2(path); });
  return 0;
}
