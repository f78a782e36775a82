// The one description of every scenario field: its key, type, default and admissible range.
//
// `visit_scenario` walks a Scenario and hands each field to a FieldVisitor. The YAML loader, the
// JSON writer of the resolved scenario, and the sweep's dotted-path field lookup are all visitors,
// so a field added here is loadable, printable and sweepable at once (SPEC §7).
#pragma once

#include <cstddef>
#include <functional>
#include <string>
#include <vector>

#include "smcbench/scenario/scenario.hpp"

namespace smcbench {

/// Admissible values of a real field.
enum class Bound {
  kFinite,          ///< any finite number
  kPositive,        ///< finite and > 0 (masses, lengths, Te, …)
  kNonNegative,     ///< finite and ≥ 0 (friction, standard deviations, Q entries …)
  kPositiveOrInf,   ///< > 0, +∞ allowed (torque limits)
};

/// True when `value` satisfies `bound`.
bool satisfies(double value, Bound bound);
/// Human wording of a bound, e.g. "a finite number > 0".
const char* describe(Bound bound);

class FieldVisitor {
 public:
  virtual ~FieldVisitor() = default;
  /// True for visitors that fill the scenario (the loader); false for those that read it.
  virtual bool filling() const = 0;
  virtual void real(const char* key, double& value, Bound bound) = 0;
  /// A fixed-length vector of reals (n = 2 per joint, 4 per error state).
  virtual void reals(const char* key, double* values, int n, Bound bound) = 0;
  virtual void integer(const char* key, long long& value, long long min, long long max) = 0;
  virtual void text(const char* key, std::string& value) = 0;
  virtual void flag(const char* key, bool& value) = 0;
  /// An enumeration stored as an index into `names`.
  virtual void choice(const char* key, int& index, const std::vector<std::string>& names) = 0;
  virtual void section(const char* key, const std::function<void()>& body) = 0;
  /// A list of maps. A filling visitor calls `resize(n)` with the list's length first; every
  /// visitor then calls `element(i)` for each i.
  virtual void list(const char* key, std::size_t size, const std::function<void(std::size_t)>& resize,
                    const std::function<void(std::size_t)>& element) = 0;
  /// The sweep's parameter map (dotted path → distribution).
  virtual void parameters(const char* key, std::vector<ParameterDistribution>& parameters) = 0;
};

/// Visits every field of `scenario` in file order. A filling visitor starts from a
/// default-constructed Scenario; the plant is resolved as the model plus the plant's overrides.
void visit_scenario(FieldVisitor& visitor, Scenario& scenario);

/// Names of the enumerations as they are written in scenario files.
const std::vector<std::string>& model_variant_names();
const std::vector<std::string>& coriolis_form_names();
const std::vector<std::string>& reference_type_names();
const std::vector<std::string>& disturbance_type_names();
const std::vector<std::string>& switching_function_names();
const std::vector<std::string>& osmc_law_names();
const std::vector<std::string>& gain_schedule_names();
const std::vector<std::string>& sampler_names();
const std::vector<std::string>& distribution_names();
/// Controller types known to scenario files (each one has a factory in control/controller_registry).
const std::vector<std::string>& controller_type_names();
/// The defaults of a controller of `type` (SPEC §4), named after its type.
ControllerConfig default_controller(const std::string& type);

/// A real field of a scenario reached by its dotted path ("plant.m2", "disturbances.0.amplitude").
struct NumericField {
  double* values = nullptr;  ///< first element
  int size = 0;              ///< 1 for a scalar, 2 or 4 for a vector
  Bound bound = Bound::kFinite;
};
/// Finds the real field at `path`; returns a field with values == nullptr when there is none.
NumericField find_numeric_field(Scenario& scenario, const std::string& path);

/// Calls `callback(path, field)` for every real field, in file order.
void for_each_numeric_field(Scenario& scenario,
                            const std::function<void(const std::string&, const NumericField&)>& callback);

/// Every real field's dotted path (for "did you mean" and documentation).
std::vector<std::string> numeric_field_paths(Scenario& scenario);

}  // namespace smcbench
