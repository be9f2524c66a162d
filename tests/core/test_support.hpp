#pragma once
// Helpers shared by the core tests: reference data, matrix comparison with an explicit
// tolerance kind, and doubles compared bit for bit.

#include <gtest/gtest.h>

#include <Eigen/Core>
#include <bit>
#include <cstdint>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>

namespace bikeofc::test {

inline nlohmann::json reference(const std::string& file) {
  std::ifstream in(std::string(BIKEOFC_TEST_DATA_DIR) + "/" + file);
  if (!in) throw std::runtime_error("cannot open reference file " + file);
  return nlohmann::json::parse(in);
}

/// A matrix from its rows, as the reference files spell it ([] is 0x0).
inline Eigen::MatrixXd matrix_from_json(const nlohmann::json& rows) {
  const std::size_t n_cols = rows.empty() ? 0 : rows.at(0).size();
  Eigen::MatrixXd out(static_cast<Eigen::Index>(rows.size()), static_cast<Eigen::Index>(n_cols));
  for (std::size_t i = 0; i < rows.size(); ++i)
    for (std::size_t j = 0; j < n_cols; ++j)
      out(static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(j)) =
          rows.at(i).at(j).get<double>();
  return out;
}

/// A double's bits, for comparisons bit for bit (NaN equals the same NaN, -0 differs from +0).
inline std::uint64_t bits(double value) { return std::bit_cast<std::uint64_t>(value); }
inline bool same_bits(double a, double b) { return bits(a) == bits(b); }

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
