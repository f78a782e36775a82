// The controllers of a scenario, designed once: the shared error model (SPEC §3) and one
// prototype per controller entry, whose schedules every run clones share read-only.
#pragma once

#include <memory>
#include <vector>

#include "smcbench/control/controller.hpp"
#include "smcbench/scenario/scenario.hpp"

namespace smcbench {

struct ControllerSet {
  std::shared_ptr<const ErrorModel> error_model;
  std::vector<std::unique_ptr<Controller>> prototypes;  ///< in scenario order
};

/// Builds the error model from the scenario's nominal model, reference and Te, then every
/// controller. @throws std::runtime_error when a design fails (e.g. no stabilising DARE solution).
ControllerSet design_controllers(const Scenario& scenario);

}  // namespace smcbench
