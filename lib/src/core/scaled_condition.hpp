#pragma once
// (internal) The condition number of a symmetric positive definite long-double matrix after
// diagonal scaling, D^{-1/2} b D^{-1/2} with D = diag(b): how far a Sonine basis is from degenerate.
// One definition (in sonine_transport.cpp) for the single-species and the mixture solvers, so that
// Eigen's eigensolver is compiled once.
#include <Eigen/Core>

namespace ktc::detail {

using MatrixLD = Eigen::Matrix<long double, Eigen::Dynamic, Eigen::Dynamic>;

double scaled_condition(const MatrixLD& b);

}  // namespace ktc::detail
