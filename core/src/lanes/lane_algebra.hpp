#pragma once
// States, inputs and the fixed-size matrix-vector products of the trial, one lane per trial.
// The products sum in the order of Eigen's fixed-size products in the portable build (SSE2, no
// FMA: a lazy coefficient-based product whose packet path sums each row from the first column
// on, one multiply and one add per column), the order the golden trials were recorded in
// (docs/ARCHITECTURE.md, "Bit identity", rule 2; LaneAlgebra.ProductsAndNormEqualEigensBitForBit
// checks it on random inputs). eigen_order_known() says whether this build is that one.

#include <Eigen/Core>
#include <array>

#include "lanes.hpp"

namespace bikeofc::core {

template <typename V>
using LaneState = std::array<V, 6>;
template <typename V>
using LaneInput = std::array<V, 2>;
/// Which lanes' values are wanted (a lane that waits or runs no trial is not).
template <typename V>
using ActiveLanes = std::array<bool, lane_width<V>>;

/// Whether Eigen's fixed-size products and norms in this build sum in the order that
/// lane_product() and lane_squared_norm() reproduce: 2-double packets, no fused multiply-add.
constexpr bool eigen_order_known() {
#ifdef __FMA__
  return false;
#else
  return Eigen::internal::packet_traits<double>::Vectorizable &&
         Eigen::internal::packet_traits<double>::size == 2;
#endif
}

/// A fixed-size matrix with each entry broadcast to every lane, once, for lane_product.
template <typename V, int Rows, int Cols>
struct LaneMatrix {
  explicit LaneMatrix(const Eigen::Matrix<double, Rows, Cols>& m) {
    for (int i = 0; i < Rows; ++i)
      for (int k = 0; k < Cols; ++k) entries[static_cast<std::size_t>(i * Cols + k)] = V(m(i, k));
  }
  const V& operator()(int i, int k) const {
    return entries[static_cast<std::size_t>(i * Cols + k)];
  }
  std::array<V, static_cast<std::size_t>(Rows* Cols)> entries;
};

/// Row i of m v, each lane as that row of Eigen's m * v of the lane's vector.
template <typename V, int Rows, int Cols>
V lane_product_row(const LaneMatrix<V, Rows, Cols>& m,
                   const std::array<V, static_cast<std::size_t>(Cols)>& v, int i) {
  V sum = m(i, 0) * v[0];
  for (int k = 1; k < Cols; ++k) sum = m(i, k) * v[static_cast<std::size_t>(k)] + sum;
  return sum;
}

/// m v, each lane as Eigen's m * v of the lane's vector.
template <typename V, int Rows, int Cols>
std::array<V, Rows> lane_product(const LaneMatrix<V, Rows, Cols>& m,
                                 const std::array<V, static_cast<std::size_t>(Cols)>& v) {
  std::array<V, Rows> out;
  for (int i = 0; i < Rows; ++i) out[static_cast<std::size_t>(i)] = lane_product_row(m, v, i);
  return out;
}

/// The squared norm of a 6-vector as Eigen's squaredNorm(): two packets of lanes summed as a
/// tree, then the packet's two halves.
template <typename V>
V lane_squared_norm(const LaneState<V>& v) {
  const auto sq = [&v](int i) {
    return v[static_cast<std::size_t>(i)] * v[static_cast<std::size_t>(i)];
  };
  return (sq(0) + (sq(2) + sq(4))) + (sq(1) + (sq(3) + sq(5)));
}

/// Sets lane `lane` of v to `value`.
inline void set_lane(double& v, int, double value) { v = value; }
template <typename A>
void set_lane(xsimd::batch<double, A>& v, int lane, double value) {
  auto a = Lanes<xsimd::batch<double, A>>::to_array(v);
  a[static_cast<std::size_t>(lane)] = value;
  v = Lanes<xsimd::batch<double, A>>::from_array(a);
}
template <typename V, std::size_t N, typename Vector>
void set_lane(std::array<V, N>& v, int lane, const Vector& value) {
  for (std::size_t i = 0; i < N; ++i) set_lane(v[i], lane, value(static_cast<int>(i)));
}

}  // namespace bikeofc::core
