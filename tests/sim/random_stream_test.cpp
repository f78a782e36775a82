#include "smcbench/sim/random_stream.hpp"

#include <cmath>

#include <gtest/gtest.h>

namespace smcbench {
namespace {

TEST(RandomStream, IsAPureFunctionOfItsKeyAndIndex) {
  const RandomStream a(42, 7, Stream::kSensorNoise), b(42, 7, Stream::kSensorNoise);
  EXPECT_EQ(a.normals(123)[0], b.normals(123)[0]);
  EXPECT_EQ(a.uniforms(5)[1], b.uniforms(5)[1]);
  EXPECT_NE(a.uniforms(5)[0], RandomStream(42, 8, Stream::kSensorNoise).uniforms(5)[0]);
  EXPECT_NE(a.uniforms(5)[0], RandomStream(43, 7, Stream::kSensorNoise).uniforms(5)[0]);
  EXPECT_NE(a.uniforms(5)[0], RandomStream(42, 7, Stream::kSampler).uniforms(5)[0]);
}

TEST(RandomStream, UniformsAndNormalsHaveTheRightMoments) {
  const RandomStream s(20261213, 0, Stream::kSampler);
  const int n = 200000;
  double su = 0, su2 = 0, sn = 0, sn2 = 0, sn4 = 0;
  for (int i = 0; i < n; ++i) {
    const auto u = s.uniforms(static_cast<std::uint64_t>(i));
    ASSERT_GT(u[0], 0.0);
    ASSERT_LT(u[0], 1.0);
    su += u[0] + u[1];
    su2 += u[0] * u[0] + u[1] * u[1];
    const auto z = s.normals(static_cast<std::uint64_t>(i));
    for (double v : z) {
      sn += v;
      sn2 += v * v;
      sn4 += v * v * v * v;
    }
  }
  const double m = 2.0 * n;
  EXPECT_NEAR(su / m, 0.5, 0.003);
  EXPECT_NEAR(su2 / m - 0.25, 1.0 / 12.0, 0.002);
  EXPECT_NEAR(sn / m, 0.0, 0.01);
  EXPECT_NEAR(sn2 / m, 1.0, 0.01);
  EXPECT_NEAR(sn4 / m, 3.0, 0.06);
}

TEST(NormalQuantile, InvertsTheNormalCdf) {
  for (double p : {1e-10, 1e-4, 0.01, 0.02425, 0.1, 0.5, 0.77, 0.975, 0.999999}) {
    const double x = normal_quantile(p);
    EXPECT_NEAR(0.5 * std::erfc(-x / std::sqrt(2.0)), p, 1e-14 + 1e-12 * p);
  }
  EXPECT_NEAR(normal_quantile(0.975), 1.959963984540054, 1e-13);
}

}  // namespace
}  // namespace smcbench
