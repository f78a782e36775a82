// The closed loop's one-period map (SPEC §12 margins), the object both linearisations
// differentiate: the final equilibrium's (margins.hpp) and the one along a run
// (linearised_run.hpp).
//
// The loop's state at t_k is z = [y (the arm's q, q̇); τc(k−1); τ_a(t_k); the controller's
// perturbed entries (Controller::visit_state: the delayed estimate's D Gd x(k−1) and u(k−1),
// OSMC's h(k) …)], and z(k+1) = F_k(z(k)) is ClosedLoop::period at step k — the simulation's own
// code, so a new controller type gets its linearisation by visiting its state. Which controller
// entries are in z: the dynamic ones (kDynamic) for an equilibrium; along a run the constants
// (kConstant, set at k = 0 from x(0), e.g. OSMC's D x(0)) too, so that a change of the initial
// state reaches them. Every other entry (discrete flags, transient values) is taken from the
// held base state. period() has no sensor noise; the disturbances are the scenario's.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "smcbench/control/controller.hpp"
#include "smcbench/control/controller_state.hpp"
#include "smcbench/scenario/scenario.hpp"
#include "smcbench/sim/closed_loop.hpp"

namespace smcbench {

enum class PerturbedEntries { kDynamic, kDynamicAndConstant };

class PeriodMap {
 public:
  /// The map of `scenario`'s loop (the draws of run 0 of its seed) under a fresh clone of
  /// `prototype`, held at step 0 on the clone's reset state until hold() is called.
  PeriodMap(const Scenario& scenario, const Controller& prototype, PerturbedEntries entries);

  /// From now on F is step k's map, the controller's entries outside z taken from `base` (a
  /// save of a controller of the same type), the adaptive integrator's first step `step_hint`
  /// (PeriodState::step_hint; 0: one period).
  void hold(int k, const ControllerState& base, double step_hint = 0.0);

  int size() const { return kLoopStates + static_cast<int>(entries_.size()); }
  int evaluations() const { return evaluations_; }
  const Controller& controller() const { return *controller_; }
  const ClosedLoop& loop() const { return loop_; }
  const ControllerState& base() const { return base_; }

  /// The names of z's entries ("q1", …, "tau_a2", then the controller's, "u_prev.0", …).
  std::vector<std::string> names() const;
  /// z from the loop's and the controller's state.
  Eigen::VectorXd pack(const PeriodState& loop_state, const ControllerState& controller) const;
  /// The loop's part of z.
  static PeriodState loop_state(const Eigen::VectorXd& z);

  /// F(z); NaN when the controller's output is not finite. Step 0 is run()'s first step (no rate
  /// limit, the lag starts at the command). `adopt`: keep the entries outside z that F leaves
  /// (the limiter's flag at an equilibrium) in the base for later evaluations.
  Eigen::VectorXd operator()(const Eigen::VectorXd& z, bool adopt = false);
  /// ∂F/∂z by central differences, step 1e-6 · max(1, |z_i|).
  Eigen::MatrixXd jacobian(const Eigen::VectorXd& z);

  static constexpr int kLoopStates = 8;  // y (4), τc(k−1) (2), τ_a(t_k) (2)

 private:
  ClosedLoop loop_;
  std::unique_ptr<Controller> controller_;
  int step_ = 0;
  double step_hint_ = 0.0;
  ControllerState base_;
  std::vector<std::size_t> entries_;  // the controller's entries in z (by role: fixed per type)
  int evaluations_ = 0;
};

}  // namespace smcbench
