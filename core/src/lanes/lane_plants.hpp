#pragma once
// The simulated plants of a trial, one trial per lane of the lane type V (lanes.hpp; V = double
// is one trial), as concrete types (no virtual dispatch in the trial loop): each gives
// x' = f(x, z) (the trigonometric values by the product's own functions, lane_math.hpp), the
// path curvature and the combined CoG lean angle, from the constants of plant.hpp. Each also
// has a Cache: what f, the curvature and the lean angle of one state have in common (the SDP's
// trigonometric values), so that the trial loop computes it once per state.

#include "../plant.hpp"
#include "lane_algebra.hpp"

namespace bikeofc::core {

/// The angles x[0..2] (delta, phi1, phi2) of the wanted lanes, zero in the others: so that an
/// idle lane's leftovers never reach the library fallback of lane_math.hpp (its values are
/// discarded).
template <typename V>
std::array<V, 3> wanted_angles(const LaneState<V>& x, const ActiveLanes<V>& wanted) {
  const auto take = Lanes<V>::mask(wanted);
  return {lane_select(take, x[0], V(0.0)), lane_select(take, x[1], V(0.0)),
          lane_select(take, x[2], V(0.0))};
}

/// The SDP (MODEL.md section 1).
template <typename V>
class SdpLanes {
 public:
  using Cache = SdpTrig<V>;
  explicit SdpLanes(const SdpPlant& plant) : plant_(plant) {}

  const SdpConstants& constants() const { return plant_.constants(); }

  /// The trigonometric values of the wanted lanes (the others' are those of the zero state,
  /// so that an idle lane's leftovers never reach the library fallback of lane_math.hpp).
  Cache cache(const LaneState<V>& x, const ActiveLanes<V>& wanted) const {
    const auto angle = wanted_angles(x, wanted);
    return sdp_trig_of_angles<V>(plant_.constants(), angle[0], angle[1], angle[2]);
  }
  LaneState<V> derivative(const LaneState<V>& x, const LaneInput<V>& z, const Cache& c) const {
    LaneState<V> rate;
    sdp_rates<V>(plant_.constants(), x, z, c, rate);
    return rate;
  }
  /// f(x, z) in the wanted lanes (the others' values are to be discarded).
  LaneState<V> derivative(const LaneState<V>& x, const LaneInput<V>& z,
                          const ActiveLanes<V>& wanted) const {
    return derivative(x, z, cache(x, wanted));
  }

  /// The path curvature and the combined CoG lean of every lane (`c` the lanes' cache of x).
  V curvature(const LaneState<V>&, const Cache& c, const ActiveLanes<V>&) const {
    return sdp_curvature(plant_.constants(), c);
  }
  V cog_lean(const LaneState<V>&, const Cache& c, const ActiveLanes<V>&) const {
    return plant_.constants().cog.lean(c.sin1, c.cos1, c.sin2, c.cos2);
  }

  /// Lane `lane` of the cache.
  static SdpTrig<double> lane_cache(const Cache& c, int lane) {
    const auto at = [lane](const V& v) {
      return Lanes<V>::to_array(v)[static_cast<std::size_t>(lane)];
    };
    return {at(c.sin1), at(c.cos1), at(c.sin2), at(c.cos2), at(c.cos_slip), at(c.tan_delta)};
  }
  /// Sets lane `lane` of the cache to that of the state x0 (a trial's start).
  void start_lane(Cache& c, int lane, const State& x0) const {
    const SdpTrig<double> value = sdp_trig<double>(plant_.constants(), x0);
    set_lane(c.sin1, lane, value.sin1);
    set_lane(c.cos1, lane, value.cos1);
    set_lane(c.sin2, lane, value.sin2);
    set_lane(c.cos2, lane, value.cos2);
    set_lane(c.cos_slip, lane, value.cos_slip);
    set_lane(c.tan_delta, lane, value.tan_delta);
  }

