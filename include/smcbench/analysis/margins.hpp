// Stability margins along one parameter at a time (SPEC §12 `smcbench margins`).
//
// For a controller and a coordinate p of the parameter space (the others at their nominal
// values), the boundary nearest the nominal value, below and above, where the run stops being
// `ok`, three ways:
//  - simulated: the status of the full nonlinear run (PointEvaluator: the draws of run 0, as
//    `simulate`) — failed, diverged or violated is "not ok";
//  - predicted: the spectral radius of the closed loop linearised at its final equilibrium
//    (linearise_final_equilibrium) — ≥ 1, no equilibrium, or a failed design is "not ok";
//  - linearised (an extension of SPEC §12): the status of the run that the loop linearised along
//    the nominal run predicts (linearised_run.hpp), judged as a run is (PointEvaluator::judge) —
//    its transient as well as its end. Searched only where the nominal loop has a final
//    equilibrium (a law with a term discontinuous at σ = 0 has no derivative there either), and
//    not along a coordinate that moves the time grid (simulation.horizon, sample_time): null.
// All three are found alike (find_boundary): a coarse scan of `scan` equally spaced points from the
// nominal value to the end of the range brackets the first change, then bisection narrows the
// bracket to tol × (range width); the boundary is the bracket's midpoint. A boundary narrower
// than the scan's spacing (an island of failure between two scan points) can be missed.
//
// The linearisation (SPEC §12: "plant, controller and every controller state"). The loop's
// state at t_k is z = [y (the arm's q, q̇); τc(k−1); τ_a(t_k); the controller's dynamic state
// (Controller::visit_state: the delayed estimate's D Gd x(k−1) and u(k−1), OSMC's h(k) …)], and
// the one-period map z(k+1) = F(z(k)) (period_map.hpp) is ClosedLoop::period — the simulation's own
// code — with the disturbances and the sensor noise removed and the reference *held at its last
// sample*: every period uses step N's schedule (qd(N), q̇d(N), τd(N), Gd(N), Hd(N), E(N), …). For
// the reference of inertia_sweep (seed_exponential, T = 10 s) qd(N) is within 6e-5 rad of its limit
// [1.25, 1.25]. The final equilibrium z* = F(z*) is found by Newton's method from the arm at rest
// on qd(N); the Jacobian ∂F/∂z by central differences (step 1e-6 · max(1, |z_i|)); its
// eigenvalues by Eigen's EigenSolver. A new controller type gets its margin by visiting its state.
// A law with a term discontinuous at σ = 0 (STA, the reaching law, sign switching with K ≠ 0)
// has no fixed point that Newton's method can reach: not converged, spectral radius NaN, and
// the predicted boundaries are null.
#pragma once

#include <functional>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <nlohmann/json.hpp>

#include "smcbench/analysis/parameter_space.hpp"
#include "smcbench/control/controller.hpp"
#include "smcbench/scenario/scenario.hpp"

namespace smcbench {

/// The closed loop of one controller linearised at its final equilibrium.
struct Linearisation {
  bool converged = false;  ///< Newton found z* with ‖F(z*) − z*‖∞ ≤ 1e-9 (1 + ‖z*‖∞)
  double spectral_radius = 0.0;     ///< max |eig(∂F/∂z)| at z* (NaN when not converged)
  Eigen::VectorXd equilibrium;      ///< z*
  Eigen::MatrixXd jacobian;         ///< ∂F/∂z at z*
  std::vector<std::string> states;  ///< the names of z's entries ("q1", …, "u_prev.0", …)
  int periods = 0;                  ///< evaluations of F (one control period each)
};

/// Linearises `scenario`'s loop (its plant, actuator, reference, initial state; disturbances and
/// sensor noise dropped) under a fresh clone of `prototype`. The controller's constants (OSMC's
/// D x(0)) are those of the scenario's first step.
Linearisation linearise_final_equilibrium(const Scenario& scenario, const Controller& prototype);

/// The boundary of `bad` nearest `nominal` in the direction of `end` (≠ nominal): nullopt when
/// no scan point up to `end` is bad; else the midpoint of a bracket [good, bad] at most `width`
/// wide. `bad(nominal)` is not evaluated. Evaluations: `scan` + about log2(spacing / width).
/// `evaluations` (optional) is increased by the number of calls of `bad`.
std::optional<double> find_boundary(const std::function<bool(double)>& bad, double nominal,
                                    double end, int scan, double width, int* evaluations = nullptr);

struct MarginOptions {
  std::vector<std::string> parameters;  ///< columns to analyse; empty: every coordinate
  double tol = 1e-4;                    ///< the bracket, as a fraction of the range width
  int scan = 48;                        ///< scan points per side
  int threads = 1;                      ///< OpenMP threads over the searches (same result)
};

struct MarginBoundary {
  std::optional<double> simulated, predicted, linearised;
};

struct CoordinateMargin {
  std::string column;
  double nominal = 0.0, lower_end = 0.0, upper_end = 0.0;  ///< the value and its range
  MarginBoundary lower, upper;
  RunStatus nominal_status = RunStatus::kOk;
  double nominal_robustness = 0.0;
  double nominal_spectral_radius = 0.0;
  int simulations = 0;  ///< full simulations spent on the simulated boundaries
  RunStatus nominal_linearised_status = RunStatus::kOk;  ///< the linearised run's, at nominal
  int linearisations = 0;   ///< linearisations spent on the predicted ones
  int linearised_runs = 0;  ///< linearised runs spent on the linearised ones
};

struct ControllerMargins {
  std::string controller;
  std::vector<CoordinateMargin> coordinates;
};

/// Every selected controller along every selected coordinate of `space` (SPEC §12).
/// `progress(done, total)` (optional) is called after each (controller, coordinate).
/// @throws InputError for an unknown column in options.parameters, tol outside (0, 0.1] or
///         scan < 2.
std::vector<ControllerMargins> compute_margins(const ParameterSpace& space,
                                               const std::vector<std::string>& controllers,
                                               const MarginOptions& options,
                                               const std::function<void(int, int)>& progress = {});

/// margins.json (SPEC §12): {"format", "scenario", "tol", "controllers": {name: {column:
/// {"nominal", "range", "lower": {"simulated", "predicted", "linearised"}, "upper": {…}, …}}}}.
nlohmann::ordered_json margins_json(const Scenario& scenario, const MarginOptions& options,
                                    const std::vector<ControllerMargins>& margins);

}  // namespace smcbench
