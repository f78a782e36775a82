// The independent DARE reference: SLICOT SB02OD (generalised Schur method on the extended
// symplectic pencil), from Debian's libslicot-dev.
#pragma once

#include <Eigen/Core>

namespace smcbench::testing {

/// P solving the DARE for (A, B, Q, R) by SLICOT SB02OD; throws std::runtime_error if INFO != 0.
Eigen::MatrixXd slicot_dare(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B,
                            const Eigen::MatrixXd& Q, const Eigen::MatrixXd& R);

}  // namespace smcbench::testing
