#include "smcbench/control/switching.hpp"

#include <gtest/gtest.h>

namespace smcbench {
namespace {

TEST(Switching, SignIsZeroAtZeroAndUnitElsewhere) {
  EXPECT_EQ(switching(0.0, SwitchingFunction::kSign, 0.05), 0.0);
  EXPECT_EQ(switching(1e-300, SwitchingFunction::kSign, 0.05), 1.0);
  EXPECT_EQ(switching(-3.0, SwitchingFunction::kSign, 0.05), -1.0);
}

TEST(Switching, SatIsLinearInsideTheBoundaryLayerAndClippedOutside) {
  const double phi = 0.05;
  EXPECT_EQ(switching(0.0, SwitchingFunction::kSat, phi), 0.0);
  EXPECT_DOUBLE_EQ(switching(0.025, SwitchingFunction::kSat, phi), 0.5);
  EXPECT_DOUBLE_EQ(switching(phi, SwitchingFunction::kSat, phi), 1.0);
  EXPECT_EQ(switching(2 * phi, SwitchingFunction::kSat, phi), 1.0);
  EXPECT_EQ(switching(-2 * phi, SwitchingFunction::kSat, phi), -1.0);
}

TEST(Switching, TanhIsSmoothAndOdd) {
  const double phi = 0.1;
  EXPECT_EQ(switching(0.0, SwitchingFunction::kTanh, phi), 0.0);
  EXPECT_NEAR(switching(phi, SwitchingFunction::kTanh, phi), std::tanh(1.0), 1e-15);
  EXPECT_DOUBLE_EQ(switching(-0.03, SwitchingFunction::kTanh, phi),
                   -switching(0.03, SwitchingFunction::kTanh, phi));
  EXPECT_GT(switching(10 * phi, SwitchingFunction::kTanh, phi), 0.9999);
}

}  // namespace
}  // namespace smcbench
