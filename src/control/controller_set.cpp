#include "smcbench/control/controller_set.hpp"

#include <stdexcept>

#include "smcbench/control/controller_registry.hpp"

namespace smcbench {

ControllerSet design_controllers(const Scenario& scenario, DesignFailures failures) {
  ControllerSet set;
  const TwoLinkArm nominal(scenario.model);
  const ReferenceTrajectory reference(scenario.reference);
  set.error_model = std::make_shared<const ErrorModel>(build_error_model(
      nominal, reference, scenario.simulation.sample_time, scenario.steps()));
  for (const ControllerConfig& config : scenario.controllers) {
    try {
      set.prototypes.push_back(make_controller(config, set.error_model));
      set.design_errors.emplace_back();
    } catch (const std::exception& e) {
      const std::string reason = "controller '" + config.name + "': " + e.what();
      if (failures == DesignFailures::kThrow) throw std::runtime_error(reason);
      set.prototypes.push_back(nullptr);
      set.design_errors.push_back(reason);
    }
  }
  return set;
}

}  // namespace smcbench
