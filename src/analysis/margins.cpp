#include "smcbench/analysis/margins.hpp"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <exception>
#include <limits>
#include <memory>

#include <Eigen/Eigenvalues>
#include <Eigen/QR>

#include "smcbench/analysis/linearised_run.hpp"
#include "smcbench/analysis/period_map.hpp"
#include "smcbench/control/controller_set.hpp"
#include "smcbench/control/controller_state.hpp"
#include "smcbench/io/errors.hpp"
#include "smcbench/io/number_format.hpp"
#include "smcbench/io/text.hpp"
#include "smcbench/scenario/scenario_json.hpp"
#include "smcbench/sim/closed_loop.hpp"

namespace smcbench {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// A point whose time grid differs from the nominal run's: the run cannot be linearised along it.
struct NotLinearisable {};

Scenario without_disturbances(Scenario s) {
  s.disturbances.clear();
  s.sensor_noise = SensorNoiseConfig{};
  return s;
}

double spectral_radius(const Eigen::MatrixXd& J) {
  if (!J.allFinite()) return kNaN;
  const Eigen::EigenSolver<Eigen::MatrixXd> es(J, false);
  if (es.info() != Eigen::Success) return kNaN;
  return es.eigenvalues().cwiseAbs().maxCoeff();
}

}  // namespace

Linearisation linearise_final_equilibrium(const Scenario& scenario, const Controller& prototype) {
  // The map of step N (the reference held at its last sample) from the controller's state
  // after step 0 from the scenario's initial state, which sets its constants (D x(0)).
  PeriodMap F(without_disturbances(scenario), prototype, PerturbedEntries::kDynamic);
  {
    const auto c = prototype.clone();
    c->reset();
    PeriodState s;
    s.y << scenario.initial.q[0], scenario.initial.q[1], scenario.initial.dq[0],
        scenario.initial.dq[1];
    F.loop().period(*c, 0, s, true);
    F.hold(scenario.steps(), save_controller_state(*c));
  }
  Linearisation L;
  L.states = F.names();
  // The guess: the arm at rest on qd(N), the actuator at τd(N), the controller's state zero.
  const ErrorModelStep& last =
      F.controller().error_model().steps[static_cast<std::size_t>(scenario.steps())];
  Eigen::VectorXd z = Eigen::VectorXd::Zero(F.size());
  z.head<2>() = last.qd;
  z.segment<2>(4) = last.tau_d;
  z.segment<2>(6) = last.tau_d;
  const Eigen::MatrixXd I = Eigen::MatrixXd::Identity(F.size(), F.size());
  // Newton's method on F(z) − z = 0 (margins.hpp).
  for (int iteration = 0; iteration < 30; ++iteration) {
    const Eigen::VectorXd r = F(z, true) - z;
    if (!r.allFinite()) break;
    if (r.lpNorm<Eigen::Infinity>() <= 1e-9 * (1.0 + z.lpNorm<Eigen::Infinity>())) {
      L.converged = true;
      break;
    }
    const Eigen::MatrixXd J = F.jacobian(z);
    if (!J.allFinite()) break;
    z -= (J - I).colPivHouseholderQr().solve(r);
  }
  L.equilibrium = z;
  if (L.converged) {
    L.jacobian = F.jacobian(z);
    L.spectral_radius = spectral_radius(L.jacobian);
  } else {
    L.spectral_radius = kNaN;
  }
  L.periods = F.evaluations();
  return L;
}

std::optional<double> find_boundary(const std::function<bool(double)>& bad, double nominal,
                                    double end, int scan, double width, int* evaluations) {
  int n = 0;
  double good = nominal;
  std::optional<double> first_bad;
  for (int i = 1; i <= scan; ++i) {
    const double v = i == scan ? end : nominal + (end - nominal) * i / scan;
    ++n;
    if (bad(v)) {
      first_bad = v;
      break;
    }
    good = v;
  }
  if (first_bad) {
    double b = *first_bad;
    while (std::fabs(b - good) > width) {
      const double mid = 0.5 * (good + b);
      ++n;
      (bad(mid) ? b : good) = mid;
    }
    first_bad = 0.5 * (good + b);
  }
  if (evaluations != nullptr) *evaluations += n;
  return first_bad;
}

