// The forward dynamics of the 2-link arm (SPEC §1, seed eq. 1–6) written once for any scalar
// type T: double for one run, or a SIMD batch (xsimd::batch<double, Arch>) for W runs at once,
// lane i being run i — as Pinocchio templates its algorithms on `Scalar`.
//
//   q̈ = B(q)⁻¹ (τ − C(q, q̇) q̇ − G(q) − F(q̇))       (closed-form 2×2 inverse, seed eq. 6)
//
// with the coefficient groups of TwoLinkArm (a = (m1+m2) l1² + m2 l2² + J1, b = m2 l1 l2,
// d = m2 l2², e = d + J2, g1 = (m1+m2) l1 g, g2 = m2 l2 g; b21 and g2 carry the seed_literal
// typos). TwoLinkArm::forward_dynamics is this function at T = double: there is one copy of the
// physics. The operations are written in the order of the Eigen expressions they replaced, so the
// double instance is bit-identical to them. sin, cos and tanh go through SinCos<T> and Tanh<T>
// (std:: for double; the lane kernel specialises them for SIMD batches). Allocation-free,
// branch-free in the state.
#pragma once

#include <cmath>

#include "smcbench/scenario/scenario.hpp"

namespace smcbench {

/// The constant coefficient groups of one arm (T = double) or of W arms (T = a batch).
template <typename T>
struct ArmCoefficients {
  T a, b, b21, d, e, g1, g2;  ///< see the file comment
  T viscous[2], coulomb[2];   ///< F(q̇) = viscous ⊙ q̇ + coulomb ⊙ tanh(q̇ / 1e-3)
};

/// What the arms of one evaluation share: the equations' form and which friction terms exist.
struct ArmForm {
  ModelVariant variant = ModelVariant::kCorrected;
  CoriolisForm coriolis = CoriolisForm::kChristoffel;
  bool friction = false;             ///< some viscous or Coulomb coefficient is ≠ 0
  bool coulomb[2] = {false, false};  ///< some Coulomb coefficient of joint i is ≠ 0
};

/// sin x and cos x of one angle. For double, std::sin and std::cos (GCC fuses them into one
/// sincos call); the lane kernel specialises it for SIMD batches with xsimd::sincos, which
/// reduces the argument once for both (the range reduction is a third of a vector sin's cost).
template <typename T>
struct SinCos {
  static void eval(const T& x, T& s, T& c) {
    using std::cos;
    using std::sin;
    s = sin(x);
    c = cos(x);
  }
};

/// tanh x (the smoothed Coulomb term). std::tanh for double; the lane kernel specialises it.
template <typename T>
struct Tanh {
  static T eval(const T& x) {
    using std::tanh;
    return tanh(x);
  }
};

/// q̈ = B(q)⁻¹ (τ − C q̇ − G − F) for q, q̇, τ given per joint; writes ddq[0], ddq[1].
template <typename T>
inline void arm_forward_dynamics(const ArmCoefficients<T>& p, const ArmForm& form, const T& q1,
                                 const T& q2, const T& dq1, const T& dq2, const T& tau1,
                                 const T& tau2, T& ddq1, T& ddq2) {
  // One sin/cos per angle, cos(q1 + q2) by the addition formula.
  T s1, c1, s2, c2;
  SinCos<T>::eval(q1, s1, c1);
  SinCos<T>::eval(q2, s2, c2);
  const T c12 = c1 * c2 - s1 * s2;
  // B(q) (seed eq. 2).
  const T B00 = p.a + 2.0 * p.b * c2;
  const T B01 = p.d + p.b * c2;
  const T B10 = p.d + p.b21 * c2;
  const T B11 = p.e;
  // C(q, q̇) in the configured factorisation (seed eq. 3), then C q̇.
  const T h = p.b * s2;
  T C00, C01, C10, C11;
  if (form.variant == ModelVariant::kSeedLiteral) {
    // seed eq. (5) as printed: c21 = 0, c22 = h q̇2.
    C00 = -2.0 * h * dq2;
    C01 = -h * dq2;
    C10 = T(0.0);
    C11 = h * dq2;
  } else if (form.coriolis == CoriolisForm::kChristoffel) {
    C00 = -h * dq2;
    C01 = -h * (dq1 + dq2);
    C10 = h * dq1;
    C11 = T(0.0);
  } else {
    C00 = -2.0 * h * dq2;
    C01 = -h * dq2;
    C10 = h * dq1;
    C11 = T(0.0);
  }
  const T Cdq1 = C00 * dq1 + C01 * dq2;
  const T Cdq2 = C10 * dq1 + C11 * dq2;
  // G(q) (seed eq. 4).
  const T G1 = p.g1 * c1 + p.g2 * c12;
  const T G2 = p.g2 * c12;
  T rhs1 = tau1 - Cdq1 - G1;
  T rhs2 = tau2 - Cdq2 - G2;
  if (form.friction) {
    // F(q̇) (SPEC §1): Coulomb friction smoothed by tanh(q̇ / 1e-3), evaluated only where some
    // arm has it.
    T f1 = p.viscous[0] * dq1;
    T f2 = p.viscous[1] * dq2;
    if (form.coulomb[0]) f1 += p.coulomb[0] * Tanh<T>::eval(dq1 * 1e3);
    if (form.coulomb[1]) f2 += p.coulomb[1] * Tanh<T>::eval(dq2 * 1e3);
    rhs1 -= f1;
    rhs2 -= f2;
  }
  // Closed-form 2×2 solve (seed eq. 6).
  const T det = B00 * B11 - B01 * B10;
  ddq1 = (B11 * rhs1 - B01 * rhs2) / det;
  ddq2 = (B00 * rhs2 - B10 * rhs1) / det;
}

}  // namespace smcbench
