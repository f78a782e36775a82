// smcbench: the command line (SPEC §8). Exit codes: 0 success, 1 a check failed, 2 bad input,
// 3 an output could not be written (disk full, I/O error), 130/143 a sweep interrupted by
// SIGINT/SIGTERM with its checkpoint written.
#include <fcntl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <csignal>
#include <tuple>
#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <stdexcept>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>
#ifdef SMCBENCH_WITH_MPI
#include <mpi.h>
#endif
#include <nlohmann/json.hpp>

#include "smcbench/control/controller_set.hpp"
#include "smcbench/io/atomic_file.hpp"
#include "smcbench/metrics/metrics.hpp"
#include "smcbench/model/two_link_arm.hpp"
#include "smcbench/report/report_data.hpp"
#include "smcbench/report/robustness_compare.hpp"
#include "smcbench/scenario/scenario_loader.hpp"
#include "smcbench/sim/closed_loop.hpp"
#include "smcbench/sweep/parameter_sampler.hpp"
#include "smcbench/sweep/statistics.hpp"
#include "smcbench/sweep/sweep_checkpoint.hpp"
#include "smcbench/sweep/sweep_directory.hpp"
#include "smcbench/sweep/sweep_runner.hpp"

namespace fs = std::filesystem;
using namespace smcbench;

