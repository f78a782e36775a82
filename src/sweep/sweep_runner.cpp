#include "smcbench/sweep/sweep_runner.hpp"

#include <omp.h>

#include <atomic>
#include <memory>
#include <stdexcept>

#include "smcbench/control/controller_set.hpp"
#include "smcbench/io/csv_writer.hpp"
#include "smcbench/sim/closed_loop.hpp"
#include "smcbench/sweep/parameter_sampler.hpp"

namespace smcbench {

SweepResult run_sweep(const Scenario& scenario, const SweepOptions& options) {
  const ParameterSampler sampler(scenario);
  const std::int64_t runs = sampler.runs();
  SweepResult result;
  for (const auto& c : scenario.controllers) result.controllers.push_back(c.name);
  result.columns = sampler.columns();
  result.runs.resize(static_cast<std::size_t>(runs));

  // Designed once, shared read-only by every thread (unless the sweep changes the design).
  const ControllerSet shared = design_controllers(scenario);
  std::atomic<std::int64_t> done{0};
  std::atomic<bool> failed{false};
  std::string failure;

#pragma omp parallel num_threads(std::max(1, options.threads))
  {
    // Per-thread run state: controller clones and a trajectory buffer, reused across runs.
    std::vector<std::unique_ptr<Controller>> controllers;
    for (const auto& p : shared.prototypes) controllers.push_back(p->clone());
    Trajectory trajectory;

#pragma omp for schedule(dynamic, 4)
    for (std::int64_t i = 0; i < runs; ++i) {
      if (failed.load()) continue;
      SweepRun& slot = result.runs[static_cast<std::size_t>(i)];
      slot.parameters = sampler.sample(i);
      try {
        const Scenario run_scenario = sampler.apply(slot.parameters);
        ControllerSet own;
        if (sampler.changes_design()) own = design_controllers(run_scenario);
        const ClosedLoop loop(run_scenario, scenario.sweep.seed, static_cast<std::uint64_t>(i));
        slot.outcomes.resize(controllers.size());
        for (std::size_t c = 0; c < controllers.size(); ++c) {
          std::unique_ptr<Controller> fresh;
          Controller& controller =
              sampler.changes_design() ? *(fresh = own.prototypes[c]->clone()) : *controllers[c];
          loop.run(controller, trajectory);
          ControllerOutcome& outcome = slot.outcomes[c];
          outcome.status = trajectory.status;
          outcome.diverged_at = trajectory.diverged_at;
          outcome.metrics = compute_metrics(trajectory, run_scenario.simulation);
        }
      } catch (const std::exception& e) {
#pragma omp critical(smcbench_sweep_failure)
        if (!failed.exchange(true)) failure = "run " + std::to_string(i) + ": " + e.what();
      }
      const std::int64_t n = ++done;
      if (options.progress) {
#pragma omp critical(smcbench_sweep_progress)
        options.progress(n, runs);
      }
    }
  }
  if (failed) throw std::runtime_error(failure);
  return result;
}

std::string sweep_runs_csv(const SweepResult& result) {
  std::string out = "run,controller,status";
  for (const auto& c : result.columns) out += "," + c;
  for (const auto& m : metric_names()) out += "," + m;
  out += '\n';
  for (std::size_t i = 0; i < result.runs.size(); ++i) {
    const SweepRun& run = result.runs[i];
    for (std::size_t c = 0; c < result.controllers.size(); ++c) {
      const ControllerOutcome& o = run.outcomes[c];
      out += std::to_string(i) + "," + result.controllers[c] + "," +
             (o.status == RunStatus::kOk ? "ok" : "diverged");
      for (double v : run.parameters) out += "," + format_csv_number(v);
      for (double v : o.metrics) out += "," + format_csv_number(v);
      out += '\n';
    }
  }
  return out;
}

}  // namespace smcbench
