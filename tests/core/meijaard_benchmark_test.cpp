// Tests of the [MP] benchmark bicycle (core/meijaard_benchmark.hpp) against the published
// numbers of [MP] Tables 1 and 2 (tests/reference/meijaard2007.json) and the BDP parameter
// set (tests/reference/bdp_parameters.json).

#include "bikeofc/core/meijaard_benchmark.hpp"

#include <gtest/gtest.h>

#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <complex>
#include <fstream>
#include <nlohmann/json.hpp>
#include <stdexcept>
#include <string>
#include <vector>

#include "bikeofc/core/parameter_registry.hpp"

namespace bikeofc::core {
namespace {

using nlohmann::json;

json load_reference(const std::string& file_name) {
  const std::string path = std::string(BIKEOFC_TEST_DATA_DIR) + "/" + file_name;
  std::ifstream in(path);
  if (!in) throw std::runtime_error("cannot open reference file " + path);
  return json::parse(in);
}

const json& meijaard_reference() {
  static const json reference = load_reference("meijaard2007.json");
  return reference;
}

const json& bdp_reference() {
  static const json reference = load_reference("bdp_parameters.json");
  return reference;
}

Eigen::Matrix2d matrix2_from_json(const json& rows) {
  Eigen::Matrix2d m;
  for (int i = 0; i < 2; ++i) {
    for (int j = 0; j < 2; ++j) m(i, j) = rows.at(i).at(j).get<double>();
  }
  return m;
}

// Absolute comparison, entry by entry, so a failure names the entry.
void expect_matrix_near_absolute(const Eigen::Matrix2d& actual, const Eigen::Matrix2d& expected,
                                 double tolerance, const std::string& name) {
  for (int i = 0; i < 2; ++i) {
    for (int j = 0; j < 2; ++j) {
      EXPECT_NEAR(actual(i, j), expected(i, j), tolerance)
          << name << "(" << i << "," << j << "), absolute tolerance " << tolerance;
    }
  }
}

// The fields of BenchmarkDesignParameters with their names in the reference files.
struct NamedField {
  const char* json_name;
  double BenchmarkDesignParameters::*member;
};

std::vector<NamedField> named_fields(const char* lambda_json_name) {
  using P = BenchmarkDesignParameters;
  return {{"w", &P::w},       {"c", &P::c},       {lambda_json_name, &P::lambda},
          {"g", &P::g},       {"rR", &P::rR},     {"mR", &P::mR},
          {"IRxx", &P::IRxx}, {"IRyy", &P::IRyy}, {"xB", &P::xB},
          {"zB", &P::zB},     {"mB", &P::mB},     {"IBxx", &P::IBxx},
          {"IByy", &P::IByy}, {"IBzz", &P::IBzz}, {"IBxz", &P::IBxz},
          {"xH", &P::xH},     {"zH", &P::zH},     {"mH", &P::mH},
          {"IHxx", &P::IHxx}, {"IHyy", &P::IHyy}, {"IHzz", &P::IHzz},
          {"IHxz", &P::IHxz}, {"rF", &P::rF},     {"mF", &P::mF},
          {"IFxx", &P::IFxx}, {"IFyy", &P::IFyy}};
}

void expect_parameters_equal_json(const BenchmarkDesignParameters& p, const json& values,
                                  const char* lambda_json_name) {
  const std::vector<NamedField> fields = named_fields(lambda_json_name);
  EXPECT_EQ(values.size(), fields.size()) << "the reference lists a field the struct lacks";
  for (const NamedField& field : fields) {
    // Exact: both are the same decimal literal rounded to the nearest double.
    EXPECT_EQ(p.*field.member, values.at(field.json_name).get<double>()) << field.json_name;
  }
}

// Orders eigenvalues by real part, and a complex-conjugate pair (equal real parts up to
// rounding) by imaginary part, so computed and published lists line up.
void sort_eigenvalues(std::vector<std::complex<double>>& values) {
  std::sort(values.begin(), values.end(),
            [](const std::complex<double>& a, const std::complex<double>& b) {
              if (std::abs(a.real() - b.real()) > 1e-7) return a.real() < b.real();
              return a.imag() < b.imag();
            });
}

TEST(MeijaardBenchmark, DesignParametersEqualPublishedTable) {
  expect_parameters_equal_json(BenchmarkDesignParameters::meijaard2007(),
                               meijaard_reference().at("design_parameters"), "lambda");
}

TEST(MeijaardBenchmark, BdpDesignParametersEqualReferenceFile) {
  expect_parameters_equal_json(BenchmarkDesignParameters::bdp_default(),
                               bdp_reference().at("benchmark_design_parameters"), "lam");
}

TEST(MeijaardBenchmark, MatricesMatchPublishedValues) {
  const BenchmarkMatrices m = benchmark_matrices(BenchmarkDesignParameters::meijaard2007());
  const json& reference = meijaard_reference();
  // [MP] Table 2 prints 14 significant digits.
  constexpr double kTolerance = 1e-10;
  expect_matrix_near_absolute(m.M, matrix2_from_json(reference.at("M")), kTolerance, "M");
  expect_matrix_near_absolute(m.C1, matrix2_from_json(reference.at("C1")), kTolerance, "C1");
  expect_matrix_near_absolute(m.K0, matrix2_from_json(reference.at("K0")), kTolerance, "K0");
  expect_matrix_near_absolute(m.K2, matrix2_from_json(reference.at("K2")), kTolerance, "K2");
}

TEST(MeijaardBenchmark, MassAndGravityStiffnessAreSymmetric) {
  const BenchmarkMatrices m = benchmark_matrices(BenchmarkDesignParameters::meijaard2007());
  EXPECT_EQ(m.M(0, 1), m.M(1, 0));
  EXPECT_EQ(m.K0(0, 1), m.K0(1, 0));
}

TEST(MeijaardBenchmark, SelfStabilitySpeedsMatchPublishedValues) {
  const BenchmarkDesignParameters p = BenchmarkDesignParameters::meijaard2007();
  const SelfStabilitySpeeds speeds = self_stability_speeds(benchmark_matrices(p), p.g);
  const json& published = meijaard_reference().at("speeds_m_per_s");
  // Absolute, m/s; the brief asks 1e-3, the published 14 digits allow far less.
  constexpr double kTolerance = 1e-8;
  EXPECT_NEAR(speeds.weave, published.at("weave").get<double>(), kTolerance);
  EXPECT_NEAR(speeds.capsize, published.at("capsize").get<double>(), kTolerance);
}

TEST(MeijaardBenchmark, SelfStabilitySpeedsThrowWithoutOscillatoryMode) {
  // An inverted pendulum pair with no speed coupling: four real eigenvalues at every speed,
  // so there is no weave mode to cross.
  BenchmarkMatrices m;
  m.M = Eigen::Matrix2d::Identity();
  m.C1 = Eigen::Matrix2d::Zero();
  m.K0 = -Eigen::Matrix2d::Identity();
  m.K2 = Eigen::Matrix2d::Zero();
  EXPECT_THROW(self_stability_speeds(m, 9.81), std::runtime_error);
}

// Expects benchmark_matrices(p) to throw std::invalid_argument with `field` in the message.
void expect_invalid_argument_naming(const BenchmarkDesignParameters& p, const std::string& field) {
  try {
    benchmark_matrices(p);
    ADD_FAILURE() << "no exception for invalid " << field;
  } catch (const std::invalid_argument& error) {
    EXPECT_NE(std::string(error.what()).find(field), std::string::npos)
        << "message does not name " << field << ": " << error.what();
  }
}

TEST(MeijaardBenchmark, ZeroMassIsRejectedNamingTheField) {
  BenchmarkDesignParameters p = BenchmarkDesignParameters::meijaard2007();
  p.mB = 0.0;
  expect_invalid_argument_naming(p, "mB = 0");
}

TEST(MeijaardBenchmark, NegativeWheelbaseIsRejectedNamingTheField) {
  BenchmarkDesignParameters p = BenchmarkDesignParameters::meijaard2007();
  p.w = -1.0;
  expect_invalid_argument_naming(p, "w = -1");
}

TEST(MeijaardBenchmark, NonFiniteParameterIsRejectedNamingTheField) {
  BenchmarkDesignParameters p = BenchmarkDesignParameters::meijaard2007();
  p.IHxz = std::nan("");
  expect_invalid_argument_naming(p, "IHxz");
}

TEST(MeijaardBenchmark, EigenvaluesComeInConjugatePairsAtWeaveSpeeds) {
  const BenchmarkDesignParameters p = BenchmarkDesignParameters::meijaard2007();
  const std::vector<std::complex<double>> values =
      benchmark_eigenvalues(benchmark_matrices(p), p.g, 5.0);
  int complex_count = 0;
  for (const std::complex<double>& value : values) {
    if (value.imag() == 0.0) continue;
    ++complex_count;
    const bool has_conjugate = std::any_of(
        values.begin(), values.end(), [&](const auto& other) { return other == std::conj(value); });
    EXPECT_TRUE(has_conjugate) << value;
  }
  EXPECT_EQ(complex_count, 2);
}

TEST(MeijaardBenchmark, BdpParameterSetHasNoSelfStableSpeedRange) {
  // With the arms' inertia on the front frame (IHxx x 12) the weave pair keeps a positive
  // real part (about +0.9 1/s and rising) at every speed up to 20 m/s: the BDP needs control.
  const BenchmarkDesignParameters p = BenchmarkDesignParameters::bdp_default();
  EXPECT_THROW(self_stability_speeds(benchmark_matrices(p), p.g), std::runtime_error);
}

class MeijaardBenchmarkEigenvalues : public ::testing::TestWithParam<int> {};

TEST_P(MeijaardBenchmarkEigenvalues, MatchPublishedValuesAtSpeed) {
  const int speed = GetParam();
  const BenchmarkDesignParameters p = BenchmarkDesignParameters::meijaard2007();
  std::vector<std::complex<double>> computed =
      benchmark_eigenvalues(benchmark_matrices(p), p.g, static_cast<double>(speed));
  std::vector<std::complex<double>> published;
  for (const json& value :
       meijaard_reference().at("eigenvalues_by_speed").at(std::to_string(speed))) {
    published.emplace_back(value.at(0).get<double>(), value.at(1).get<double>());
  }
  ASSERT_EQ(computed.size(), 4u);
  ASSERT_EQ(published.size(), 4u);
  sort_eigenvalues(computed);
  sort_eigenvalues(published);
  constexpr double kTolerance = 1e-9;  // absolute, 1/s, on real and imaginary parts
  for (std::size_t i = 0; i < 4; ++i) {
    EXPECT_NEAR(computed[i].real(), published[i].real(), kTolerance) << "eigenvalue " << i;
    EXPECT_NEAR(computed[i].imag(), published[i].imag(), kTolerance) << "eigenvalue " << i;
  }
}

INSTANTIATE_TEST_SUITE_P(PublishedSpeeds, MeijaardBenchmarkEigenvalues, ::testing::Range(0, 11),
                         [](const ::testing::TestParamInfo<int>& info) {
                           return "v" + std::to_string(info.param);
                         });

// bdp_parameters.json "reference_values_at_v_4.3_literal_damping_hip_torque_on_phi2_only"
// holds the BDP's 3x3 matrices in the order [delta, phi1, phi2]. Their (delta, phi1) block is
// the benchmark's, reordered; the entries checked here are those that the benchmark alone
// determines, or that it determines once the JSON's own double-pendulum and joint terms are
// taken off.
class BdpBenchmarkBlock : public ::testing::Test {
 protected:
  static constexpr double kSpeed = 4.3;
  // The values were produced in double precision from the same parameters.
  static constexpr double kTolerance = 1e-12;

