#include "smcbench/scenario/scenario.hpp"

#include <cmath>

namespace smcbench {

int Scenario::steps() const {
  // The loader guarantees that T / Te is an integer up to rounding (SPEC §5: N = T / Te).
  return static_cast<int>(std::llround(simulation.horizon / simulation.sample_time));
}

}  // namespace smcbench
