// One run of every controller of a scenario (SPEC §8 `simulate`; the report's nominal and worst
// runs; replays with `--run`): designed now, on the same plant and the same random draws.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "smcbench/control/controller_set.hpp"
#include "smcbench/metrics/metrics.hpp"
#include "smcbench/metrics/requirements.hpp"
#include "smcbench/scenario/scenario.hpp"
#include "smcbench/sim/trajectory.hpp"

namespace smcbench {

struct ControllerRun {
  std::string name;
  Trajectory trajectory;
  Trajectory twin;  ///< the same controller on the twin scenario (SPEC §6b)
  MetricValues metrics{};
  RunVerdict verdict;  ///< against the scenario's requirements (SPEC §9)
};

/// Every controller of `scenario` on the plant and draws of run `run` of its seed, with its twin.
/// @throws InputError "cannot design the controllers: …" when a design fails.
std::vector<ControllerRun> run_scenario(const Scenario& scenario, std::uint64_t run);

/// The twin run of every controller of `set` (designed for `scenario`): the twin scenario has no
/// random draws, so one run serves every run of a sweep that does not change it. With `lanes`
/// 1, one at a time on the scalar path; otherwise side by side in SIMD lanes of at most that
/// width, 0 meaning the widest the processor runs (the lane path's precision, sim/lane_loop.hpp).
std::vector<Trajectory> simulate_twins(const Scenario& scenario, const ControllerSet& set,
                                       int lanes = 1);

/// {"status", "diverged_at", <every metric>, "robustness", "violated": [names]} of one run.
nlohmann::ordered_json controller_run_json(const Scenario& scenario, const ControllerRun& run);

/// simulate's outputs: DIR/<controller>/trajectory.csv and DIR/metrics.json
/// ({"scenario": …, "controllers": {"<name>": {status, diverged_at, <metrics>}}, "version": …}).
void write_simulation_outputs(const std::string& out, const Scenario& scenario,
                              const std::vector<ControllerRun>& runs);

}  // namespace smcbench
