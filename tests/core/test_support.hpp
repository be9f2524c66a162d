#pragma once
// Helpers shared by the core tests: reference data and matrix comparison with an explicit
// tolerance kind.

#include <gtest/gtest.h>

#include <Eigen/Core>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>

namespace bikeofc::test {

inline nlohmann::json reference(const std::string& file) {
  std::ifstream in(std::string(BIKEOFC_TEST_DATA_DIR) + "/" + file);
  if (!in) throw std::runtime_error("cannot open reference file " + file);
  return nlohmann::json::parse(in);
}

inline Eigen::MatrixXd matrix_from_json(const nlohmann::json& rows) {
  Eigen::MatrixXd out(rows.size(), rows.at(0).size());
  for (std::size_t i = 0; i < rows.size(); ++i)
    for (std::size_t j = 0; j < rows[i].size(); ++j) out(i, j) = rows[i][j].get<double>();
  return out;
}

enum class Compare { absolute, relative };

/// Largest entry-wise difference, absolute or relative to the largest entry of `expected`.
inline ::testing::AssertionResult matrices_near(const Eigen::MatrixXd& actual,
                                                const Eigen::MatrixXd& expected, double tolerance,
                                                Compare kind) {
  if (actual.rows() != expected.rows() || actual.cols() != expected.cols())
    return ::testing::AssertionFailure() << "shape " << actual.rows() << "x" << actual.cols()
                                         << " vs " << expected.rows() << "x" << expected.cols();
  const double scale =
      kind == Compare::relative ? std::max(expected.cwiseAbs().maxCoeff(), 1e-300) : 1.0;
  const double error = (actual - expected).cwiseAbs().maxCoeff() / scale;
  if (error <= tolerance) return ::testing::AssertionSuccess();
  return ::testing::AssertionFailure() << (kind == Compare::relative ? "relative" : "absolute")
                                       << " error " << error << " > " << tolerance << "\nactual\n"
                                       << actual << "\nexpected\n"
                                       << expected;
}

}  // namespace bikeofc::test
