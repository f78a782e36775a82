// Controller factories by type name. Adding a control law: a class deriving from Controller in
// its own file pair, its type and defaults in scenario/scenario_schema.cpp, and one line in
// src/control/controller_registry.cpp.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "smcbench/control/controller.hpp"

namespace smcbench {

/// Builds the controller of `config` (its schedule computed now, from the shared error model).
/// @throws std::invalid_argument for an unknown type; std::runtime_error when its design fails
///         (for example a DARE without a stabilising solution).
std::unique_ptr<Controller> make_controller(const ControllerConfig& config,
                                            std::shared_ptr<const ErrorModel> error_model);

/// The registered type names.
std::vector<std::string> registered_controller_types();

}  // namespace smcbench
