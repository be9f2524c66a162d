// The plants' spectra against speed (`bikeofc eigen`) against Meijaard et al. (2007): the
// benchmark bicycle's published eigenvalues and its weave and capsize speeds.

#include "bikeofc/core/plant_eigenvalues.hpp"

#include <gtest/gtest.h>

#include <fstream>
#include <nlohmann/json.hpp>
#include <string>

namespace bikeofc::core {
namespace {

nlohmann::json meijaard2007() {
  std::ifstream in(std::string(BIKEOFC_TEST_DATA_DIR) + "/meijaard2007.json");
  return nlohmann::json::parse(in);
}

ModelSpec benchmark_bicycle() {
  ModelSpec model;
  model.kind = ModelKind::bdp;
  model.bdp.bicycle = BenchmarkDesignParameters::meijaard2007();
  return model;
}

std::vector<double> grid(double first, double last, int count) {
  std::vector<double> speeds;
  for (int i = 0; i < count; ++i) speeds.push_back(first + (last - first) * i / (count - 1));
  return speeds;
}

TEST(PlantEigenvalues, TheBenchmarkBicycleHasMeijaardsWeaveAndCapsizeSpeeds) {
  const nlohmann::json reference = meijaard2007()["speeds_m_per_s"];
  const ModelSpec model = benchmark_bicycle();
  const auto changes =
      stability_changes([&](double v) { return bicycle_spectrum(model, v); }, grid(0, 10, 101));
  ASSERT_EQ(changes.size(), 2u);
  EXPECT_NEAR(changes[0].speed, reference["weave"].get<double>(), 1e-6);
  EXPECT_TRUE(changes[0].stabilising);
  EXPECT_TRUE(changes[0].oscillatory) << "weave: a complex pair crosses";
  EXPECT_NEAR(changes[1].speed, reference["capsize"].get<double>(), 1e-6);
  EXPECT_FALSE(changes[1].stabilising);
  EXPECT_FALSE(changes[1].oscillatory) << "capsize: a real eigenvalue crosses";
}

TEST(PlantEigenvalues, TheBenchmarkBicycleHasMeijaardsEigenvaluesAtEachTabulatedSpeed) {
  const ModelSpec model = benchmark_bicycle();
  const nlohmann::json reference = meijaard2007();  // outlives the loop over its items
  for (const auto& [speed, expected] : reference["eigenvalues_by_speed"].items()) {
    const Spectrum spectrum = bicycle_spectrum(model, std::stod(speed));
    ASSERT_EQ(spectrum.size(), 4u);
    // Each published eigenvalue is found in the computed spectrum (orders differ).
    for (const auto& value : expected) {
      const std::complex<double> published(value[0].get<double>(), value[1].get<double>());
      double nearest = 1e9;
      for (const auto& computed : spectrum)
        nearest = std::min(nearest, std::abs(computed - published));
      EXPECT_LT(nearest, 1e-9) << "v = " << speed << ": " << published;
    }
  }
}

TEST(PlantEigenvalues, SpectraAreSortedByRealPartThenImaginaryPart) {
  const Spectrum spectrum = plant_spectrum(ModelSpec{}, 4.3);
  ASSERT_EQ(spectrum.size(), 6u);
  for (std::size_t i = 1; i < spectrum.size(); ++i) {
    EXPECT_TRUE(spectrum[i - 1].real() > spectrum[i].real() ||
                (spectrum[i - 1].real() == spectrum[i].real() &&
                 spectrum[i - 1].imag() >= spectrum[i].imag()));
  }
}

TEST(PlantEigenvalues, TheSdpsSpectrumDoesNotDependOnSpeed) {
  // Without trail the SDP's lean does not act on its steering (MODEL.md section 1): A is block
  // triangular, speed enters only the steering-to-lean coupling, and the eigenvalues are
  // those of the passive steering joint and of the lean pendulums at every speed.
  const ModelSpec model;
  const Spectrum slow = plant_spectrum(model, 0.5), fast = plant_spectrum(model, 9.0);
  for (std::size_t i = 0; i < slow.size(); ++i) EXPECT_LT(std::abs(slow[i] - fast[i]), 1e-9) << i;
  EXPECT_GT(slow.front().real(), 0.0) << "the upright SDP is unstable";
}

TEST(PlantEigenvalues, TheUprightSdpWithItsPassiveJointsIsUnstableAtEverySpeed) {
  const ModelSpec model;
  const auto changes =
      stability_changes([&](double v) { return plant_spectrum(model, v); }, grid(0.1, 10, 100));
  EXPECT_TRUE(changes.empty());
  EXPECT_GT(plant_spectrum(model, 4.3).front().real(), 0.0);
}

TEST(PlantEigenvalues, ACrossingInsideTheGridIsBisectedToItsSpeed) {
  // Rightmost real part v - 2: stable below 2 m/s, one destabilising real crossing at 2.
  const auto changes = stability_changes(
      [](double v) {
        return Spectrum{{v - 2.0, 0.0}};
      },
      grid(0.5, 9.5, 10));
  ASSERT_EQ(changes.size(), 1u);
  EXPECT_NEAR(changes[0].speed, 2.0, 1e-9);
  EXPECT_FALSE(changes[0].stabilising);
  EXPECT_FALSE(changes[0].oscillatory);
}

}  // namespace
}  // namespace bikeofc::core
