// Additive joint-torque disturbances τ_dist(t) (SPEC §5), summed over the scenario's list:
//   constant {value}, step {time, value} (value for t ≥ time), sinusoid {amplitude, frequency,
//   phase} → A ⊙ sin(2π f t + φ), white_noise {std} (Gaussian, held per RK4 substep),
//   impulse {time, duration, value} (value on [time, time + duration)).
// They act on the plant only; the controllers' model never sees them.
#pragma once

#include <cstdint>
#include <vector>

#include <Eigen/Core>

#include "smcbench/scenario/scenario.hpp"
#include "smcbench/sim/random_stream.hpp"

namespace smcbench {

class DisturbanceSet {
 public:
  DisturbanceSet() = default;
  /// Random draws of white noise i come from stream Stream::kDisturbance + i of (seed, run).
  DisturbanceSet(const std::vector<DisturbanceConfig>& configs, std::uint64_t seed,
                 std::uint64_t run);

  bool empty() const { return terms_.empty(); }
  /// True when some term is random (held per substep).
  bool has_noise() const { return !noise_.empty(); }

  /// The held random part for global substep index j (zero without white noise).
  Eigen::Vector2d noise(std::uint64_t substep) const;
  /// The deterministic part at time t.
  Eigen::Vector2d deterministic(double t) const;

 private:
  struct Noise {
    RandomStream stream;
    Eigen::Vector2d std;
  };
  std::vector<DisturbanceConfig> terms_;  // deterministic terms
  std::vector<Noise> noise_;
};

}  // namespace smcbench
