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
  /// In scenario order; with DesignFailures::kRecord, null for a controller that failed.
  std::vector<std::unique_ptr<Controller>> prototypes;
};

/// What a failed controller design does: throw (a scenario as given), or leave that prototype
/// null (a sampled sweep run, which records the controller as failed).
enum class DesignFailures { kThrow, kRecord };

/// Builds the error model from the scenario's nominal model, reference and Te, then every
/// controller. @throws std::runtime_error when a design fails (e.g. no stabilising DARE solution).
ControllerSet design_controllers(const Scenario& scenario,
                                 DesignFailures failures = DesignFailures::kThrow);

}  // namespace smcbench
