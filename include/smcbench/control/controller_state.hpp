// A controller's run state as a flat vector (SPEC §12 margins): saved after any step, restored
// into a controller of the same design, and perturbed entry by entry to linearise the closed
// loop. Built on Controller::visit_state, so every law that visits its members gets it.
#pragma once

#include <string>
#include <vector>

#include "smcbench/control/controller.hpp"

namespace smcbench {

/// The run state of one controller, in visit_state's order. A flag is stored as 0 or 1.
struct ControllerState {
  std::vector<double> values;
  std::vector<std::string> names;  ///< "u_prev.0", "h.1", "limited", …
  std::vector<bool> dynamic;       ///< StateRole::kDynamic (perturbed by the linearisation)
  std::vector<bool> constant;      ///< StateRole::kConstant (perturbed along a run only)
};

/// The controller's current run state.
ControllerState save_controller_state(Controller& controller);

/// Sets the controller's run state to `values` (a save of a controller of the same type).
/// @throws std::invalid_argument when the size differs from the controller's state.
void restore_controller_state(Controller& controller, const std::vector<double>& values);

}  // namespace smcbench
