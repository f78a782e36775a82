#include "smcbench/sweep/scenario_run.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <memory>
#include <stdexcept>

#include "smcbench/control/controller_set.hpp"
#include "smcbench/io/atomic_file.hpp"
#include "smcbench/scenario/scenario_json.hpp"
#include "smcbench/sim/closed_loop.hpp"
#include "smcbench/sim/lane_loop.hpp"

namespace smcbench {

namespace fs = std::filesystem;

std::vector<ControllerRun> run_scenario(const Scenario& scenario, std::uint64_t run) {
  ControllerSet set;
  try {
    set = design_controllers(scenario);
  } catch (const std::runtime_error& e) {
    throw InputError(std::string("cannot design the controllers: ") + e.what());
  }
  const ClosedLoop loop(scenario, scenario.sweep.seed, run);
  const ClosedLoop twin_loop(twin_scenario(scenario), scenario.sweep.seed, 0);
  std::vector<ControllerRun> runs;
  for (const auto& prototype : set.prototypes) {
    auto controller = prototype->clone();
    ControllerRun r;
    r.name = controller->name();
    twin_loop.run(*controller, r.twin);
    loop.run(*controller, r.trajectory);
    r.metrics = compute_metrics(r.trajectory, scenario.simulation, &r.twin);
    r.verdict = judge_run(scenario.requirements, r.metrics, r.trajectory.status);
    runs.push_back(std::move(r));
  }
  return runs;
}

std::vector<Trajectory> simulate_twins(const Scenario& scenario, const ControllerSet& set,
                                       int lanes) {
  const ClosedLoop twin_loop(twin_scenario(scenario), scenario.sweep.seed, 0);
  const std::size_t count = set.prototypes.size();
  std::vector<Trajectory> twins(count);
  if (lanes != 1) {
    // Controller c is lane c mod W of batch c / W, every lane on the same twin plant.
    const LaneKernelInfo kernel = lane_kernel(lanes);
    const auto width = static_cast<std::size_t>(kernel.width);
    for (std::size_t first = 0; first < count; first += width) {
      const std::size_t n = std::min(width, count - first);
      const LaneClosedLoop batch(std::vector<const ClosedLoop*>(n, &twin_loop), kernel);
      std::unique_ptr<Controller> owned[kMaxLanes];
      Controller* controllers[kMaxLanes] = {};
      Trajectory* outputs[kMaxLanes] = {};
      for (std::size_t l = 0; l < n; ++l) {
        if (set.prototypes[first + l] == nullptr) continue;
        controllers[l] = (owned[l] = set.prototypes[first + l]->clone()).get();
        outputs[l] = &twins[first + l];
      }
      batch.run(controllers, outputs);
    }
    return twins;
  }
  for (std::size_t c = 0; c < count; ++c) {
    if (set.prototypes[c] == nullptr) continue;
    auto controller = set.prototypes[c]->clone();
    twin_loop.run(*controller, twins[c]);
  }
  return twins;
}

nlohmann::ordered_json controller_run_json(const Scenario& scenario, const ControllerRun& r) {
  nlohmann::ordered_json j = metrics_to_json(r.metrics, r.trajectory);
  j["status"] = run_status_name(r.verdict.status);
  j["robustness"] = std::isnan(r.verdict.robustness) ? nlohmann::ordered_json(nullptr)
                                                     : nlohmann::ordered_json(r.verdict.robustness);
  nlohmann::ordered_json violated = nlohmann::ordered_json::array();
  for (std::size_t i = 0; i < scenario.requirements.size(); ++i) {
    if ((r.verdict.violated >> i) & 1u) violated.push_back(scenario.requirements[i].metric);
  }
  j["violated"] = violated;
  return j;
}

void write_simulation_outputs(const std::string& out, const Scenario& scenario,
                              const std::vector<ControllerRun>& runs) {
  nlohmann::ordered_json controllers = nlohmann::ordered_json::object();
  make_directories(out);
  for (const ControllerRun& r : runs) {
    controllers[r.name] = controller_run_json(scenario, r);
    make_directories((fs::path(out) / r.name).string());
    write_file_atomically((fs::path(out) / r.name / "trajectory.csv").string(),
                          trajectory_to_csv(r.trajectory));
  }
  const nlohmann::ordered_json metrics = {{"format", "smcbench-metrics-2"},
                                          {"scenario", scenario_to_json(scenario)},
                                          {"controllers", controllers},
                                          {"version", SMCBENCH_VERSION}};
  write_file_atomically((fs::path(out) / "metrics.json").string(), metrics.dump(2) + "\n");
}

}  // namespace smcbench
