// The run of a perturbed scenario as the closed loop linearised along the nominal run predicts
// it (SPEC §12 margins, the `linearised` boundary): the linear time-varying model of the loop
// about its nominal trajectory, the first-order model of how a change of the plant, the
// disturbances, the initial state or the design moves the run (as in the finite-horizon LTV
// analyses of trajectory tracking, e.g. Seiler, Moore, Meissen, Arcak & Packard, "Finite horizon
// robustness analysis of LTV systems using integral quadratic constraints", Automatica 100,
// 2019). Where the final-equilibrium linearisation (margins.hpp) sees only the loop at rest on
// the reference's end, this one sees the transient: the gains and the configuration of every
// step along the reference.
//
// r(k) is the nominal scenario's run as the one-period map's states z (period_map.hpp, the
// controller's constants included) and C(k) the controller's state before its step k. With F_k
// the perturbed scenario's map of step k (its plant, disturbances and controller) held on C(k):
//   e(0)   = z_p(0) − r(0)                      (the initial states' difference)
//   e(k+1) = J_k e(k) + (F_k(r(k)) − r(k+1)),   J_k = ∂F_k/∂z at r(k) (central differences)
// — the expansion of the perturbed run z_p(k + 1) = F_k(z_p(k)) to first order in the deviation
// e = z_p − r, exact in the change itself (F_k and J_k are the perturbed loop's). On a loop that
// is linear in its state the prediction is the run (tested); on the arm its error is second
// order in the deviation (tested). The prediction r + e is recorded as run() records a run
// (σ excepted: NaN, it is no state of the map), so that it is judged like one: diverged when
// |q| or |q̇| leaves the divergence limit or a value is not finite, else its metrics and
// requirements say ok or violated. Neither run has sensor noise (ClosedLoop::period has none).
// At the nominal scenario the deviation stays zero and the prediction is the nominal run, which
// is run()'s bit for bit without an actuator lag (with one, within 1e-14: period() starts the
// lag's response at t_k + Te where run() has t_{k+1}; loop_state_test). A change that moves
// the time grid (simulation.horizon, sample_time) cannot be expanded step by step: refused.
// Why the perturbed loop's Jacobians and not the nominal run's (cached, ~2·dim z times
// cheaper per prediction, and also first order): with them the prediction is exact on a loop
// linear in its state, and it sees how the change itself alters the transient's gain — the
// inertia that makes OSMC's transient amplify is a change of J_k, not of the defect.
// Cost: per step one Jacobian, 2·dim z + 1 periods, dim z = 8 + the controller's entries.
#pragma once

#include <vector>

#include <Eigen/Core>

#include "smcbench/control/controller.hpp"
#include "smcbench/control/controller_state.hpp"
#include "smcbench/scenario/scenario.hpp"
#include "smcbench/sim/trajectory.hpp"

namespace smcbench {

class LinearisedRun {
 public:
  /// The expansion: `nominal`'s run under a clone of `prototype` (the draws of run 0 of its
  /// seed, without sensor noise).
  LinearisedRun(const Scenario& nominal, const Controller& prototype);

  /// The nominal run reached the end (else there is nothing to linearise along).
  bool defined() const { return defined_; }
  /// The nominal run, as recorded (what predict() returns for the nominal scenario).
  const Trajectory& nominal() const { return nominal_; }
  /// `perturbed` has the nominal run's time grid (its steps and sample time), the one thing a
  /// change may not move: the expansion is step by step.
  bool shares_time_grid(const Scenario& perturbed) const;

  /// The predicted run of `perturbed` under `prototype` (a controller of the nominal one's type,
  /// designed for `perturbed`) into `trajectory` (its storage reused). Thread-safe.
  /// @return the periods evaluated. @throws std::logic_error when !defined(), when
  /// !shares_time_grid(perturbed) or when the controller's state differs in layout from the
  /// nominal one's.
  int predict(const Scenario& perturbed, const Controller& prototype, Trajectory& trajectory) const;

 private:
  bool defined_ = false;
  double sample_time_ = 0.0;
  Trajectory nominal_;
  std::vector<Eigen::VectorXd> r_;       // z at t_0 … t_{N+1}
  std::vector<ControllerState> before_;  // the controller's state before step 0 … N
  std::vector<double> hints_;            // the adaptive integrator's first step at step 0 … N
};

}  // namespace smcbench
