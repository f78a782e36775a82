// libFuzzer target: lines of --set overrides on a fixed base scenario (see fuzz_inputs.hpp).
#include "fuzz_inputs.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  smcbench::fuzz::set_input(data, size);
  return 0;
}