  const BenchmarkDesignParameters p_ = BenchmarkDesignParameters::bdp_default();
  const BenchmarkMatrices m_ = benchmark_matrices(p_);
  const json& values_ =
      bdp_reference().at("reference_values_at_v_4.3_literal_damping_hip_torque_on_phi2_only");

  double reference(const char* matrix, int row, int column) const {
    return values_.at(matrix).at(row).at(column).get<double>();
  }
  // Benchmark stiffness g K0 + v^2 K2 at the reference speed, MP order [phi, delta].
  Eigen::Matrix2d stiffness() const { return p_.g * m_.K0 + kSpeed * kSpeed * m_.K2; }
};

TEST_F(BdpBenchmarkBlock, SteerInertiaMatchesReference) {
  EXPECT_NEAR(m_.M(1, 1), 0.32764108350387755, kTolerance);
  EXPECT_NEAR(m_.M(1, 1), reference("M", 0, 0), kTolerance);
}

TEST_F(BdpBenchmarkBlock, MassCouplingMatchesReference) {
  EXPECT_NEAR(m_.M(0, 1), 1.2181446016809852, kTolerance);
  EXPECT_NEAR(m_.M(0, 1), reference("M", 0, 1), kTolerance);
  EXPECT_NEAR(m_.M(1, 0), reference("M", 1, 0), kTolerance);
}

TEST_F(BdpBenchmarkBlock, RollInertiaMatchesReferenceLessDoublePendulum) {
  const double added = bdp_reference()
                           .at("double_pendulum_terms_order_delta_phi1_phi2")
                           .at("M_added")
                           .at(1)
                           .at(1)
                           .get<double>();
  EXPECT_NEAR(m_.M(0, 0), reference("M", 1, 1) - added, kTolerance);
}

TEST_F(BdpBenchmarkBlock, SpeedDampingCouplingMatchesReference) {
  EXPECT_NEAR(kSpeed * m_.C1(1, 0), -3.6565325826500734, kTolerance);
  EXPECT_NEAR(kSpeed * m_.C1(1, 0), reference("C", 0, 1), kTolerance);
  EXPECT_NEAR(kSpeed * m_.C1(0, 1), 58.93628885949062, kTolerance);
  EXPECT_NEAR(kSpeed * m_.C1(0, 1), reference("C", 1, 0), kTolerance);
}

TEST_F(BdpBenchmarkBlock, StiffnessCouplingMatchesReference) {
  EXPECT_NEAR(stiffness()(1, 0), -16.55556678623923, kTolerance);
  EXPECT_NEAR(stiffness()(1, 0), reference("K", 0, 1), kTolerance);
  EXPECT_NEAR(stiffness()(0, 1), 500.4358416957147, kTolerance);
  EXPECT_NEAR(stiffness()(0, 1), reference("K", 1, 0), kTolerance);
}

// The registry's BDP geometry parameters (bdp_*), each checked against the reference file by
// [MP]'s symbol: its default is the reference value, and setting it changes that field of the
// point's BDP and nothing else. A bdp_ parameter missing from this table fails the last check.
TEST(BdpRegistryParameters, EachSetsItsOwnFieldAndDefaultsToTheReference) {
  const std::pair<const char*, const char*> registry_to_symbol[] = {
      {"bdp_wheelbase", "w"},          {"bdp_trail", "c"},
      {"bdp_steer_tilt", "lam"},       {"bdp_rear_wheel_radius", "rR"},
      {"bdp_rear_wheel_mass", "mR"},   {"bdp_rear_wheel_ixx", "IRxx"},
      {"bdp_rear_wheel_iyy", "IRyy"},  {"bdp_rear_frame_x", "xB"},
      {"bdp_rear_frame_z", "zB"},      {"bdp_rear_frame_mass", "mB"},
      {"bdp_rear_frame_ixx", "IBxx"},  {"bdp_rear_frame_iyy", "IByy"},
      {"bdp_rear_frame_izz", "IBzz"},  {"bdp_rear_frame_ixz", "IBxz"},
      {"bdp_front_frame_x", "xH"},     {"bdp_front_frame_z", "zH"},
      {"bdp_front_frame_mass", "mH"},  {"bdp_front_frame_ixx", "IHxx"},
      {"bdp_front_frame_iyy", "IHyy"}, {"bdp_front_frame_izz", "IHzz"},
      {"bdp_front_frame_ixz", "IHxz"}, {"bdp_front_wheel_radius", "rF"},
      {"bdp_front_wheel_mass", "mF"},  {"bdp_front_wheel_ixx", "IFxx"},
      {"bdp_front_wheel_iyy", "IFyy"},
  };
  const json& reference = bdp_reference()["benchmark_design_parameters"];
  const std::vector<NamedField> fields = named_fields("lam");
  std::size_t checked = 0;
  for (const auto& [name, symbol] : registry_to_symbol) {
    SCOPED_TRACE(name);
    const Parameter* parameter = find_parameter(name);
    ASSERT_NE(parameter, nullptr);
    const auto field = std::find_if(
        fields.begin(), fields.end(),
        [&symbol = symbol](const NamedField& f) { return std::string(f.json_name) == symbol; });
    ASSERT_NE(field, fields.end());
    const PointSpec defaults = parameter->default_point();
    EXPECT_EQ(parameter->get_number(defaults), reference.at(symbol).get<double>());

    PointSpec changed = defaults;
    const double value = 1.5 * reference.at(symbol).get<double>() + 0.125;
    parameter->set_number(changed, value);
    for (const NamedField& other : fields) {
      EXPECT_EQ(changed.model.bdp.bicycle.*other.member,
                other.member == field->member ? value : defaults.model.bdp.bicycle.*other.member)
          << other.json_name;
    }
    ++checked;
  }
  const json& upper_body = bdp_reference()["upper_body"];
  const std::pair<const char*, const char*> upper_body_parameters[] = {
      {"bdp_upper_mass", "m2"}, {"bdp_hip_height", "L1"}, {"bdp_upper_length", "L2"}};
  for (const auto& [name, key] : upper_body_parameters) {
    SCOPED_TRACE(name);
    const Parameter* parameter = find_parameter(name);
    ASSERT_NE(parameter, nullptr);
    EXPECT_EQ(parameter->get_number(parameter->default_point()), upper_body.at(key).get<double>());
    ++checked;
  }
  std::size_t registered = 0;
  for (const Parameter& parameter : parameters())
    registered += parameter.name.rfind("bdp_", 0) == 0 ? 1 : 0;
  EXPECT_EQ(registered, checked + 1) << "bdp_rear_contact_to_cog is the one other bdp_ parameter";
}

}  // namespace
}  // namespace bikeofc::core
