// Discrete LQR gains for the arm's error model (seed eq. 27, 33–35).
#pragma once

#include <vector>

#include <Eigen/Core>

namespace smcbench {

using Matrix42 = Eigen::Matrix<double, 4, 2>;
using Matrix24 = Eigen::Matrix<double, 2, 4>;

/// E = (R + Hdᵀ P Hd)⁻¹ Hdᵀ P Gd (seed eq. 34), where P stands for P(k+1).
Matrix24 lqr_gain(const Eigen::Matrix4d& Gd, const Matrix42& Hd, const Eigen::Matrix2d& R,
                  const Eigen::Matrix4d& P);

/// One backward Riccati step (seed eq. 33–35 with time-varying P):
/// P(k) = Q + Gdᵀ P(k+1) Gd − Gdᵀ P(k+1) Hd (R + Hdᵀ P(k+1) Hd)⁻¹ Hdᵀ P(k+1) Gd.
Eigen::Matrix4d riccati_step(const Eigen::Matrix4d& Gd, const Matrix42& Hd,
                             const Eigen::Matrix4d& Q, const Eigen::Matrix2d& R,
                             const Eigen::Matrix4d& P_next);

/// Finite-horizon gains E(0) … E(N) along a time-varying model (Gd(k), Hd(k)), k = 0 … N:
/// P(N+1) = P_terminal and, backwards, E(k) from P(k+1) (eq. 34) and P(k) by riccati_step.
std::vector<Matrix24> finite_horizon_gains(const std::vector<Eigen::Matrix4d>& Gd,
                                           const std::vector<Matrix42>& Hd,
                                           const Eigen::Matrix4d& Q, const Eigen::Matrix2d& R,
                                           const Eigen::Matrix4d& P_terminal);

}  // namespace smcbench
