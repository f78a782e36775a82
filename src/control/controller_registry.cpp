#include "smcbench/control/controller_registry.hpp"

#include <functional>
#include <stdexcept>
#include <utility>

#include "smcbench/control/csmc.hpp"
#include "smcbench/control/osmc.hpp"

namespace smcbench {
namespace {

using Factory = std::function<std::unique_ptr<Controller>(const ControllerConfig&,
                                                          std::shared_ptr<const ErrorModel>)>;

template <typename Law>
Factory factory() {
  return [](const ControllerConfig& c, std::shared_ptr<const ErrorModel> m) {
    return std::make_unique<Law>(c, std::move(m));
  };
}

const std::vector<std::pair<std::string, Factory>>& registry() {
  static const std::vector<std::pair<std::string, Factory>> entries{
      {"csmc", factory<Csmc>()},
      {"osmc", factory<Osmc>()},
  };
  return entries;
}

}  // namespace

std::unique_ptr<Controller> make_controller(const ControllerConfig& config,
                                            std::shared_ptr<const ErrorModel> error_model) {
  for (const auto& [type, make] : registry()) {
    if (type == config.type) return make(config, std::move(error_model));
  }
  throw std::invalid_argument("unknown controller type '" + config.type + "'");
}

std::vector<std::string> registered_controller_types() {
  std::vector<std::string> types;
  for (const auto& entry : registry()) types.push_back(entry.first);
  return types;
}

}  // namespace smcbench
