// The one trial loop (issues 13 and 30): every field of every trial bit for bit equal to the
// trial alone at width 1 (run_trial), whatever the lane width, the batch size and the trials
// that share a batch; and the traced trial equal to the untraced one.

#include <gtest/gtest.h>

#include <algorithm>
#include <bit>
#include <cstdint>
#include <random>
#include <string>
#include <vector>

#include "bikeofc/core/batched_trials.hpp"
#include "bikeofc/core/pd_rider.hpp"
#include "lanes/integrators.hpp"
#include "lanes/lane_algebra.hpp"
#include "lanes/lane_plants.hpp"
#include "test_support.hpp"

namespace bikeofc::core {
namespace {

using test::bits;

// Equal bit for bit: NaN equals the same NaN, -0 differs from +0.
::testing::AssertionResult same_bits(const TrialResult& a, const TrialResult& b) {
  const bool same =
      a.skid == b.skid && a.fell == b.fell && a.skid_time.has_value() == b.skid_time.has_value() &&
      (!a.skid_time || bits(*a.skid_time) == bits(*b.skid_time)) &&
      bits(a.rms_cog_lean) == bits(b.rms_cog_lean) &&
      bits(a.max_curvature) == bits(b.max_curvature) &&
      bits(a.max_steer_rate) == bits(b.max_steer_rate) && bits(a.rms_steer) == bits(b.rms_steer) &&
      bits(a.rms_upper_lean) == bits(b.rms_upper_lean) &&
      a.balance_metric.has_value() == b.balance_metric.has_value() &&
      (!a.balance_metric || bits(*a.balance_metric) == bits(*b.balance_metric)) &&
      a.intervals == b.intervals;
  if (same) return ::testing::AssertionSuccess();
  return ::testing::AssertionFailure()
         << a.rms_cog_lean << " " << a.max_curvature << " " << a.intervals << " vs "
         << b.rms_cog_lean << " " << b.max_curvature << " " << b.intervals << " (balance metric "
         << a.balance_metric.value_or(-1.0) << " vs " << b.balance_metric.value_or(-1.0) << ")";
}

struct Case {
  std::string name;
  PointSpec spec;
};

std::vector<Case> cases() {
  std::vector<Case> out;
  const auto add = [&out](std::string name, auto edit) {
    PointSpec spec;
    spec.trial.duration = 6.0;  // 300 intervals: every path, at a tenth of the cost
    edit(spec);
    out.push_back({std::move(name), spec});
  };
  add("sdp_dopri5", [](PointSpec&) {});
  add("sdp_rk4", [](PointSpec& s) { s.trial.integrator = IntegratorKind::rk4; });
  add("sdp_rk4_substeps", [](PointSpec& s) {
    s.trial.integrator = IntegratorKind::rk4;
    s.trial.rk4_substeps = 3;
  });
  add("sdp_exact_slip_external_hip", [](PointSpec& s) {
    s.model.slip_angle = SlipAngleForm::exact;
    s.model.hip_torque = HipTorqueForm::upper_body;
  });
  // [M] study 3's underestimated speed: most trials skid, at different times.
  add("sdp_skidding_dopri5", [](PointSpec& s) {
    s.controller.speed_fraction = 0.9;
    s.trial.duration = 60.0;
  });
  add("sdp_skidding_rk4", [](PointSpec& s) {
    s.controller.speed_fraction = 0.9;
    s.trial.duration = 60.0;
    s.trial.integrator = IntegratorKind::rk4;
  });
  // Noise so large that trials skid in their first intervals, and some fall.
  add("sdp_early_skids", [](PointSpec& s) { s.controller.noise = NoiseAmplitudes::uniform(2.0); });
  add("sdp_delayed_naive", [](PointSpec& s) {
    s.controller.ofc().motor_delay = 0.04;
    s.controller.ofc().sensory_delay = 0.06;
  });
  add("sdp_delayed_predictive_current", [](PointSpec& s) {
    s.controller.ofc().motor_delay = 0.04;
    s.controller.ofc().sensory_delay = 0.06;
    s.controller.ofc().delay_compensation = DelayCompensation::predictive;
    s.controller.ofc().kalman_form = KalmanForm::current;
  });
  add("sdp_common_random_numbers",
      [](PointSpec& s) { s.trial.random_numbers = RandomNumbers::common; });
  add("bdp_dopri5", [](PointSpec& s) {
    s.model.kind = ModelKind::bdp;
    s.controller.noise = NoiseAmplitudes::uniform(0.1944);
  });
  add("bdp_rk4", [](PointSpec& s) {
    s.model.kind = ModelKind::bdp;
    s.controller.noise = NoiseAmplitudes::uniform(0.1944);
    s.trial.integrator = IntegratorKind::rk4;
  });
  // [W]'s delayed PD rider on the SDP, the steering imposed (MODEL.md section 5).
  const auto rider = [](PointSpec& s, RiderSubject subject) {
    s.model.speed = 2.0;
    s.controller.set_kind(ControllerKind::pd_delay);
    s.controller.pd_rider().rider = wang_yi_liu_subject(subject);
  };
  add("pd_rider_dopri5", [&](PointSpec& s) { rider(s, RiderSubject::A); });
  add("pd_rider_rk4", [&](PointSpec& s) {
    rider(s, RiderSubject::C);
    s.trial.integrator = IntegratorKind::rk4;
  });
  add("pd_rider_exact_slip_skidding", [&](PointSpec& s) {
    rider(s, RiderSubject::E);
    s.model.slip_angle = SlipAngleForm::exact;
    s.controller.noise = NoiseAmplitudes::uniform(0.05);
    s.trial.duration = 30.0;
  });
  // The same rider on [W]'s bikebot (MODEL.md section 7), the steering a ramp per interval.
  add("pd_rider_bikebot_dopri5", [&](PointSpec& s) {
    rider(s, RiderSubject::B);
    s.model.kind = ModelKind::bikebot;
  });
  add("pd_rider_bikebot_rk4", [&](PointSpec& s) {
    rider(s, RiderSubject::D);
    s.model.kind = ModelKind::bikebot;
    s.trial.integrator = IntegratorKind::rk4;
    s.trial.duration = 30.0;
  });
  // [W]'s riders fall on the bikebot (docs/DELAYS.md 7.1): trials that skid at different
  // intervals, with the balance metric summed up to each one's end.
  add("pd_rider_bikebot_skidding", [&](PointSpec& s) {
    rider(s, RiderSubject::A);
    s.model.kind = ModelKind::bikebot;
    s.trial.dt = 0.005;
    s.trial.duration = 30.0;
    s.controller.pd_rider().rider.delays.tau3 += 0.1;
    s.controller.pd_rider().rider.delays.tau4 += 0.1;
  });
  add("bdp_delayed_predictive", [](PointSpec& s) {
    s.model.kind = ModelKind::bdp;
    s.controller.noise = NoiseAmplitudes::uniform(0.1944);
    s.controller.ofc().motor_delay = 0.02;
    s.controller.ofc().sensory_delay = 0.04;
    s.controller.ofc().delay_compensation = DelayCompensation::predictive;
  });
  // The third reading (a = T + 1, H = T): its update reaches u_{k-T-1}, the oldest command
  // the issued line holds; a sensory delay alone, then a motor delay alone.
  add("sdp_delayed_from_measurement_sensory", [](PointSpec& s) {
    s.controller.ofc().sensory_delay = 0.1;
    s.controller.ofc().delay_compensation = DelayCompensation::predictive_from_measurement;
  });
  add("bdp_delayed_from_measurement_motor", [](PointSpec& s) {
    s.model.kind = ModelKind::bdp;
    s.controller.noise = NoiseAmplitudes::uniform(0.1944);
    s.controller.ofc().motor_delay = 0.06;
    s.controller.ofc().delay_compensation = DelayCompensation::predictive_from_measurement;
  });
  return out;
}

class BatchedTrial : public ::testing::TestWithParam<Case> {};

TEST_P(BatchedTrial, EveryFieldAtEveryWidthEqualsWidthOneBitForBit) {
  const PreparedPoint point = prepare_point(GetParam().spec);
  ASSERT_TRUE(batched_trials_cover(point));
  // 11 trials: not a multiple of any lane width, so the last batch has idle lanes.
  std::vector<TrialKey> keys;
  for (std::uint64_t trial = 0; trial < 11; ++trial) keys.push_back({7, 3, trial});
  std::vector<TrialResult> alone;
  for (const TrialKey& key : keys) alone.push_back(run_trial(point, key));

  for (const int width : batched_lane_widths()) {
    std::vector<TrialResult> batched(keys.size());
    run_trials_in_lanes(point, keys, batched, width);
    for (std::size_t i = 0; i < keys.size(); ++i)
      EXPECT_TRUE(same_bits(batched[i], alone[i])) << "width " << width << ", trial " << i;
  }
  std::vector<TrialResult> batched(keys.size());
  run_trials(point, keys, batched);
  for (std::size_t i = 0; i < keys.size(); ++i)
    EXPECT_TRUE(same_bits(batched[i], alone[i])) << "run_trials, trial " << i;
}

TEST_P(BatchedTrial, TheTracedTrialIsTheUntracedOneBitForBit) {
  const PreparedPoint point = prepare_point(GetParam().spec);
  std::vector<TraceSample> trace;
  for (std::uint64_t trial = 0; trial < 3; ++trial) {
    const TrialResult traced = run_trial_traced(point, {7, 3, trial}, trace);
    EXPECT_TRUE(same_bits(traced, run_trial(point, {7, 3, trial}))) << "trial " << trial;
    // One sample at the start and one after each interval the trial ran.
    ASSERT_EQ(trace.size(), static_cast<std::size_t>(traced.intervals) + 1) << "trial " << trial;
    EXPECT_EQ(trace.front().time, 0.0);
    EXPECT_EQ(bits(trace.back().time),
              bits(traced.intervals * GetParam().spec.trial.control_interval()));
  }
}

INSTANTIATE_TEST_SUITE_P(Points, BatchedTrial, ::testing::ValuesIn(cases()),
                         [](const auto& info) { return info.param.name; });

TEST(BatchedTrial, TheCasesIncludeSkidsAtDifferentIntervalsAndFullTrials) {
  // Lanes are refilled as their trials end: the cases above must exercise it.
  for (const Case& c : cases()) {
    if (c.name != "sdp_skidding_dopri5" && c.name != "sdp_early_skids" &&
        c.name != "pd_rider_exact_slip_skidding" && c.name != "pd_rider_bikebot_skidding")
      continue;
    const PreparedPoint point = prepare_point(c.spec);
    std::vector<TrialKey> keys;
    for (std::uint64_t trial = 0; trial < 11; ++trial) keys.push_back({7, 3, trial});
    std::vector<TrialResult> results(keys.size());
    run_trials(point, keys, results);
    int skids = 0;
    std::vector<int> lengths;
    for (const TrialResult& r : results) {
      skids += r.skid;
      lengths.push_back(r.intervals);
    }
    EXPECT_GT(skids, 0) << c.name;
    std::sort(lengths.begin(), lengths.end());
    EXPECT_NE(lengths.front(), lengths.back()) << c.name;
  }
}

TEST(BatchedTrial, OnlyTheBikebotsTrialsHaveABalanceMetric) {
  // [W]'s BM is (11)'s, the bikebot's: present in its trials (and positive, a mean of |F|),
  // absent (not 0) on the SDP and the BDP, in both loops.
  for (const Case& c : cases()) {
    const PreparedPoint point = prepare_point(c.spec);
    const std::vector<TrialKey> keys{{7, 3, 0}, {7, 3, 1}};
    std::vector<TrialResult> batched(keys.size());
    run_trials(point, keys, batched);
    for (std::size_t i = 0; i < keys.size(); ++i) {
      const TrialResult alone = run_trial(point, keys[i]);
      const bool bikebot = c.spec.model.kind == ModelKind::bikebot;
      EXPECT_EQ(alone.balance_metric.has_value(), bikebot) << c.name;
      EXPECT_EQ(batched[i].balance_metric.has_value(), bikebot) << c.name;
      if (bikebot) {
        EXPECT_GT(*alone.balance_metric, 0.0) << c.name;
      }
    }
  }
}

TEST(BatchedTrial, ATrialsResultDoesNotDependOnItsBatchMates) {
  PointSpec spec;
  spec.trial.duration = 6.0;
  spec.controller.speed_fraction = 0.9;
  const PreparedPoint point = prepare_point(spec);
  const std::vector<TrialKey> alone{{1, 0, 5}};
  const std::vector<TrialKey> mixed{{1, 0, 9}, {1, 0, 5}, {1, 0, 2}, {1, 0, 1}, {1, 0, 0}};
  std::vector<TrialResult> a(1), b(mixed.size());
  run_trials(point, alone, a);
  run_trials(point, mixed, b);
  EXPECT_TRUE(same_bits(b[1], a[0]));
}

// The lanes' products and norm against Eigen's, on random inputs.
TEST(LaneAlgebra, ProductsAndNormEqualEigensBitForBit) {
  ASSERT_TRUE(eigen_order_known());
  std::mt19937_64 generator(13);
  std::normal_distribution<double> normal;
  for (int round = 0; round < 2000; ++round) {
    Eigen::Matrix<double, 6, 6> a;
    Eigen::Matrix<double, 6, 2> b;
    Eigen::Matrix<double, 2, 6> k;
    State x;
    Input u;
    for (double& v : a.reshaped()) v = normal(generator);
    for (double& v : b.reshaped()) v = normal(generator);
    for (double& v : k.reshaped()) v = normal(generator);
    for (double& v : x.reshaped()) v = normal(generator);
    for (double& v : u.reshaped()) v = normal(generator);
    LaneState<NativeBatch> xl;
    LaneInput<NativeBatch> ul;
    for (int i = 0; i < 6; ++i) xl[i] = NativeBatch(x(i));
    for (int i = 0; i < 2; ++i) ul[i] = NativeBatch(u(i));

    const State expected = a * x + b * u;
    const auto ax = lane_product(LaneMatrix<NativeBatch, 6, 6>(a), xl);
    const auto bu = lane_product(LaneMatrix<NativeBatch, 6, 2>(b), ul);
    const Input command = -k * x;
    const auto kx = lane_product(LaneMatrix<NativeBatch, 2, 6>(-k), xl);
    for (int i = 0; i < 6; ++i) {
      const double sum = (ax[i] + bu[i]).get(0);
      ASSERT_EQ(bits(sum), bits(expected(i))) << "row " << i;
    }
    for (int i = 0; i < 2; ++i) ASSERT_EQ(bits(kx[i].get(0)), bits(command(i)));
    ASSERT_EQ(bits(lane_squared_norm(xl).get(0)), bits(x.squaredNorm()));
  }
}

// The SDP's trigonometric values in lanes against the model's (sdp_trig on doubles), lane by
// lane, on states whose angles need no reduction, need one (up to 3 rad), or mix both in one
// batch; a lane that is not wanted gets the zero state's values.
TEST(SdpLanes, CacheEqualsTheModelsInEveryWantedLane) {
  for (const SlipAngleForm slip : {SlipAngleForm::linear, SlipAngleForm::exact}) {
    ModelSpec model;
    model.slip_angle = slip;
    const SdpPlant plant(model);
    const SdpLanes<NativeBatch> lanes(plant);
    std::mt19937_64 generator(17);
    for (const double spread : {0.05, 0.7, 3.0}) {
      std::uniform_real_distribution<double> angle(-spread, spread);
      for (int round = 0; round < 2000; ++round) {
        LaneState<NativeBatch> x;
        std::array<State, lane_width<NativeBatch>> states;
        for (State& state : states)
          for (double& v : state.reshaped()) v = angle(generator);
        for (int i = 0; i < 6; ++i) {
          typename Lanes<NativeBatch>::Array values;
          for (std::size_t lane = 0; lane < values.size(); ++lane) values[lane] = states[lane](i);
          x[static_cast<std::size_t>(i)] = Lanes<NativeBatch>::from_array(values);
        }
        ActiveLanes<NativeBatch> wanted{};
        for (auto&& w : wanted) w = generator() % 4 != 0;
        const auto cache = lanes.cache(x, wanted);
        for (int lane = 0; lane < lane_width<NativeBatch>; ++lane) {
          const auto expected = sdp_trig<double>(
              plant.constants(),
              wanted[static_cast<std::size_t>(lane)] ? states[lane] : State::Zero());
          const auto actual = SdpLanes<NativeBatch>::lane_cache(cache, lane);
          for (const auto member :
               {&SdpTrig<double>::sin1, &SdpTrig<double>::cos1, &SdpTrig<double>::sin2,
                &SdpTrig<double>::cos2, &SdpTrig<double>::cos_slip, &SdpTrig<double>::tan_delta})
            ASSERT_EQ(bits(actual.*member), bits(expected.*member))
                << "lane " << lane << ", spread " << spread;
        }
      }
    }
  }
}

// The BDP's rates in lanes against Eigen's A x + B z, lane by lane: on ordinary states, whose
// first three rates are taken as the velocities, and on states with a velocity of exactly +0
// or -0, an infinity or a NaN in some lane, where they are not.
TEST(BdpLanes, RatesEqualEigensAxPlusBzInEveryLane) {
  ModelSpec model;
  model.kind = ModelKind::bdp;
  const BdpPlant plant(model);
  const BdpLanes<NativeBatch> lanes(plant);
  constexpr int width = lane_width<NativeBatch>;
  std::mt19937_64 generator(23);
  std::uniform_real_distribution<double> value(-2.0, 2.0);
  const std::array<double, 5> odd_values = {0.0, -0.0, HUGE_VAL, -HUGE_VAL, std::nan("")};
  for (int round = 0; round < 4000; ++round) {
    std::array<State, width> states;
    std::array<Input, width> inputs;
    for (int lane = 0; lane < width; ++lane) {
      for (double& v : states[lane].reshaped()) v = value(generator);
      for (double& v : inputs[lane].reshaped()) v = value(generator);
      // Half the rounds put an odd value into one entry of one lane.
      if (round % 2 == 1 && lane == round % width) {
        const double odd = odd_values[generator() % odd_values.size()];
        const auto entry = static_cast<int>(generator() % 8);
        if (entry < 6) {
          states[lane](entry) = odd;
        } else {
          inputs[lane](entry - 6) = odd;
        }
      }
    }
    LaneState<NativeBatch> x;
    LaneInput<NativeBatch> z;
    for (int i = 0; i < 6; ++i) {
      typename Lanes<NativeBatch>::Array values;
      for (int lane = 0; lane < width; ++lane) values[lane] = states[lane](i);
      x[static_cast<std::size_t>(i)] = Lanes<NativeBatch>::from_array(values);
    }
    for (int i = 0; i < 2; ++i) {
      typename Lanes<NativeBatch>::Array values;
      for (int lane = 0; lane < width; ++lane) values[lane] = inputs[lane](i);
      z[static_cast<std::size_t>(i)] = Lanes<NativeBatch>::from_array(values);
    }
    const LaneState<NativeBatch> rate = lanes.derivative(x, z, BdpLanes<NativeBatch>::Cache{});
    for (int lane = 0; lane < width; ++lane) {
      const State expected = plant.A() * states[lane] + plant.B() * inputs[lane];
      for (int i = 0; i < 6; ++i)
        ASSERT_EQ(bits(Lanes<NativeBatch>::to_array(rate[static_cast<std::size_t>(i)])[lane]),
                  bits(expected(i)))
            << "round " << round << ", lane " << lane << ", rate " << i;
    }
  }
}

}  // namespace
}  // namespace bikeofc::core
