// `smcbench margins` and `smcbench falsify` (SPEC §12): parse, check what only the command line
// can get wrong, call the library (analysis/margins.hpp, analysis/scenario_falsification.hpp),
// write the outputs atomically and draw the figures.
#include <chrono>
#include <cstdio>
#include <filesystem>

#include "commands.hpp"
#include "smcbench/analysis/margins.hpp"
#include "smcbench/analysis/scenario_falsification.hpp"
#include "smcbench/io/atomic_file.hpp"
#include "smcbench/io/errors.hpp"
#include "smcbench/io/number_format.hpp"
#include "smcbench/report/figure_renderer.hpp"
#include "smcbench/sim/trajectory.hpp"

namespace smcbench::cli {
namespace {

namespace fs = std::filesystem;

double seconds_since(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

// "SCENARIO --set 'a=b' …": how a replay line names the scenario and the user's own overrides.
std::string replay_prefix(const std::string& scenario, const std::vector<std::string>& sets) {
  std::string out = scenario;
  for (const auto& s : sets) out += " --set '" + s + "'";
  return out;
}

std::vector<std::string> split_commas(const std::string& text) {
  std::vector<std::string> out;
  std::size_t start = 0;
  while (!text.empty() && start <= text.size()) {
    const std::size_t end = std::min(text.find(',', start), text.size());
    out.push_back(text.substr(start, end - start));
    start = end + 1;
  }
  return out;
}

void check_threads(int threads) {
  if (threads < 1 || threads > 1024) {
    throw InputError("--threads " + std::to_string(threads) + ": expected an integer in [1, 1024]");
  }
}

struct MarginsCommand {
  std::string scenario, out, parameters, controllers;
  std::vector<std::string> sets;
  double tol = 1e-4;
  int threads = 1;
  long long seed = -1;
  bool no_figures = false;
};

int margins(MarginsCommand o) {
  const auto start = std::chrono::steady_clock::now();
  // --seed: the draws of run 0 (SPEC §12), i.e. sweep.seed, as `sweep --seed` sets it.
  if (o.seed >= 0) o.sets.push_back("sweep.seed=" + std::to_string(o.seed));
  const Scenario scenario = load_with_overrides(o.scenario, o.sets);
  check_threads(o.threads);
  check_output_directory(o.out);
  const ParameterSpace space(scenario);
  const std::vector<std::string> names = selected_controllers(scenario, o.controllers);
  MarginOptions options;
  options.parameters = split_commas(o.parameters);
  options.tol = o.tol;
  options.threads = o.threads;
  const std::string python = o.no_figures ? "" : find_plotting_python();
  const auto margins = compute_margins(space, names, options, [&](int done, int total) {
    std::fprintf(stderr, "margins: %d/%d (controller, parameter) pairs, %.1f s\n", done, total,
                 seconds_since(start));
  });
  make_directories(o.out);
  write_file_atomically((fs::path(o.out) / "margins.json").string(),
                        margins_json(scenario, options, margins).dump(2) + "\n");
  if (!o.no_figures) render_figures(python, "plot_margins.py", o.out);
  for (const ControllerMargins& c : margins) {
    for (const CoordinateMargin& m : c.coordinates) {
      const auto show = [](const std::optional<double>& b) {
        return b ? format_number(*b) : std::string("none");
      };
      std::fprintf(stderr,
                   "  %-12s %-16s nominal %g: lower sim %s pred %s lin %s, upper sim %s pred %s "
                   "lin %s\n",
                   c.controller.c_str(), m.column.c_str(), m.nominal,
                   show(m.lower.simulated).c_str(), show(m.lower.predicted).c_str(),
                   show(m.lower.linearised).c_str(), show(m.upper.simulated).c_str(),
                   show(m.upper.predicted).c_str(), show(m.upper.linearised).c_str());
    }
  }
  std::fprintf(stderr, "margins: %s -> %s/margins.json (%.1f s)\n", scenario.name.c_str(),
               o.out.c_str(), seconds_since(start));
  return kExitOk;
}

struct FalsifyCommand {
  std::string scenario, out, controllers;
  std::vector<std::string> sets;
  long long budget = 1500, repeats = 10, seed = -1;
  int threads = 1;
  bool no_figures = false;
};

int falsify(const FalsifyCommand& o) {
  const auto start = std::chrono::steady_clock::now();
  const Scenario scenario = load_with_overrides(o.scenario, o.sets);
  check_threads(o.threads);
  if (o.budget < 1 || o.budget > 10000000) {
    throw InputError("--budget " + std::to_string(o.budget) +
                     ": expected an integer in [1, 10000000]");
  }
  if (o.repeats < 1 || o.repeats > 100000) {
    throw InputError("--repeats " + std::to_string(o.repeats) +
                     ": expected an integer in [1, 100000]");
  }
  check_output_directory(o.out);
  if (scenario.requirements.empty()) {
    throw InputError(
        "requirements: [] leaves nothing to falsify (with no requirement the "
        "robustness is null): declare at least one");
  }
  const ParameterSpace space(scenario);
  const std::vector<std::string> names = selected_controllers(scenario, o.controllers);
  FalsifyOptions options;
  options.budget = o.budget;
  options.repeats = static_cast<int>(o.repeats);
  // The search's seed (default: the scenario's sweep.seed); the simulations keep run 0's draws.
  options.seed = o.seed >= 0 ? static_cast<std::uint64_t>(o.seed) : scenario.sweep.seed;
  options.threads = o.threads;
  const std::string python = o.no_figures ? "" : find_plotting_python();
  const auto results = falsify_scenario(space, scenario, names, options, [&](int done, int total) {
    std::fprintf(stderr, "falsify: %d/%d searches, %.1f s\n", done, total, seconds_since(start));
  });
  make_directories(o.out);
  // The worst point of each controller (the lowest ρ over the optimiser's and random search's
  // repeats), re-simulated for its figures.
  for (const ControllerFalsification& c : results) {
    const FalsifyRepeat* worst = nullptr;
    for (const FalsifyResult* r : {&c.optimiser, &c.random}) {
      for (const FalsifyRepeat& rep : r->repeats) {
        if (worst == nullptr || rep.robustness < worst->robustness) worst = &rep;
      }
    }
    Trajectory trajectory;
    PointEvaluator(space, c.controller).evaluate(worst->x, trajectory);
    make_directories((fs::path(o.out) / "worst").string());
    write_file_atomically((fs::path(o.out) / "worst" / (c.controller + ".csv")).string(),
                          trajectory_to_csv(trajectory));
  }
  write_file_atomically(
      (fs::path(o.out) / "falsify.json").string(),
      falsify_json(scenario, space, options, results, replay_prefix(o.scenario, o.sets)).dump(2) +
          "\n");
  if (!o.no_figures) render_figures(python, "plot_falsify.py", o.out);
  for (const ControllerFalsification& c : results) {
    std::fprintf(stderr, "  %-12s %s %d/%d (median %g simulations), random %d/%d (median %g)\n",
                 c.controller.c_str(), c.optimiser.method.c_str(), c.optimiser.falsified,
                 options.repeats, c.optimiser.median_simulations, c.random.falsified,
                 options.repeats, c.random.median_simulations);
  }
  std::fprintf(stderr, "falsify: %s -> %s/falsify.json (%.1f s)\n", scenario.name.c_str(),
               o.out.c_str(), seconds_since(start));
  return kExitOk;
}

}  // namespace

CommandRunner add_margins_command(CLI::App& app) {
  auto o = std::make_shared<MarginsCommand>();
  auto* c = app.add_subcommand(
      "margins",
      "stability boundaries along each swept parameter: simulated, predicted and linearised");
  c->add_option("scenario", o->scenario, "scenario YAML file")->required();
  c->add_option("--out", o->out, "output directory")->required();
  c->add_option("--parameters", o->parameters,
                "comma-separated coordinates (runs.csv columns; default: every one)");
  c->add_option("--tol", o->tol, "bisection tolerance, a fraction of the range (default 1e-4)");
  c->add_option("--controllers", o->controllers, "comma-separated controllers (default: all)");
  c->add_option("--set", o->sets, "override a scenario field, PATH=VALUE (repeatable)");
  c->add_option("--threads", o->threads, "OpenMP threads (results do not depend on it)");
  c->add_option("--seed", o->seed, "seed of the random draws of run 0 (sets sweep.seed)");
  c->add_flag("--no-figures", o->no_figures, "skip the figure");
  return [o] { return margins(*o); };
}

CommandRunner add_falsify_command(CLI::App& app) {
  auto o = std::make_shared<FalsifyCommand>();
  auto* c = app.add_subcommand(
      "falsify", "search the parameter box for a requirement violation (ARCH-COMP protocol)");
  c->add_option("scenario", o->scenario, "scenario YAML file")->required();
  c->add_option("--out", o->out, "output directory")->required();
  c->add_option("--budget", o->budget, "simulations per repeat (default 1500)");
  c->add_option("--repeats", o->repeats, "independent repeats (default 10)");
  c->add_option("--seed", o->seed, "seed of the searches (default: sweep.seed)");
  c->add_option("--controllers", o->controllers, "comma-separated controllers (default: all)");
  c->add_option("--set", o->sets, "override a scenario field, PATH=VALUE (repeatable)");
  c->add_option("--threads", o->threads, "OpenMP threads (results do not depend on it)");
  c->add_flag("--no-figures", o->no_figures, "skip the figures");
  return [o] { return falsify(*o); };
}

}  // namespace smcbench::cli
