#include "smcbench/reference/reference_trajectory.hpp"

#include <cmath>

namespace smcbench {

ReferenceTrajectory::ReferenceTrajectory(const ReferenceConfig& config) : config_(config) {}

ReferenceSample ReferenceTrajectory::at(double t) const {
  ReferenceSample r;
  switch (config_.type) {
    case ReferenceType::kSeedExponential: {
      // seed §IV; the derivatives are exact.
      const double e1 = std::exp(-t);
      const double e4 = std::exp(-4.0 * t);
      r.q << 1.25 - 1.4 * e1 + 0.35 * e4, 1.25 - e1 + 0.25 * e4;
      r.dq << 1.4 * e1 - 1.4 * e4, e1 - e4;
      r.ddq << -1.4 * e1 + 5.6 * e4, -e1 + 4.0 * e4;
      break;
    }
    case ReferenceType::kSinusoid: {
      for (int i = 0; i < 2; ++i) {
        const double w = 2.0 * M_PI * config_.frequency[i];
        const double angle = w * t + config_.phase[i];
        const double a = config_.amplitude[i];
        r.q[i] = config_.offset[i] + a * std::sin(angle);
        r.dq[i] = a * w * std::cos(angle);
        r.ddq[i] = -a * w * w * std::sin(angle);
      }
      break;
    }
    case ReferenceType::kStep: {
      const double on = t >= config_.time ? 1.0 : 0.0;
      for (int i = 0; i < 2; ++i) r.q[i] = config_.offset[i] + on * config_.amplitude[i];
      r.dq.setZero();
      r.ddq.setZero();
      break;
    }
  }
  return r;
}

Eigen::Vector2d ReferenceTrajectory::final_position() const {
  switch (config_.type) {
    case ReferenceType::kSeedExponential: return Eigen::Vector2d(1.25, 1.25);
    case ReferenceType::kSinusoid: return Eigen::Vector2d(config_.offset[0], config_.offset[1]);
    case ReferenceType::kStep:
      return Eigen::Vector2d(config_.offset[0] + config_.amplitude[0],
                             config_.offset[1] + config_.amplitude[1]);
  }
  return Eigen::Vector2d::Zero();
}

}  // namespace smcbench
