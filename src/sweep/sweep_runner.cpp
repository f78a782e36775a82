#include "smcbench/sweep/sweep_runner.hpp"

#include <omp.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <exception>
#include <limits>
#include <memory>
#include <stdexcept>

#include "smcbench/control/controller_set.hpp"
#include "smcbench/metrics/requirements.hpp"
#include "smcbench/scenario/scenario_loader.hpp"
#include "smcbench/sim/closed_loop.hpp"
#include "smcbench/sim/lane_loop.hpp"
#include "smcbench/sweep/parameter_sampler.hpp"
#include "smcbench/sweep/scenario_run.hpp"

namespace smcbench {

bool SweepResult::complete() const {
  return std::all_of(done.begin(), done.end(), [](char d) { return d != 0; });
}

SweepResult empty_sweep_result(const Scenario& scenario) {
  const ParameterSampler sampler(scenario);
  SweepResult result;
  for (const auto& c : scenario.controllers) result.controllers.push_back(c.name);
  result.requirements = scenario.requirements;
  result.columns = sampler.columns();
  result.runs.resize(static_cast<std::size_t>(sampler.runs()));
  result.done.assign(static_cast<std::size_t>(sampler.runs()), 0);
  return result;
}

int sweep_lane_width(const Scenario& scenario, int lanes) {
  if (lanes == 1) return 1;
  // A sampled simulation.* field would give the lanes different periods or integrations.
  for (const ParameterDistribution& p : scenario.sweep.parameters) {
    if (p.path.rfind("simulation.", 0) == 0) return 1;
  }
  std::size_t deterministic = 0;
  for (const DisturbanceConfig& d : scenario.disturbances) {
    if (d.type != DisturbanceType::kWhiteNoise) ++deterministic;
  }
  if (deterministic > static_cast<std::size_t>(kMaxLaneTerms)) return 1;
  return lane_kernel(lanes).width;
}

SweepResult run_sweep(const Scenario& scenario, const SweepOptions& options) {
  const ParameterSampler sampler(scenario);
  const std::int64_t runs = sampler.runs();
  SweepResult result = empty_sweep_result(scenario);
  if (options.resume != nullptr) {
    if (options.resume->runs.size() != result.runs.size()) {
      throw std::invalid_argument("the results to resume from have another number of runs");
    }
    for (std::size_t i = 0; i < result.runs.size(); ++i) {
      if (options.resume->done[i]) {
        result.runs[i] = options.resume->runs[i];
        result.done[i] = 1;
      }
    }
  }
  // Publication of finished slots to the checkpoint writer: slot i is complete once
  // finished[i] is set (release), read after an acquire load.
  std::vector<std::atomic<char>> finished(static_cast<std::size_t>(runs));
  std::int64_t already = 0;
  for (std::size_t i = 0; i < finished.size(); ++i) {
    finished[i].store(result.done[i], std::memory_order_relaxed);
    already += result.done[i];
  }
  const auto started = std::chrono::steady_clock::now();
  double last_checkpoint = 0.0;

  // Designed once, shared read-only by every thread (unless the sweep changes the design), and
  // so are the twins (SPEC §6b) unless the sweep changes them.
  // The lane width (1: the scalar path) is the twins' as well as the runs'.
  const int width = sweep_lane_width(scenario, options.lanes);
  const ControllerSet shared = design_controllers(scenario);
  const std::vector<Trajectory> shared_twins =
      sampler.changes_twin() ? std::vector<Trajectory>{} : simulate_twins(scenario, shared, width);
  std::atomic<std::int64_t> done{already};
  // The first failure: a run that could not be set up (wrapped with its index), or the
  // progress/checkpoint callback (e.g. the disk is full), rethrown as is after the loop.
  std::atomic<bool> failed{false};
  std::exception_ptr failure;

  // Publishes finished run i: the checkpoint writer may read its slot from now on; progress and
  // the periodic checkpoint, one thread at a time.
  const auto publish = [&](std::int64_t i) {
    finished[static_cast<std::size_t>(i)].store(1, std::memory_order_release);
    const std::int64_t n = ++done;
    if (options.progress || options.checkpoint) {
#pragma omp critical(smcbench_sweep_progress)
      try {
        if (options.progress) options.progress(n, runs);
        const double t =
            std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
        if (options.checkpoint && !failed.load() &&
            t - last_checkpoint >= options.checkpoint_interval) {
          last_checkpoint = t;
          // Only finished slots are read: the others may be being written.
          SweepResult snapshot;
          snapshot.controllers = result.controllers;
          snapshot.requirements = result.requirements;
          snapshot.columns = result.columns;
          snapshot.runs.resize(result.runs.size());
          snapshot.done.assign(result.runs.size(), 0);
          for (std::size_t j = 0; j < finished.size(); ++j) {
            if (finished[j].load(std::memory_order_acquire)) {
              snapshot.done[j] = 1;
              snapshot.runs[j] = result.runs[j];
            }
          }
          options.checkpoint(snapshot);
        }
      } catch (...) {
        // An exception must not leave the parallel region: record it, stop starting runs.
#pragma omp critical(smcbench_sweep_failure)
        if (!failed.exchange(true)) failure = std::current_exception();
      }
    }
  };

  // SIMD lanes (issue 16): blocks of `width` consecutive run indices, one run per lane. A block
  // is a fixed set of indices whatever the thread count, and a lane's result never depends on
  // the other lanes, so runs.csv is the same for any --threads, shard or resume.
  const LaneKernelInfo kernel = lane_kernel(width);
  if (width > 1) {
#pragma omp parallel num_threads(std::max(1, options.threads))
    {
      const std::size_t count = shared.prototypes.size();
      std::vector<std::vector<std::unique_ptr<Controller>>> lane_controllers(
          static_cast<std::size_t>(width));
      for (auto& lane : lane_controllers) {
        for (const auto& p : shared.prototypes) lane.push_back(p->clone());
      }
      std::vector<Trajectory> trajectories(static_cast<std::size_t>(width));
      std::vector<Trajectory> own_twins(static_cast<std::size_t>(width));
      const std::int64_t blocks = (runs + width - 1) / width;
#pragma omp for schedule(dynamic, 1)
      for (std::int64_t block = 0; block < blocks; ++block) {
        struct LaneRun {
          std::int64_t i = 0;
          Scenario scenario;
          ControllerSet own;
          std::unique_ptr<ClosedLoop> loop, twin_loop;
        };
        std::vector<LaneRun> lanes;
        for (int l = 0; l < width; ++l) {
          const std::int64_t i = block * width + l;
          if (i >= runs) break;
          if (failed.load() || i % options.shard_count != options.shard_index) continue;
          if (finished[static_cast<std::size_t>(i)].load(std::memory_order_relaxed)) continue;
          if (options.stop != nullptr && options.stop->load()) continue;
          SweepRun& slot = result.runs[static_cast<std::size_t>(i)];
          slot.parameters = sampler.sample(i);
          try {
            LaneRun r;
            r.i = i;
            r.scenario = sampler.apply(slot.parameters);
            validate_scenario(r.scenario, "run " + std::to_string(i));
            if (sampler.changes_design())
              r.own = design_controllers(r.scenario, DesignFailures::kRecord);
            r.loop = std::make_unique<ClosedLoop>(r.scenario, scenario.sweep.seed,
                                                  static_cast<std::uint64_t>(i));
            if (sampler.changes_twin()) {
              r.twin_loop =
                  std::make_unique<ClosedLoop>(twin_scenario(r.scenario), scenario.sweep.seed, 0);
            }
            slot.outcomes.assign(count, ControllerOutcome{});
            lanes.push_back(std::move(r));
          } catch (const std::exception& e) {
#pragma omp critical(smcbench_sweep_failure)
            if (!failed.exchange(true)) {
              failure = std::make_exception_ptr(
                  std::runtime_error("run " + std::to_string(i) + ": " + e.what()));
            }
          }
        }
        if (lanes.empty() || failed.load()) continue;
        try {
          std::vector<const ClosedLoop*> loops, twin_loops;
          loops.reserve(lanes.size());
          for (const LaneRun& r : lanes) {
            loops.push_back(r.loop.get());
            if (r.twin_loop) twin_loops.push_back(r.twin_loop.get());
          }
          const LaneClosedLoop lane_loop(loops, kernel);
          // The runs' own twins (a sweep that changes them), side by side like the runs.
          std::unique_ptr<LaneClosedLoop> twin_lane_loop;
          if (!twin_loops.empty())
            twin_lane_loop = std::make_unique<LaneClosedLoop>(twin_loops, kernel);
          for (std::size_t c = 0; c < count; ++c) {
            Controller* controllers[kMaxLanes] = {};
            Trajectory* outputs[kMaxLanes] = {};
            std::unique_ptr<Controller> fresh[kMaxLanes];
            for (std::size_t l = 0; l < lanes.size(); ++l) {
              LaneRun& r = lanes[l];
              ControllerOutcome& outcome = result.runs[static_cast<std::size_t>(r.i)].outcomes[c];
              if (sampler.changes_design() && r.own.prototypes[c] == nullptr) {
                outcome.metrics.fill(std::numeric_limits<double>::quiet_NaN());
                const RunVerdict verdict =
                    judge_run(r.scenario.requirements, outcome.metrics, RunStatus::kFailed);
                outcome.status = verdict.status;
                outcome.robustness = verdict.robustness;
                outcome.violated = verdict.violated;
                continue;
              }
              controllers[l] = sampler.changes_design()
                                   ? (fresh[l] = r.own.prototypes[c]->clone()).get()
                                   : lane_controllers[l][c].get();
              outputs[l] = &trajectories[l];
            }
            lane_loop.run(controllers, outputs);
            if (twin_lane_loop) {
              // Every lane has its twin (changes_twin is the sweep's, not a run's); run() resets
              // the controllers first.
              Trajectory* twin_outputs[kMaxLanes] = {};
              for (std::size_t l = 0; l < lanes.size(); ++l) {
                if (controllers[l] != nullptr) twin_outputs[l] = &own_twins[l];
              }
              twin_lane_loop->run(controllers, twin_outputs);
            }
            for (std::size_t l = 0; l < lanes.size(); ++l) {
              if (controllers[l] == nullptr) continue;
              LaneRun& r = lanes[l];
              ControllerOutcome& outcome = result.runs[static_cast<std::size_t>(r.i)].outcomes[c];
              const Trajectory* twin = r.twin_loop ? &own_twins[l] : &shared_twins[c];
              const Trajectory& trajectory = trajectories[l];
              outcome.diverged_at = trajectory.diverged_at;
              outcome.metrics = compute_metrics(trajectory, r.scenario.simulation, twin);
              const RunVerdict verdict =
                  judge_run(r.scenario.requirements, outcome.metrics, trajectory.status);
              outcome.status = verdict.status;
              outcome.robustness = verdict.robustness;
              outcome.violated = verdict.violated;
            }
          }
        } catch (const std::exception& e) {
#pragma omp critical(smcbench_sweep_failure)
          if (!failed.exchange(true)) {
            failure = std::make_exception_ptr(
                std::runtime_error("run " + std::to_string(lanes.front().i) + ": " + e.what()));
          }
        }
        if (failed.load()) continue;
        for (const LaneRun& r : lanes) publish(r.i);
      }
    }
  }
  // The scalar path (lanes = 1: Part I's, one run at a time); it skips everything after a
  // lane sweep.
#pragma omp parallel num_threads(std::max(1, options.threads))
  {
    // Per-thread run state: controller clones and a trajectory buffer, reused across runs.
    std::vector<std::unique_ptr<Controller>> controllers;
    for (const auto& p : shared.prototypes) controllers.push_back(p->clone());
    Trajectory trajectory, own_twin;

#pragma omp for schedule(dynamic, 4)
    for (std::int64_t i = 0; i < runs; ++i) {
      if (width > 1 || failed.load() || i % options.shard_count != options.shard_index) continue;
      if (finished[static_cast<std::size_t>(i)].load(std::memory_order_relaxed)) continue;
      if (options.stop != nullptr && options.stop->load()) continue;
      SweepRun& slot = result.runs[static_cast<std::size_t>(i)];
      slot.parameters = sampler.sample(i);
      try {
        const Scenario run_scenario = sampler.apply(slot.parameters);
        // The load-time support checks make this a guarantee; it names the field if not.
        validate_scenario(run_scenario, "run " + std::to_string(i));
        // A design that fails at a sampled point (say, no stabilising DARE solution) is that
        // controller's recorded result for this run, not the end of the sweep.
        ControllerSet own;
        if (sampler.changes_design())
          own = design_controllers(run_scenario, DesignFailures::kRecord);
        const ClosedLoop loop(run_scenario, scenario.sweep.seed, static_cast<std::uint64_t>(i));
        slot.outcomes.assign(controllers.size(), ControllerOutcome{});
        std::unique_ptr<ClosedLoop> twin_loop;
        if (sampler.changes_twin()) {
          twin_loop =
              std::make_unique<ClosedLoop>(twin_scenario(run_scenario), scenario.sweep.seed, 0);
        }
        for (std::size_t c = 0; c < controllers.size(); ++c) {
          ControllerOutcome& outcome = slot.outcomes[c];
          if (sampler.changes_design() && own.prototypes[c] == nullptr) {
            outcome.metrics.fill(std::numeric_limits<double>::quiet_NaN());
            const RunVerdict verdict =
                judge_run(run_scenario.requirements, outcome.metrics, RunStatus::kFailed);
            outcome.status = verdict.status;
            outcome.robustness = verdict.robustness;
            outcome.violated = verdict.violated;
            continue;
          }
          std::unique_ptr<Controller> fresh;
          Controller& controller =
              sampler.changes_design() ? *(fresh = own.prototypes[c]->clone()) : *controllers[c];
          const Trajectory* twin = &own_twin;
          if (twin_loop) {
            twin_loop->run(controller, own_twin);
          } else {
            twin = &shared_twins[c];
          }
          loop.run(controller, trajectory);
          outcome.diverged_at = trajectory.diverged_at;
          outcome.metrics = compute_metrics(trajectory, run_scenario.simulation, twin);
          const RunVerdict verdict =
              judge_run(run_scenario.requirements, outcome.metrics, trajectory.status);
          outcome.status = verdict.status;
          outcome.robustness = verdict.robustness;
          outcome.violated = verdict.violated;
        }
      } catch (const std::exception& e) {
#pragma omp critical(smcbench_sweep_failure)
        if (!failed.exchange(true)) {
          failure = std::make_exception_ptr(
              std::runtime_error("run " + std::to_string(i) + ": " + e.what()));
        }
      }
      if (failed.load()) continue;
      publish(i);
    }
  }
  if (failed) std::rethrow_exception(failure);
  for (std::size_t i = 0; i < finished.size(); ++i) result.done[i] = finished[i].load();
  return result;
}

}  // namespace smcbench
