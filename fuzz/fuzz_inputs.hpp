// What the libFuzzer targets do with one input, shared with the regression replay in
// tests/scenario/ (so every build, not only Clang's, replays fuzz/regressions/).
//
// Loading (and applying --set overrides) must either succeed or throw ScenarioError, the one-line
// message the user sees: any other exception, a crash, a leak or undefined behaviour is a bug.
#pragma once

#include <cstddef>
#include <cstdint>
#include <sstream>
#include <string>
#include <vector>

#include "smcbench/scenario/scenario_loader.hpp"

namespace smcbench::fuzz {

/// Any bytes as a scenario file.
inline void scenario_input(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    const Scenario s = load_scenario_text(text, "fuzz.yaml");
    // What a loaded scenario promises the rest of the suite: it validates as a run, and its
    // resolved form serialises.
    validate_scenario(s, "fuzz.yaml");
    (void)scenario_to_json(s).dump();
  } catch (const ScenarioError&) {
  }
}

// A base with every kind of node an override may meet: maps, lists, a sweep with dotted keys.
inline constexpr const char* kSetFuzzBase = R"(name: base
plant: {m2: 1.8, viscous: [0.1, 0.1]}
disturbances:
  - {type: sinusoid, amplitude: [2.0, 1.5], frequency: [1.0, 1.0]}
controllers:
  - {name: csmc, type: csmc}
  - {name: osmc, type: osmc, Q: [60, 60, 60, 60]}
sweep:
  runs: 10
  parameters:
    plant.m2: {dist: uniform, low: 1.2, high: 1.8}
)";

/// Each line one PATH=VALUE override (at most 16), applied to kSetFuzzBase.
inline void set_input(const std::uint8_t* data, std::size_t size) {
  std::istringstream lines(std::string(reinterpret_cast<const char*>(data), size));
  std::vector<Override> overrides;
  try {
    for (std::string line; std::getline(lines, line) && overrides.size() < 16;) {
      overrides.push_back(parse_override(line));
    }
    const Scenario s = load_scenario_text(kSetFuzzBase, "base.yaml", overrides);
    validate_scenario(s, "base.yaml");
    (void)scenario_to_json(s).dump();
  } catch (const ScenarioError&) {
  }
}

}  // namespace smcbench::fuzz