namespace {

constexpr int kExitOk = 0;
constexpr int kExitBadInput = 2;
constexpr int kExitOutputFailed = 3;

// The work a sweep may ask for without --max-work: RK4 steps over all runs and controllers.
constexpr double kDefaultMaxWork = 1e11;

// Bad input from the user: message printed, exit code 2.
struct UsageError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

std::vector<Override> parse_overrides(const std::vector<std::string>& sets) {
  std::vector<Override> overrides;
  overrides.reserve(sets.size());
  for (const auto& s : sets) overrides.push_back(parse_override(s));
  return overrides;
}

// The folder holding reports/ and scenarios/: the source tree, or the installed data dir.
fs::path data_dir() {
  // Read once, before any thread exists.
  if (const char* env = std::getenv("SMCBENCH_DATA_DIR")) return env;  // NOLINT(concurrency-mt-unsafe)
  if (fs::exists(fs::path(SMCBENCH_SOURCE_DIR) / "reports")) return SMCBENCH_SOURCE_DIR;
  return SMCBENCH_DATA_DIR;
}

int run_process(const std::vector<std::string>& argv, bool quiet) {
  // Everything the child needs is prepared before fork(): after it, in a process that has run
  // OpenMP threads, the child may only make async-signal-safe calls.
  std::vector<char*> args;
  args.reserve(argv.size() + 1);
  for (const auto& a : argv) args.push_back(const_cast<char*>(a.c_str()));
  args.push_back(nullptr);
  const pid_t pid = ::fork();
  if (pid < 0) throw std::runtime_error("cannot start " + argv.front());
  if (pid == 0) {
    if (quiet) {
      const int null = ::open("/dev/null", O_WRONLY | O_CLOEXEC);
      if (null >= 0) {
        ::dup2(null, STDOUT_FILENO);
        ::dup2(null, STDERR_FILENO);
      }
    }
    ::execvp(args[0], args.data());
    ::_exit(127);
  }
  int status = 0;
  while (::waitpid(pid, &status, 0) < 0) {
    if (errno != EINTR) throw std::runtime_error("cannot wait for " + argv.front());
  }
  return WIFEXITED(status) ? WEXITSTATUS(status) : 128;
}

// A Python that can import matplotlib: Debian's /usr/bin/python3 first (the first python3 on
// PATH may lack Debian's packages), then python3 from PATH.
std::string find_plotting_python() {
  for (const char* candidate : {"/usr/bin/python3", "python3"}) {
    if (run_process({candidate, "-c", "import matplotlib, numpy"}, true) == 0) return candidate;
  }
  throw UsageError(
      "figures need Python 3 with matplotlib and numpy (apt-get install python3-matplotlib "
      "python3-numpy), or pass --no-figures");
}

Scenario load(const std::string& path, const std::vector<std::string>& sets) {
  return load_scenario_file(path, parse_overrides(sets));
}

void print_json(const nlohmann::ordered_json& j) { std::cout << j.dump(2) << "\n"; }

// `smcbench model`: B, C, G and q̈ at one state, for inspection.
int command_model(const std::string& scenario_path, const std::vector<std::string>& sets,
                  const std::vector<double>& q, const std::vector<double>& dq,
                  const std::vector<double>& tau, bool plant) {
  const Scenario s = scenario_path.empty()
                         ? load_scenario_text("{}", "defaults", parse_overrides(sets))
                         : load(scenario_path, sets);
  const TwoLinkArm arm(plant ? s.plant : s.model);
  const Eigen::Vector2d qv(q[0], q[1]), dqv(dq[0], dq[1]), tv(tau[0], tau[1]);
  const Eigen::Matrix2d B = arm.inertia(qv), C = arm.coriolis(qv, dqv);
  const Eigen::Vector2d G = arm.gravity(qv), ddq = arm.forward_dynamics(qv, dqv, tv);
  auto mat = [](const Eigen::Matrix2d& M) {
    return nlohmann::ordered_json::array({{M(0, 0), M(0, 1)}, {M(1, 0), M(1, 1)}});
  };
  print_json({{"q", q},
              {"dq", dq},
              {"tau", tau},
              {"B", mat(B)},
              {"C", mat(C)},
              {"G", {G[0], G[1]}},
              {"ddq", {ddq[0], ddq[1]}},
              {"energy", arm.energy(qv, dqv)}});
  return kExitOk;
}

int command_simulate(const std::string& scenario_path, const std::vector<std::string>& sets,
                     const std::string& out, bool figures, long long run) {
  const auto start = std::chrono::steady_clock::now();
  const Scenario scenario = load(scenario_path, sets);
  check_output_directory(out);
  const std::string python = figures ? find_plotting_python() : "";
  ControllerSet set;
  try {
    set = design_controllers(scenario);
  } catch (const std::runtime_error& e) {
    throw UsageError(std::string("cannot design the controllers: ") + e.what());
  }

  // Every controller on the same plant and the same random draws (run `run` of the sweep seed).
  if (run < 0) throw UsageError("--run must be >= 0");
  const ClosedLoop loop(scenario, scenario.sweep.seed, static_cast<std::uint64_t>(run));
  nlohmann::ordered_json controllers = nlohmann::ordered_json::object();
  std::vector<std::pair<std::string, std::string>> csv_files;
  for (const auto& prototype : set.prototypes) {
    auto controller = prototype->clone();
    Trajectory trajectory;
    loop.run(*controller, trajectory);
    const MetricValues metrics = compute_metrics(trajectory, scenario.simulation);
    controllers[controller->name()] = metrics_to_json(metrics, trajectory);
    csv_files.emplace_back(controller->name(), trajectory_to_csv(trajectory));
  }

  make_directories(out);
  for (const auto& [name, csv] : csv_files) {
    make_directories((fs::path(out) / name).string());
    write_file_atomically((fs::path(out) / name / "trajectory.csv").string(), csv);
  }
  const nlohmann::ordered_json metrics = {{"scenario", scenario_to_json(scenario)},
                                  {"controllers", controllers},
                                  {"version", SMCBENCH_VERSION}};
  write_file_atomically((fs::path(out) / "metrics.json").string(), metrics.dump(2) + "\n");
  if (figures) {
    const std::string script = (data_dir() / "reports" / "plot_simulation.py").string();
    if (run_process({python, script, out}, false) != 0) {
      throw std::runtime_error("the figure script " + script + " failed");
    }
  }
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  std::fprintf(stderr, "simulate: %s, %zu controllers, %d steps -> %s (%.2f s)\n",
               scenario.name.c_str(), set.prototypes.size(), scenario.steps(), out.c_str(),
               seconds);
  for (const auto& [name, m] : controllers.items()) {
    std::fprintf(stderr, "  %-16s %-8s rmse_q1 %.3g rad  rmse_q2 %.3g rad\n", name.c_str(),
                 m["status"].get<std::string>().c_str(),
                 m["rmse_q1"].is_null() ? NAN : m["rmse_q1"].get<double>(),
                 m["rmse_q2"].is_null() ? NAN : m["rmse_q2"].get<double>());
  }
  return kExitOk;
}

// Set by SIGINT/SIGTERM: the sweep finishes the runs in flight, checkpoints and exits 130/143.
std::atomic<bool> g_stop{false};
std::atomic<int> g_signal{0};
extern "C" void request_stop(int signal) {
  g_signal.store(signal);
  g_stop.store(true);
}

int interrupted_exit_code() { return 128 + (g_signal.load() != 0 ? g_signal.load() : SIGTERM); }

struct SweepCommand {
  std::string scenario_path, out;
  std::vector<std::string> sets;
  long long runs = 0, seed = 0;
  bool runs_given = false, seed_given = false;
  int threads = 1;
  bool progress = false, resume = false;
  std::string shard;  // "i/n"
  double checkpoint_every = 10.0;  // seconds between checkpoints of a single process
  double max_work = kDefaultMaxWork;
};

// The outputs of a complete sweep: runs.csv, summary.json, manifest.json (atomically).
void write_sweep_outputs(const std::string& out, const Scenario& scenario,
                         const SweepResult& result, int threads, int ranks, double seconds,
                         int shards = 1) {
  const nlohmann::ordered_json summary = summarise_sweep(result, scenario.sweep.seed);
  const nlohmann::ordered_json manifest = {
      {"version", SMCBENCH_VERSION},
      {"git_revision", SMCBENCH_GIT_REVISION},
      {"scenario", scenario_to_json(scenario)},
      {"scenario_hash", scenario_hash(scenario)},
      {"seed", scenario.sweep.seed},
      {"runs", result.runs.size()},
      {"threads", threads},
      {"ranks", ranks},
      {"shards", shards},
      {"wall_time_s", seconds}};
  make_directories(out);
  // The complete checkpoint goes first: until the last output is in place and the checkpoint
  // removed, the directory reads as unfinished (resumable), never as a mix of old and new files.
  write_file_atomically((fs::path(out) / "checkpoint.json").string(),
                        checkpoint_to_text(result, scenario));
  write_file_atomically((fs::path(out) / "runs.csv").string(), sweep_runs_csv(result));
  write_file_atomically((fs::path(out) / "summary.json").string(), summary.dump(2) + "\n");
  write_file_atomically((fs::path(out) / "manifest.json").string(), manifest.dump(2) + "\n");
  if (!fs::remove(fs::path(out) / "checkpoint.json")) {
    throw OutputError("cannot remove " + (fs::path(out) / "checkpoint.json").string());
  }
  std::string rates;
  for (const auto& [name, c] : summary["controllers"].items()) {
    rates += " " + name + " " + std::to_string(c["diverged"].get<long long>()) + "/" +
             std::to_string(c["count"].get<long long>()) + " diverged";
    if (c["failed"].get<long long>() > 0) {
      rates += ", " + std::to_string(c["failed"].get<long long>()) + " failed";
    }
    rates += ";";
  }
  std::fprintf(stderr, "sweep: %s, %zu runs x %zu controllers in %.1f s (%d threads, %d ranks, %d shards) ->%s %s\n",
               scenario.name.c_str(), result.runs.size(), result.controllers.size(), seconds,
               threads, ranks, shards, rates.c_str(), out.c_str());
}

std::pair<long long, long long> parse_shard(const std::string& text) {
  long long i = -1, n = -1;
  char tail = 0;
  if (std::sscanf(text.c_str(), "%lld/%lld%c", &i, &n, &tail) != 2 || n < 1 || i < 0 || i >= n) {
    throw UsageError("--shard " + text + ": expected i/n with 0 <= i < n, e.g. --shard 0/4");
  }
  return {i, n};
}

std::int64_t count_done(const SweepResult& result) {
  std::int64_t n = 0;
  for (char d : result.done) n += d;
  return n;
}

int command_sweep(SweepCommand cmd, int rank, int ranks) {
  const auto start = std::chrono::steady_clock::now();
  if (cmd.runs_given) {
    if (cmd.runs < 1 || cmd.runs > 100000000) {
      throw UsageError("--runs " + std::to_string(cmd.runs) + ": expected an integer in [1, 100000000]");
    }
    cmd.sets.push_back("sweep.runs=" + std::to_string(cmd.runs));
  }
  if (cmd.seed_given) {
    if (cmd.seed < 0) throw UsageError("--seed " + std::to_string(cmd.seed) + ": expected an integer >= 0");
    cmd.sets.push_back("sweep.seed=" + std::to_string(cmd.seed));
  }
  const Scenario scenario = load(cmd.scenario_path, cmd.sets);
  check_output_directory(cmd.out);
  if (cmd.threads < 1) throw UsageError("--threads must be at least 1");
  if (!(cmd.checkpoint_every > 0.0) || !std::isfinite(cmd.checkpoint_every)) {
    throw UsageError("--checkpoint-every must be a finite number of seconds > 0");
  }
  if (!(cmd.max_work > 0.0)) throw UsageError("--max-work must be > 0");

  std::int64_t runs = 0;
  try {
    runs = ParameterSampler::run_count(scenario);
  } catch (const std::invalid_argument& e) {
    throw UsageError(cmd.scenario_path + ": " + e.what());
  }
  // The work asked for, in RK4 steps: a typo (runs: 1e8, substeps: 1e5) is caught here, not
  // after a week of CPU.
  const double work = static_cast<double>(runs) *
                      static_cast<double>(scenario.controllers.size()) * scenario.steps() *
                      scenario.simulation.substeps;
  if (work > cmd.max_work) {
    char text[256];
    std::snprintf(text, sizeof(text),
                  "%s: the sweep asks for %.3g RK4 steps (runs x controllers x steps x substeps), "
                  "above the bound %.3g: lower sweep.runs or simulation.substeps, or raise the "
                  "bound with --max-work",
                  cmd.scenario_path.c_str(), work, cmd.max_work);
    throw UsageError(text);
  }
  try {
    ParameterSampler check(scenario);
    (void)check;
  } catch (const std::invalid_argument& e) {
    throw UsageError(cmd.scenario_path + ": " + e.what());
  }
  try {
    design_controllers(scenario);
  } catch (const std::runtime_error& e) {
    throw UsageError(std::string("cannot design the controllers: ") + e.what());
  }
  long long shard_index = 0, shard_count = 1;
  if (!cmd.shard.empty()) {
    if (ranks > 1) throw UsageError("--shard and MPI ranks cannot be combined");
    std::tie(shard_index, shard_count) = parse_shard(cmd.shard);
  }
  if (ranks > 1) {
    shard_index = rank;
    shard_count = ranks;
  }
  const fs::path checkpoint_path = fs::path(cmd.out) / "checkpoint.json";
  SweepResult known = empty_sweep_result(scenario);
  if (cmd.resume) {
    if (!fs::exists(checkpoint_path) && sweep_directory_state(cmd.out) == SweepDirectoryState::kFinished) {
      // Killed after its last output was in place: nothing is left to do, if it is this sweep.
      const auto manifest = nlohmann::json::parse(read_text_file((fs::path(cmd.out) / "manifest.json").string()), nullptr, false);
      if (!manifest.is_discarded() && manifest.value("scenario_hash", "") == scenario_hash(scenario)) {
        std::fprintf(stderr, "sweep: %s is already finished\n", cmd.out.c_str());
        return kExitOk;
      }
      throw UsageError("--resume: " + cmd.out + " holds a finished sweep of another scenario");
    }
    if (!fs::exists(checkpoint_path)) {
      throw UsageError("--resume: " + checkpoint_path.string() + " does not exist");
    }
    try {
      merge_checkpoint(read_text_file(checkpoint_path.string()), checkpoint_path.string(),
                       scenario, known);
    } catch (const std::runtime_error& e) {
      throw UsageError(std::string("--resume: ") + e.what());
    }
  }

  SweepOptions options;
  options.threads = cmd.threads;
  options.shard_index = shard_index;
  options.shard_count = shard_count;
  options.resume = &known;
  options.stop = &g_stop;
  options.checkpoint_interval = cmd.checkpoint_every;
  if (rank == 0 && (cmd.progress || ::isatty(STDERR_FILENO))) {
    options.progress = [start, last = std::make_shared<double>(-1.0)](std::int64_t done,
                                                                      std::int64_t total) {
      const double t =
          std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
      if (done != total && t - *last < 0.5) return;
      *last = t;
      const double rate = done / std::max(t, 1e-9);
      std::fprintf(stderr, "\rsweep: %lld/%lld runs, %.1f runs/s, ETA %.0f s   ",
                   static_cast<long long>(done), static_cast<long long>(total), rate,
                   (total - done) / std::max(rate, 1e-9));
      if (done == total) std::fprintf(stderr, "\n");
    };
  }
  // A single process keeps its checkpoint up to date, so that even a SIGKILL loses little.
  const bool single = ranks == 1 && shard_count == 1;
  if (single) {
    make_directories(cmd.out);
    remove_stale_temporaries(cmd.out);
    options.checkpoint = [&](const SweepResult& partial) {
      write_file_atomically(checkpoint_path.string(), checkpoint_to_text(partial, scenario));
    };
  }
  std::signal(SIGINT, request_stop);
  std::signal(SIGTERM, request_stop);
  SweepResult result;
  try {
    result = run_sweep(scenario, options);
  } catch (const OutputError& e) {
    if (fs::exists(checkpoint_path)) {
      throw OutputError(std::string(e.what()) + "; the last checkpoint " + checkpoint_path.string() +
                        " is kept: continue with --resume once the output can be written");
    }
    throw;
  }
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();

#ifdef SMCBENCH_WITH_MPI
  if (ranks > 1) {
    // Every rank's runs go to rank 0 as checkpoint text and are merged in index order.
    const std::string mine = checkpoint_to_text(result, scenario);
    int length = static_cast<int>(mine.size());
    std::vector<int> lengths(static_cast<std::size_t>(ranks)), offsets(static_cast<std::size_t>(ranks));
    MPI_Gather(&length, 1, MPI_INT, lengths.data(), 1, MPI_INT, 0, MPI_COMM_WORLD);
    std::string all;
    if (rank == 0) {
      int total = 0;
      for (int r = 0; r < ranks; ++r) {
        offsets[static_cast<std::size_t>(r)] = total;
        total += lengths[static_cast<std::size_t>(r)];
      }
      all.resize(static_cast<std::size_t>(total));
    }
    MPI_Gatherv(mine.data(), length, MPI_CHAR, all.data(), lengths.data(), offsets.data(),
                MPI_CHAR, 0, MPI_COMM_WORLD);
    int stopped = g_stop.load() ? 1 : 0, any_stopped = 0;
    MPI_Allreduce(&stopped, &any_stopped, 1, MPI_INT, MPI_MAX, MPI_COMM_WORLD);
    if (rank != 0) return any_stopped ? interrupted_exit_code() : kExitOk;
    result = empty_sweep_result(scenario);
    for (int r = 0; r < ranks; ++r) {
      merge_checkpoint(all.substr(static_cast<std::size_t>(offsets[static_cast<std::size_t>(r)]),
                                  static_cast<std::size_t>(lengths[static_cast<std::size_t>(r)])),
                       "rank " + std::to_string(r), scenario, result);
    }
    for (std::size_t i = 0; i < known.done.size(); ++i) {
      if (known.done[i]) {
        result.runs[i] = known.runs[i];
        result.done[i] = 1;
      }
    }
  }
#endif

  if (shard_count > 1 && ranks == 1) {
    // One shard of an array job: its runs only, to be combined by `smcbench merge`.
    make_directories(cmd.out);
    write_file_atomically(checkpoint_path.string(), checkpoint_to_text(result, scenario));
    std::fprintf(stderr, "sweep: shard %lld/%lld, %lld runs in %.1f s -> %s (combine with smcbench merge)\n",
                 shard_index, shard_count, static_cast<long long>(count_done(result)), seconds,
                 checkpoint_path.c_str());
    return g_stop.load() ? interrupted_exit_code() : kExitOk;
  }
  if (!result.complete()) {
    make_directories(cmd.out);
    write_file_atomically(checkpoint_path.string(), checkpoint_to_text(result, scenario));
    std::fprintf(stderr,
                 "sweep: interrupted after %lld of %zu runs; checkpoint in %s (continue with --resume)\n",
                 static_cast<long long>(count_done(result)), result.runs.size(),
                 checkpoint_path.c_str());
    return interrupted_exit_code();
  }
  write_sweep_outputs(cmd.out, scenario, result, cmd.threads, ranks, seconds);
  return kExitOk;
}

// `smcbench merge SHARD_DIR… --out DIR`: the outputs of a sweep run as independent shards.
int command_merge(const std::vector<std::string>& dirs, const std::string& out) {
  const auto start = std::chrono::steady_clock::now();
  check_output_directory(out);
  std::vector<std::pair<std::string, std::string>> texts;
  for (const auto& d : dirs) {
    const std::string path = (fs::path(d) / "checkpoint.json").string();
    try {
      texts.emplace_back(path, read_text_file(path));
    } catch (const std::runtime_error& e) {
      throw UsageError(std::string(e.what()) + " (not a shard directory)");
    }
  }
  Scenario scenario;
  SweepResult result;
  try {
    scenario = checkpoint_scenario(texts.front().second, texts.front().first);
    result = empty_sweep_result(scenario);
    for (const auto& [path, text] : texts) merge_checkpoint(text, path, scenario, result);
  } catch (const std::runtime_error& e) {
    throw UsageError(e.what());
  }
  const std::int64_t missing = static_cast<std::int64_t>(result.runs.size()) - count_done(result);
  if (missing > 0) {
    throw UsageError("merge: " + std::to_string(missing) + " of " +
                     std::to_string(result.runs.size()) + " runs are in none of the shards");
  }
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  write_sweep_outputs(out, scenario, result, 0, 1, seconds, static_cast<int>(dirs.size()));
  return kExitOk;
}

// `smcbench report RUN_DIR… --out REPORT_DIR [--history DB]`: data from C++, then the renderer.
int command_report(const std::vector<std::string>& dirs, const std::string& out,
                   const std::string& history, const std::string& benchmarks,
                   const std::string& self) {
  const auto start = std::chrono::steady_clock::now();
  check_output_directory(out);
  const std::string python = find_plotting_python();
  // Built in a sibling directory and moved into place at the end: a failed or killed report
  // leaves the previous one whole.
  const fs::path target = fs::absolute(out).lexically_normal();
  const fs::path partial = target.string() + ".partial";
  std::error_code ec;
  // The directory is replaced whole at the end: never one that holds anything but a report
  // (`--out .` or `--out ~` must not cost the user their files).
  if (fs::is_directory(target, ec) && !fs::is_empty(target, ec) &&
      !(fs::exists(target / "index.html", ec) && fs::exists(target / "verdict.txt", ec))) {
    throw UsageError("report --out " + out +
                     ": the directory exists and is not a report (no index.html and verdict.txt); "
                     "it would be replaced: choose a new or empty directory");
  }
  fs::remove_all(partial, ec);
  ReportInputs inputs;
  inputs.run_dirs = dirs;
  inputs.out_dir = partial.string();
  inputs.final_dir = target.string();
  inputs.history_path = history;
  inputs.smcbench_path = self;
  inputs.benchmarks_path = benchmarks;
  std::vector<std::string> scenarios;
  try {
    scenarios = prepare_report_data(inputs);
  } catch (const OutputError&) {
    fs::remove_all(partial, ec);
    throw;
  } catch (const std::runtime_error& e) {
    fs::remove_all(partial, ec);
    throw UsageError(std::string("report: ") + e.what());
  }
  const std::string script = (data_dir() / "reports" / "render_report.py").string();
  if (run_process({python, script, partial.string()}, false) != 0) {
    throw std::runtime_error("the report renderer " + script + " failed (partial output in " +
                             partial.string() + ")");
  }
  const fs::path old = target.string() + ".old";
  fs::remove_all(old, ec);
  if (fs::exists(target)) fs::rename(target, old);
  fs::rename(partial, target);
  fs::remove_all(old, ec);
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  std::fprintf(stderr, "report: %zu scenarios -> %s/index.html, %s/report.md (%.1f s)\n",
               scenarios.size(), out.c_str(), out.c_str(), seconds);
  return kExitOk;
}

// `smcbench compare BASELINE CANDIDATE [--policy FILE]`: exit 1 on a robustness regression.
int command_compare(const std::string& baseline, const std::string& candidate,
                    const std::string& policy_path) {
  ComparePolicy policy;
  CompareReport report;
  try {
    if (!policy_path.empty()) policy = load_compare_policy(policy_path);
    report = compare_sweeps(baseline, candidate, policy);
  } catch (const std::runtime_error& e) {
    throw UsageError(std::string("compare: ") + e.what());
  }
  std::cout << report.table();
  std::size_t regressions = 0;
  for (const auto& f : report.findings) regressions += f.regression;
  std::cout << "compare: " << regressions << " regression(s) in " << report.findings.size()
            << " checks (tolerance " << policy.tolerance * 100 << " %, alpha " << policy.alpha
            << ")\n";
  return report.regression() ? 1 : kExitOk;
}

int run_cli(int argc, char** argv, int rank, int ranks) {
  CLI::App app{"smcbench: benchmark and Monte Carlo robustness suite for sliding-mode control "
               "of a 2-link arm"};
  app.require_subcommand(1);
  app.set_version_flag("--version", std::string(SMCBENCH_VERSION) + " (" +
                                        SMCBENCH_GIT_REVISION + ")");

  std::string scenario_path, out;
  std::vector<std::string> sets;
  bool no_figures = false;

  auto* simulate = app.add_subcommand("simulate", "one run of every controller of a scenario");
  simulate->add_option("scenario", scenario_path, "scenario YAML file")->required();
  simulate->add_option("--out", out, "output directory")->required();
  simulate->add_option("--set", sets, "override a scenario field, PATH=VALUE (repeatable)");
  simulate->add_flag("--no-figures", no_figures, "skip the PNG figures");
  long long simulate_run = 0;
  simulate->add_option("--run", simulate_run, "use the random draws of this sweep run (replays)");

  SweepCommand sweep_cmd;
  auto* sweep = app.add_subcommand("sweep", "the Monte Carlo robustness sweep of a scenario");
  sweep->add_option("scenario", sweep_cmd.scenario_path, "scenario YAML file")->required();
  sweep->add_option("--out", sweep_cmd.out, "output directory")->required();
  auto* runs_option = sweep->add_option("--runs", sweep_cmd.runs, "number of runs (overrides sweep.runs)");
  auto* seed_option = sweep->add_option("--seed", sweep_cmd.seed, "seed (overrides sweep.seed)");
  sweep->add_option("--threads", sweep_cmd.threads, "OpenMP threads (results do not depend on it)");
  sweep->add_flag("--progress", sweep_cmd.progress, "progress on stderr even when not a terminal");
  sweep->add_flag("--resume", sweep_cmd.resume, "continue from DIR/checkpoint.json");
  sweep->add_option("--shard", sweep_cmd.shard, "run only shard i of n (i/n); combine with merge");
  sweep->add_option("--set", sweep_cmd.sets, "override a scenario field, PATH=VALUE (repeatable)");
  sweep->add_option("--checkpoint-every", sweep_cmd.checkpoint_every,
                    "seconds between checkpoints of a single process (default 10)");
  sweep->add_option("--max-work", sweep_cmd.max_work,
                    "the most RK4 steps (runs x controllers x steps x substeps) a sweep may ask "
                    "for (default 1e11)");

  std::vector<std::string> merge_dirs;
  auto* merge = app.add_subcommand("merge", "combine the shard directories of a sweep");
  merge->add_option("shards", merge_dirs, "shard output directories")->required();
  merge->add_option("--out", out, "output directory")->required();

  std::vector<std::string> report_dirs;
  std::string history_path;
  auto* report = app.add_subcommand("report", "the nightly robustness report of sweep outputs");
  report->add_option("runs", report_dirs, "sweep output directories (or directories of them)")->required();
  report->add_option("--out", out, "report directory (index.html, report.md)")->required();
  report->add_option("--history", history_path, "SQLite history database to append to and plot");
  std::string benchmarks_path;
  report->add_option("--benchmarks", benchmarks_path,
                     "Google Benchmark JSON (bench/run) to show and record in the history");

  std::string baseline, candidate, policy;
  auto* compare = app.add_subcommand("compare", "robustness regression gate between two sweep outputs");
  compare->add_option("baseline", baseline, "baseline sweep directory (or directory of sweeps)")->required();
  compare->add_option("candidate", candidate, "candidate sweep directory (or directory of sweeps)")->required();
  compare->add_option("--policy", policy, "YAML policy: tolerance, alpha, metrics, tolerances");

  std::vector<double> q{1.0, 1.5}, dq{0.0, 0.0}, tau{0.0, 0.0};
  bool plant = false;
  auto* model = app.add_subcommand("model", "print B, C, G and q̈ of the arm at one state (JSON)");
  model->add_option("scenario", scenario_path, "scenario YAML file (defaults if omitted)");
  model->add_option("--set", sets, "override a scenario field, PATH=VALUE (repeatable)");
  model->add_option("--q", q, "joint positions [rad]")->expected(2);
  model->add_option("--dq", dq, "joint velocities [rad/s]")->expected(2);
  model->add_option("--tau", tau, "joint torques [N·m]")->expected(2);
  model->add_flag("--plant", plant, "use the plant (model + overrides) instead of the model");

  // Every usage error is one line naming the culprit.
  app.failure_message([](const CLI::App*, const CLI::Error& e) {
    return std::string("smcbench: ") + e.what() + " (see --help)\n";
  });
  // A mistyped command is named (CLI11 would only say that a subcommand is required).
  if (argc > 1 && argv[1][0] != '-') {
    std::vector<std::string> commands;
    for (const CLI::App* sub : app.get_subcommands({})) commands.push_back(sub->get_name());
    const std::string given = argv[1];
    if (std::find(commands.begin(), commands.end(), given) == commands.end()) {
      std::string list;
      for (const auto& c : commands) list += (list.empty() ? "" : ", ") + c;
      if (rank == 0) {
        std::fprintf(stderr, "smcbench: unknown command '%s' (expected one of %s)%s\n", given.c_str(),
                     list.c_str(), did_you_mean(given, commands).c_str());
      }
      return kExitBadInput;
    }
  }
  try {
    app.parse(argc, argv);
    sweep_cmd.runs_given = runs_option->count() > 0;
    sweep_cmd.seed_given = seed_option->count() > 0;
  } catch (const CLI::ParseError& e) {
    const int code = rank == 0 ? app.exit(e) : (e.get_exit_code() == 0 ? 0 : 1);
    return code == 0 ? 0 : kExitBadInput;
  }

  try {
    if (*simulate) return command_simulate(scenario_path, sets, out, !no_figures, simulate_run);
    if (*report) {
      // Replay lines name this binary by its absolute path, so they run from anywhere.
      std::error_code ec;
      const fs::path self = fs::read_symlink("/proc/self/exe", ec);
      return command_report(report_dirs, out, history_path, benchmarks_path,
                            ec ? std::string(argv[0]) : self.string());
    }
    if (*sweep) return command_sweep(sweep_cmd, rank, ranks);
    if (*merge) return command_merge(merge_dirs, out);
    if (*compare) return command_compare(baseline, candidate, policy);
    if (*model) return command_model(scenario_path, sets, q, dq, tau, plant);
  } catch (const ScenarioError& e) {
    if (rank == 0) std::fprintf(stderr, "smcbench: %s\n", e.what());
    return kExitBadInput;
  } catch (const UsageError& e) {
    if (rank == 0) std::fprintf(stderr, "smcbench: %s\n", e.what());
    return kExitBadInput;
  } catch (const OutputError& e) {
    std::fprintf(stderr, "smcbench: output failed: %s\n", e.what());
    return kExitOutputFailed;
  } catch (const std::exception& e) {
    if (rank == 0) std::fprintf(stderr, "smcbench: error: %s\n", e.what());
    return kExitBadInput;
  }
  return kExitBadInput;
}

}  // namespace

int main(int argc, char** argv) {
#ifdef SMCBENCH_WITH_MPI
  int provided = 0, rank = 0, ranks = 1;
  MPI_Init_thread(&argc, &argv, MPI_THREAD_FUNNELED, &provided);
  MPI_Comm_rank(MPI_COMM_WORLD, &rank);
  MPI_Comm_size(MPI_COMM_WORLD, &ranks);
  const int code = run_cli(argc, argv, rank, ranks);
  MPI_Finalize();
  return code;
#else
  return run_cli(argc, argv, 0, 1);
#endif
}