std::vector<ControllerMargins> compute_margins(const ParameterSpace& space,
                                               const std::vector<std::string>& controllers,
                                               const MarginOptions& options,
                                               const std::function<void(int, int)>& progress) {
  if (!(options.tol > 0.0 && options.tol <= 0.1)) {
    throw InputError("--tol " + format_number(options.tol) + ": expected a number in (0, 0.1]");
  }
  if (options.scan < 2) throw InputError("margins: scan must be >= 2");
  std::vector<int> coordinates;
  if (options.parameters.empty()) {
    for (int k = 0; k < space.dimensions(); ++k) coordinates.push_back(k);
  } else {
    for (const auto& p : options.parameters) {
      const auto& cols = space.columns();
      const auto it = std::find(cols.begin(), cols.end(), p);
      if (it == cols.end()) {
        throw InputError("--parameters: '" + p + "' is not a swept coordinate (the scenario's " +
                         "sweep.parameters give " + join(cols) + ")" + did_you_mean(p, cols));
      }
      coordinates.push_back(static_cast<int>(it - cols.begin()));
    }
  }
  const Scenario nominal_scenario = space.apply(space.nominal());
  std::vector<std::unique_ptr<PointEvaluator>> evaluators;
  std::vector<std::size_t> index;  // each controller's index in the scenario
  for (const auto& name : controllers) {
    evaluators.push_back(std::make_unique<PointEvaluator>(space, name));
    for (std::size_t c = 0; c < nominal_scenario.controllers.size(); ++c) {
      if (nominal_scenario.controllers[c].name == name) index.push_back(c);
    }
  }
  std::shared_ptr<const ControllerSet> nominal_set;
  if (!space.changes_design()) {
    nominal_set = std::make_shared<const ControllerSet>(
        design_controllers(nominal_scenario, DesignFailures::kRecord));
  }
  const auto point = [&](int k, double v) {
    std::vector<double> x = space.nominal();
    x[static_cast<std::size_t>(k)] = v;
    return x;
  };
  // Controller c designed for s (the nominal design when no coordinate changes it), with the set
  // that owns it; null when it cannot be designed.
  const auto designed = [&](std::size_t c, const Scenario& s) {
    std::shared_ptr<const ControllerSet> set = nominal_set;
    if (set == nullptr) {
      set = std::make_shared<const ControllerSet>(design_controllers(s, DesignFailures::kRecord));
    }
    const Controller* prototype = set->prototypes[index[c]].get();
    return std::make_pair(std::move(set), prototype);
  };
  // The predicted verdict at x: not designable, no equilibrium, or spectral radius ≥ 1 is bad.
  const auto radius = [&](std::size_t c, const std::vector<double>& x) {
    const Scenario s = space.apply(x);
    const auto [set, prototype] = designed(c, s);
    if (prototype == nullptr) return kNaN;
    return linearise_final_equilibrium(s, *prototype).spectral_radius;
  };

  // The linearised verdict at x: the run predicted along each controller's nominal run, judged.
  std::vector<std::unique_ptr<const LinearisedRun>> along(controllers.size());
  const auto linearised_status = [&](std::size_t c, const std::vector<double>& x) {
    const Scenario s = space.apply(x);
    const auto [set, prototype] = designed(c, s);
    if (prototype == nullptr) return RunStatus::kFailed;
    if (!along[c]->shares_time_grid(s)) throw NotLinearisable{};
    Trajectory predicted;
    along[c]->predict(s, *prototype, predicted);
    return evaluators[c]->judge(s, *prototype, predicted).status;
  };
  for (std::size_t c = 0; c < controllers.size(); ++c) {
    const auto [set, prototype] = designed(c, nominal_scenario);
    if (prototype != nullptr)
      along[c] = std::make_unique<const LinearisedRun>(nominal_scenario, *prototype);
  }

  // Tasks: per (controller, coordinate) its nominal point, then six boundary searches.
  struct Task {
    std::size_t controller, slot;
    int kind;  // 0 nominal; lower, upper: 1, 2 simulated, 3, 4 predicted, 5, 6 linearised
  };
  std::vector<ControllerMargins> out(controllers.size());
  std::vector<Task> tasks;
  for (std::size_t c = 0; c < controllers.size(); ++c) {
    out[c].controller = controllers[c];
    for (int k : coordinates) {
      CoordinateMargin m;
      const auto kk = static_cast<std::size_t>(k);
      m.column = space.columns()[kk];
      m.nominal = space.nominal()[kk];
      m.lower_end = space.range().lower[kk];
      m.upper_end = space.range().upper[kk];
      out[c].coordinates.push_back(m);
      tasks.push_back({c, out[c].coordinates.size() - 1, 0});
    }
  }
  const auto run_tasks = [&](const std::vector<Task>& list) {
    std::vector<std::exception_ptr> errors(list.size());
#pragma omp parallel for num_threads(options.threads) schedule(dynamic, 1)
    for (std::size_t t = 0; t < list.size(); ++t) {
      try {
        const Task& task = list[t];
        CoordinateMargin& m = out[task.controller].coordinates[task.slot];
        const int k = coordinates[task.slot];
        const double width = options.tol * (m.upper_end - m.lower_end);
        const PointEvaluator& e = *evaluators[task.controller];
        int sims = 0, lins = 0, runs = 0;
        switch (task.kind) {
          case 0: {
            const PointOutcome o = e.evaluate(point(k, m.nominal));
            m.nominal_status = o.status;
            m.nominal_robustness = o.robustness;
            m.nominal_spectral_radius = radius(task.controller, point(k, m.nominal));
            if (along[task.controller] && along[task.controller]->defined()) {
              m.nominal_linearised_status = linearised_status(task.controller, point(k, m.nominal));
              runs = 1;
            } else {
              m.nominal_linearised_status = RunStatus::kDiverged;
            }
            sims = lins = 1;
            break;
          }
          case 1:
          case 2: {
            if (m.nominal_status != RunStatus::kOk) break;
            const auto bad = [&](double v) {
              return e.evaluate(point(k, v)).status != RunStatus::kOk;
            };
            const double end = task.kind == 1 ? m.lower_end : m.upper_end;
            if (end == m.nominal) break;
            (task.kind == 1 ? m.lower : m.upper).simulated =
                find_boundary(bad, m.nominal, end, options.scan, width, &sims);
            break;
          }
          case 5:
          case 6: {
            // A smooth law (a final equilibrium, stable or not) whose linearised run is ok.
            if (!std::isfinite(m.nominal_spectral_radius) ||
                m.nominal_linearised_status != RunStatus::kOk)
              break;
            const auto bad = [&](double v) {
              return linearised_status(task.controller, point(k, v)) != RunStatus::kOk;
            };
            const double end = task.kind == 5 ? m.lower_end : m.upper_end;
            if (end == m.nominal) break;
            try {
              (task.kind == 5 ? m.lower : m.upper).linearised =
                  find_boundary(bad, m.nominal, end, options.scan, width, &runs);
            } catch (const NotLinearisable&) {
              // The coordinate moves the time grid: no linearised boundary (null).
            }
            break;
          }
          default: {
            if (!(m.nominal_spectral_radius < 1.0)) break;
            const auto bad = [&](double v) {
              return !(radius(task.controller, point(k, v)) < 1.0);
            };
            const double end = task.kind == 3 ? m.lower_end : m.upper_end;
            if (end == m.nominal) break;
            (task.kind == 3 ? m.lower : m.upper).predicted =
                find_boundary(bad, m.nominal, end, options.scan, width, &lins);
            break;
          }
        }
#pragma omp atomic
        m.simulations += sims;
#pragma omp atomic
        m.linearisations += lins;
#pragma omp atomic
        m.linearised_runs += runs;
      } catch (...) {
        errors[t] = std::current_exception();
      }
    }
    for (const auto& err : errors) {
      if (err) std::rethrow_exception(err);
    }
  };
  run_tasks(tasks);  // the nominal points first: the searches start from their verdicts
  std::vector<Task> searches;
  for (const Task& t : tasks) {
    for (int kind = 1; kind <= 6; ++kind) searches.push_back({t.controller, t.slot, kind});
  }
  // In (controller, coordinate) order, so that progress can be reported per pair.
  const int total = static_cast<int>(tasks.size());
  for (int done = 0; done < total; ++done) {
    const auto first = searches.begin() + 6 * static_cast<std::ptrdiff_t>(done);
    run_tasks(std::vector<Task>(first, first + 6));
    if (progress) progress(done + 1, total);
  }
  return out;
}

