// libFuzzer target: any bytes as a scenario file (see fuzz_inputs.hpp).
#include "fuzz_inputs.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  smcbench::fuzz::scenario_input(data, size);
  return 0;
}
