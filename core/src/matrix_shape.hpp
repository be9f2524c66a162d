#pragma once
// A matrix's shape as argument errors name it ("4x2"), for the checks of the linear-algebra
// routines (dare.cpp, discretisation.cpp).

#include <Eigen/Core>
#include <string>

namespace bikeofc::core {

inline std::string matrix_shape(const Eigen::MatrixXd& M) {
  return std::to_string(M.rows()) + "x" + std::to_string(M.cols());
}

}  // namespace bikeofc::core
