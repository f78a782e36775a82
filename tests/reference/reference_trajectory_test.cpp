#include <cmath>

#include <gtest/gtest.h>

#include "smcbench/reference/reference_trajectory.hpp"

namespace smcbench {
namespace {

TEST(SeedExponential, StartsAtRestAtThePaperValues) {
  const ReferenceSample r = ReferenceTrajectory().at(0.0);
  EXPECT_NEAR(r.q[0], 0.2, 1e-15);
  EXPECT_NEAR(r.q[1], 0.5, 1e-15);
  EXPECT_NEAR(r.dq.norm(), 0.0, 1e-15);
  const ReferenceSample late = ReferenceTrajectory().at(50.0);
  EXPECT_NEAR(late.q[0], 1.25, 1e-12);
  EXPECT_NEAR(late.q[1], 1.25, 1e-12);
}

void expect_derivatives_match_finite_differences(const ReferenceTrajectory& ref) {
  const double h = 1e-5;
  for (double t = 0.05; t < 10.0; t += 0.37) {
    const ReferenceSample a = ref.at(t - h), b = ref.at(t + h), r = ref.at(t);
    EXPECT_NEAR(((b.q - a.q) / (2 * h) - r.dq).norm(), 0.0, 1e-8) << "t = " << t;
    EXPECT_NEAR(((b.dq - a.dq) / (2 * h) - r.ddq).norm(), 0.0, 1e-7) << "t = " << t;
  }
}

TEST(SeedExponential, DerivativesMatchFiniteDifferences) {
  expect_derivatives_match_finite_differences(ReferenceTrajectory());
}

TEST(Sinusoid, DerivativesMatchFiniteDifferences) {
  ReferenceConfig c;
  c.type = ReferenceType::kSinusoid;
  c.offset = {0.5, -0.2};
  c.amplitude = {0.3, 0.6};
  c.frequency = {0.4, 0.25};
  c.phase = {0.1, 1.0};
  expect_derivatives_match_finite_differences(ReferenceTrajectory(c));
}

}  // namespace
}  // namespace smcbench