nlohmann::ordered_json margins_json(const Scenario& scenario, const MarginOptions& options,
                                    const std::vector<ControllerMargins>& margins) {
  const auto value = [](const std::optional<double>& b) {
    return b ? nlohmann::ordered_json(*b) : nlohmann::ordered_json(nullptr);
  };
  const auto boundary = [&](const MarginBoundary& b) {
    return nlohmann::ordered_json{{"simulated", value(b.simulated)},
                                  {"predicted", value(b.predicted)},
                                  {"linearised", value(b.linearised)}};
  };
  const auto number = [](double v) {
    return std::isfinite(v) ? nlohmann::ordered_json(v) : nlohmann::ordered_json(nullptr);
  };
  nlohmann::ordered_json j;
  j["format"] = "smcbench-margins-1";
  j["scenario"] = scenario_to_json(scenario);
  j["tol"] = options.tol;
  j["controllers"] = nlohmann::ordered_json::object();
  for (const ControllerMargins& c : margins) {
    nlohmann::ordered_json cj = nlohmann::ordered_json::object();
    for (const CoordinateMargin& m : c.coordinates) {
      cj[m.column] = {{"nominal", m.nominal},
                      {"range", {m.lower_end, m.upper_end}},
                      {"lower", boundary(m.lower)},
                      {"upper", boundary(m.upper)},
                      {"nominal_status", run_status_name(m.nominal_status)},
                      {"nominal_robustness", number(m.nominal_robustness)},
                      {"nominal_spectral_radius", number(m.nominal_spectral_radius)},
                      {"nominal_linearised_status", run_status_name(m.nominal_linearised_status)},
                      {"simulations", m.simulations},
                      {"linearisations", m.linearisations},
                      {"linearised_runs", m.linearised_runs}};
    }
    j["controllers"][c.controller] = cj;
  }
  return j;
}

}  // namespace smcbench