 private:
  const SdpPlant& plant_;
};

/// The SDP with its steering angle imposed ([W]'s rider, MODEL.md section 5): x[0] holds the
/// steering angle set by the controller for the interval, which the plant leaves unchanged
/// (delta' = delta'' = 0 over the interval); the lean equations see it through alpha(delta),
/// their only dependence on the steering. x[3] is not used by the dynamics; it keeps the
/// imposed steering's mean rate of change since the last interval for the record.
template <typename V>
class SdpImposedSteerLanes : public SdpLanes<V> {
 public:
  using Cache = typename SdpLanes<V>::Cache;
  explicit SdpImposedSteerLanes(const SdpPlant& plant) : SdpLanes<V>(plant) {}

  LaneState<V> derivative(const LaneState<V>& x, const LaneInput<V>& z, const Cache& c) const {
    LaneState<V> rate = SdpLanes<V>::derivative(x, z, c);
    rate[0] = V(0.0);
    rate[3] = V(0.0);
    return rate;
  }
  LaneState<V> derivative(const LaneState<V>& x, const LaneInput<V>& z,
                          const ActiveLanes<V>& wanted) const {
    return derivative(x, z, this->cache(x, wanted));
  }
  /// Imposes the steering angle `delta` for the next `interval` on x and its cache (two
  /// trigonometric calls, not six: the same as sdp_trig's, so the same bits), a step, in every
  /// lane (the wanted lanes' trigonometry; the others' that of a zero angle).
  void impose_steering(LaneState<V>& x, Cache& c, const V& delta, double interval,
                       const ActiveLanes<V>& wanted) const {
    x[3] = (delta - x[0]) / interval;
    x[0] = delta;
    const V angle = lane_select(Lanes<V>::mask(wanted), delta, V(0.0));
    c.tan_delta = lane_tan(angle);
    c.cos_slip = lane_cos(sdp_slip_angle(this->constants(), angle, c.tan_delta));
  }
};

/// [W]'s rider on their bikebot (BikebotImposedSteerPlant): the steering a ramp per interval,
/// x[3] its rate.
template <typename V>
class BikebotImposedSteerLanes {
 public:
  struct Cache {};  // the trigonometric values are the model's own
  explicit BikebotImposedSteerLanes(const BikebotImposedSteerPlant& plant) : plant_(plant) {}

  Cache cache(const LaneState<V>&, const ActiveLanes<V>&) const { return {}; }
  LaneState<V> derivative(const LaneState<V>& x, const LaneInput<V>& z, const Cache&) const {
    LaneState<V> rate;
    bikebot_imposed_steer_rates<V>(plant_.constants(), x, z, rate);
    return rate;
  }
  /// f(x, z) in the wanted lanes (the others' angles zero, so that an idle lane's leftovers
  /// never reach the library fallback of lane_math.hpp; their values are discarded).
  LaneState<V> derivative(const LaneState<V>& x, const LaneInput<V>& z,
                          const ActiveLanes<V>& wanted) const {
    const auto angle = wanted_angles(x, wanted);
    LaneState<V> masked = x;
    for (std::size_t i = 0; i < 3; ++i) masked[i] = angle[i];
    return derivative(masked, z, Cache{});
  }
  /// Sets the steering rate that takes delta from x[0] to `delta` over `interval`, in every
  /// lane.
  void impose_steering(LaneState<V>& x, Cache&, const V& delta, double interval,
                       const ActiveLanes<V>&) const {
    x[3] = (delta - x[0]) / interval;
  }
  V curvature(const LaneState<V>& x, const Cache&, const ActiveLanes<V>& wanted) const {
    const auto angle = wanted_angles(x, wanted);
    return bikebot_curvature(plant_.constants(), angle[0], angle[1]);
  }
  V cog_lean(const LaneState<V>& x, const Cache&, const ActiveLanes<V>& wanted) const {
    const auto angle = wanted_angles(x, wanted);
    return plant_.cog().lean(angle[1], angle[2]);
  }
  /// [W]'s net balancing torque F of (11) (balance_metric.hpp) in the wanted lanes (the
  /// others' angles zero): only this plant has one, so only its trials have a BM.
  V balance_torque(const LaneState<V>& x, const ActiveLanes<V>& wanted) const {
    const auto angle = wanted_angles(x, wanted);
    LaneState<V> masked = x;
    for (std::size_t i = 0; i < 3; ++i) masked[i] = angle[i];
    return balance_torque_of_state<V>(plant_.constants(), masked);
  }

  void start_lane(Cache&, int, const State&) const {}

 private:
  const BikebotImposedSteerPlant& plant_;
};

/// The BDP (MODEL.md section 2): x' = A x + B z, each row summed as Eigen's A x + B z.
template <typename V>
class BdpLanes {
 public:
  struct Cache {};  // the linear plant shares nothing between f and the outputs
  explicit BdpLanes(const BdpPlant& plant)
      : plant_(plant), A_(plant.A()), B_(plant.B()), kinematic_rows_(has_kinematic_rows(plant)) {}

  Cache cache(const LaneState<V>&, const ActiveLanes<V>&) const { return {}; }
  LaneState<V> derivative(const LaneState<V>& x, const LaneInput<V>& z,
                          const ActiveLanes<V>&) const {
    return derivative(x, z, Cache{});
  }
  LaneState<V> derivative(const LaneState<V>& x, const LaneInput<V>& z, const Cache&) const {
    if (kinematic_rows_ && rates_are_velocities(x, z)) {
      LaneState<V> rate;
      for (int i = 0; i < 3; ++i) rate[i] = x[i + 3];
      for (int i = 3; i < 6; ++i) rate[i] = lane_product_row(A_, x, i) + lane_product_row(B_, z, i);
      return rate;
    }
    const LaneState<V> free = lane_product(A_, x);
    const LaneState<V> forced = lane_product(B_, z);
    LaneState<V> rate;
    for (int i = 0; i < 6; ++i) rate[i] = free[i] + forced[i];
    return rate;
  }

  /// The path curvature and the combined CoG lean of the wanted lanes (the others' are those
  /// of the zero state).
  V curvature(const LaneState<V>& x, const Cache&, const ActiveLanes<V>& wanted) const {
    const auto angle = wanted_angles(x, wanted);
    return bdp_curvature(plant_.model(), angle[0], angle[1]);
  }
  V cog_lean(const LaneState<V>& x, const Cache&, const ActiveLanes<V>& wanted) const {
    const auto angle = wanted_angles(x, wanted);
    return plant_.cog().lean(angle[1], angle[2]);
  }

  void start_lane(Cache&, int, const State&) const {}

 private:
  // The first three rows of x' = A x + B z say q' = v: in A, a 1 on v's column and zeros, in
  // B zeros (the linearised bicycle's kinematics).
  static bool has_kinematic_rows(const BdpPlant& plant) {
    for (int i = 0; i < 3; ++i) {
      for (int k = 0; k < 6; ++k)
        if (plant.A()(i, k) != (k == i + 3 ? 1.0 : 0.0)) return false;
      if (plant.B()(i, 0) != 0.0 || plant.B()(i, 1) != 0.0) return false;
    }
    return true;
  }
  // Whether, in every lane, the full sums of those rows are the velocities to the last bit:
  // with every x and z finite each zero coefficient contributes a zero, and a zero added to
  // the nonzero velocity leaves it as it is. (A velocity of exactly zero could come out as
  // -0 or +0 depending on the zeros' signs, a non-finite entry as NaN: the full sums then.)
  // A sum of all entries is finite only if each is.
  static bool rates_are_velocities(const LaneState<V>& x, const LaneInput<V>& z) {
    V sum = z[0] + z[1];
    for (int i = 0; i < 6; ++i) sum = sum + x[i];
    return lane_all((lane_abs(sum) <= 0x1.fffffffffffffp+1023) & (x[3] != 0.0) & (x[4] != 0.0) &
                    (x[5] != 0.0));
  }
  const BdpPlant& plant_;
  LaneMatrix<V, 6, 6> A_;
  LaneMatrix<V, 6, 2> B_;
  bool kinematic_rows_;
};

}  // namespace bikeofc::core
