#pragma once
// The product's own sin, cos, tan (on both lane types of lanes.hpp) and log, exp (on doubles),
// so that a trial's bits depend on this code alone and not on which variant the C library
// picks at run time (glibc has FMA and non-FMA versions of each, chosen by the CPU, that
// may differ in the last bit), nor on the lane width: written once over the lane type V, with
// only +, -, *, /, comparisons and selects (docs/ARCHITECTURE.md, "Bit identity").
//
// The algorithms and coefficients are those of FreeBSD's msun (Sun's fdlibm): Cody-Waite
// argument reduction by pi/2 in three parts and a tail, the minimax kernels __kernel_sin and
// __kernel_cos on [-pi/4, pi/4], __kernel_tan's polynomial on [-0.67, 0.67] (beyond, tan as sin /
// cos), and e_log.c, e_exp.c. Largest errors measured on 1.2 million arguments with |x| <= 1e5
// (tests/core/lane_math_test.cpp): 0.77 ulp for sin and cos, 2.05 ulp for tan; log and exp below
// 0.9 ulp.
//
// Range: the reduction is exact enough for |x| <= lane_trig_reduction_limit; beyond it (and
// for infinities) a lane falls back to the C library's function. A trial's angles are far
// smaller (a bicycle that leans by pi/2 has fallen).

#include <bit>
#include <cmath>
#include <cstdint>
#include <utility>

#include "lanes.hpp"

namespace bikeofc::core {

/// |x| up to which lane_sin, lane_cos and lane_tan reduce the argument themselves.
inline constexpr double lane_trig_reduction_limit = 1e5;

template <typename V>
struct LaneSinCos {
  V sin, cos;
};

namespace lane_math_detail {

// pi/2 in parts (msun's e_rem_pio2.c): pio2_1, pio2_2, pio2_3 with 33 significant bits, so
// that k * pio2_i is exact for |k| < 2^20 (|x| < 1.6e6), and pio2_3t = pi/2 - pio2_1 -
// pio2_2 - pio2_3 to double precision.
inline constexpr double two_over_pi = 0x1.45f306dc9c883p-1;
inline constexpr double pio2_1 = 0x1.921fb544p+0;
inline constexpr double pio2_2 = 0x1.0b4611a6p-34;
inline constexpr double pio2_3 = 0x1.3198a2ep-69;
inline constexpr double pio2_3t = 0x1.b839a252049c1p-104;
// Adding and subtracting 1.5 * 2^52 rounds a double of magnitude below 2^51 to the nearest
// integer (ties to even), with two IEEE additions.
inline constexpr double round_to_integer = 0x1.8p52;
// Below this |x|, x * 2/pi rounds to k = 0: the reduction would leave x as it is (r = x,
// tail = +0, quadrant 0), so lanes that all lie here skip it, with the same bits.
inline constexpr double no_reduction_needed = 0.78;
// Below this |r|, sin r = r and cos r = 1 to the last bit (and sin keeps the sign of zero).
inline constexpr double tiny = 0x1p-27;

// sin(r + tail) on [-pi/4, pi/4], |tail| < ulp(r): msun's __kernel_sin (error below 1 ulp).
template <typename V>
V kernel_sin(const V& r, const V& tail) {
  constexpr double S1 = -1.66666666666666324348e-01, S2 = 8.33333333332248946124e-03,
                   S3 = -1.98412698298579493134e-04, S4 = 2.75573137070700676789e-06,
                   S5 = -2.50507602534068634195e-08, S6 = 1.58969099521155010221e-10;
  const V z = r * r;
  const V w = z * z;
  const V poly = (S2 + z * (S3 + z * S4)) + z * w * (S5 + z * S6);
  const V v = z * r;
  return lane_select(lane_abs(r) < tiny, r, r - ((z * (0.5 * tail - v * poly) - tail) - v * S1));
}

// cos(r + tail) on [-pi/4, pi/4]: msun's __kernel_cos (error below 1 ulp), 1 - r^2/2 split
// so that its rounding error is added back.
template <typename V>
V kernel_cos(const V& r, const V& tail) {
  constexpr double C1 = 4.16666666666666019037e-02, C2 = -1.38888888888741095749e-03,
                   C3 = 2.48015872894767294178e-05, C4 = -2.75573143513906633035e-07,
                   C5 = 2.08757232129817482790e-09, C6 = -1.13596475577881948265e-11;
  const V z = r * r;
  const V w = z * z;
  const V poly = z * (C1 + z * (C2 + z * C3)) + w * w * (C4 + z * (C5 + z * C6));
  const V half_z = 0.5 * z;
  const V one_minus = 1.0 - half_z;
  return one_minus + (((1.0 - one_minus) - half_z) + (z * poly - r * tail));
}

// Below this |x|, tan x by its own polynomial: msun's __kernel_tan for |x| < 0.6744 (error
// below 1 ulp), without a division.
inline constexpr double tan_polynomial_limit = 0.67;

template <typename V>
V kernel_tan(const V& x) {
  constexpr double T0 = 3.33333333333334091986e-01, T1 = 1.33333333333201242699e-01,
                   T2 = 5.39682539762260521377e-02, T3 = 2.18694882948595424599e-02,
                   T4 = 8.86323982359930005737e-03, T5 = 3.59207910759131235356e-03,
                   T6 = 1.45620945432529025516e-03, T7 = 5.88041240820264096874e-04,
                   T8 = 2.46463134818469906812e-04, T9 = 7.81794442939557092300e-05,
                   T10 = 7.14072491382608190305e-05, T11 = -1.85586374855275456654e-05,
                   T12 = 2.59073051863633712884e-05;
  const V z = x * x;
  const V w = z * z;
  // The odd and even terms as two polynomials in x^4, to shorten the chain of operations.
  const V odd = T1 + w * (T3 + w * (T5 + w * (T7 + w * (T9 + w * T11))));
  const V even = z * (T2 + w * (T4 + w * (T6 + w * (T8 + w * (T10 + w * T12)))));
  const V s = z * x;
  const V r = z * (s * (odd + even)) + T0 * s;
  return lane_select(lane_abs(x) < tiny, x, x + r);
}

// x = k pi/2 + r + tail, |r| <= pi/4 (about), tail below an ulp of r: k mod 4 as a double.
template <typename V>
struct Reduced {
  V r, tail;
  V quadrant;
};

// head - k part, rounded, with its rounding error added to `error` (Fast2Sum: exact when
// |head| >= |k part|, and where it is not, head and k part nearly cancel and the difference
// is exact).
template <typename V>
V subtract_part(const V& head, const V& k, double part, V& error) {
  const V w = k * part;
  const V difference = head - w;
  error = error + ((head - difference) - w);
  return difference;
}

template <typename V>
Reduced<V> reduce(const V& x) {
  const V k = (x * two_over_pi + round_to_integer) - round_to_integer;
  // x - k pi/2 = head + error - k pio2_3t after the three exact products; all steps in every
  // lane (the later ones keep the bits that cancellation near a multiple of pi/2 would lose).
  V error(0.0);
  V head = x - k * pio2_1;  // exact
  head = subtract_part(head, k, pio2_2, error);
  head = subtract_part(head, k, pio2_3, error);
  const V tail = k * pio2_3t - error;
  const V r = head - tail;
  // k mod 4 = k - 4 floor(k / 4), floor(k / 4) being k / 4 - 0.375 rounded to the nearest
  // integer (k / 4 is a whole number plus 0, 0.25, 0.5 or 0.75): all exact, and without a
  // floor, which SSE2 lacks.
  const V quarters = ((k * 0.25 - 0.375) + round_to_integer) - round_to_integer;
  const V quadrant = k - 4.0 * quarters;
  return {r, (head - r) - tail, quadrant};
}

// The lanes beyond the reduction's range (or infinite) computed by `fallback` one by one.
template <typename V, typename Fallback>
V outside_range_by_library(const V& x, V result, Fallback fallback) {
  if (!lane_any(lane_abs(x) > lane_trig_reduction_limit)) return result;
  auto values = Lanes<V>::to_array(result);
  const auto arguments = Lanes<V>::to_array(x);
  for (std::size_t i = 0; i < values.size(); ++i)
    if (std::abs(arguments[i]) > lane_trig_reduction_limit) values[i] = fallback(arguments[i]);
  return Lanes<V>::from_array(values);
}

}  // namespace lane_math_detail

namespace lane_math_detail {

inline bool all_within(double x, double limit) { return std::abs(x) <= limit; }
template <typename A>
bool all_within(const xsimd::batch<double, A>& x, double limit) {
  return xsimd::all(xsimd::abs(x) <= xsimd::batch<double, A>(limit));
}

template <typename V>
LaneSinCos<V> reduced_sincos(const V& x) {
  const Reduced<V> reduced = reduce(x);
  const V s = kernel_sin(reduced.r, reduced.tail);
  const V c = kernel_cos(reduced.r, reduced.tail);
  const V& q = reduced.quadrant;
  // sin(r + k pi/2) = sin r, cos r, -sin r, -cos r for k mod 4 = 0, 1, 2, 3; cos likewise
  // shifted by one quadrant.
  const auto odd = (q == 1.0) | (q == 3.0);
  const V sin_r_or_cos_r = lane_select(odd, c, s);
  const V cos_r_or_sin_r = lane_select(odd, s, c);
  V sine = lane_select(q >= 2.0, -sin_r_or_cos_r, sin_r_or_cos_r);
  V cosine = lane_select((q == 1.0) | (q == 2.0), -cos_r_or_sin_r, cos_r_or_sin_r);
  sine = outside_range_by_library(x, sine, [](double v) { return std::sin(v); });
  cosine = outside_range_by_library(x, cosine, [](double v) { return std::cos(v); });
  return {sine, cosine};
}

}  // namespace lane_math_detail

/// sin x and cos x together (one reduction).
template <typename V>
LaneSinCos<V> lane_sincos(const V& x) {
  using namespace lane_math_detail;
  if (all_within(x, no_reduction_needed)) return {kernel_sin(x, V(0.0)), kernel_cos(x, V(0.0))};
  return reduced_sincos(x);
}

template <typename V>
V lane_sin(const V& x) {
  using namespace lane_math_detail;
  if (all_within(x, no_reduction_needed)) return kernel_sin(x, V(0.0));
  return reduced_sincos(x).sin;
}

template <typename V>
V lane_cos(const V& x) {
  using namespace lane_math_detail;
  if (all_within(x, no_reduction_needed)) return kernel_cos(x, V(0.0));
  return reduced_sincos(x).cos;
}

/// tan x: by its polynomial for |x| <= tan_polynomial_limit, else as sin r / cos r, or
/// -cos r / sin r in the odd quadrants (the choice per lane, by the lane's own x).
template <typename V>
V lane_tan(const V& x) {
  using namespace lane_math_detail;
  const V polynomial = kernel_tan(x);
  if (all_within(x, tan_polynomial_limit)) return polynomial;
  const Reduced<V> reduced = reduce(x);
  const V s = kernel_sin(reduced.r, reduced.tail);
  const V c = kernel_cos(reduced.r, reduced.tail);
  const auto odd = (reduced.quadrant == 1.0) | (reduced.quadrant == 3.0);
  V tangent = lane_select(odd, -c, s) / lane_select(odd, s, c);
  tangent = lane_select(lane_abs(x) <= tan_polynomial_limit, polynomial, tangent);
  return outside_range_by_library(x, tangent, [](double v) { return std::tan(v); });
}

namespace lane_math_detail {

// The bits of a lane type's doubles, and back.
inline std::uint64_t bits_of(double v) { return std::bit_cast<std::uint64_t>(v); }
inline double double_of(std::uint64_t b) { return std::bit_cast<double>(b); }
template <typename A>
xsimd::batch<std::uint64_t, A> bits_of(const xsimd::batch<double, A>& v) {
  return xsimd::bitwise_cast<xsimd::batch<std::uint64_t, A>>(v);
}
template <typename A>
xsimd::batch<double, A> double_of(const xsimd::batch<std::uint64_t, A>& b) {
  return xsimd::bitwise_cast<xsimd::batch<double, A>>(b);
}
template <typename V>
using BitsOf = decltype(bits_of(std::declval<V>()));

// A non-negative integer below 2^52 as the double of the same value, exactly: its bits under
// the exponent of 2^52, less 2^52 (no integer conversion, which AVX2 lacks for 64 bits).
template <typename V>
V small_integer_value(const BitsOf<V>& n) {
  return double_of(n | BitsOf<V>(std::uint64_t{0x4330000000000000})) - 0x1p52;
}

// log x for x positive, normal and finite, with `extra_exponent` (an integer) added to the
// power of two taken out: msun's e_log.c (error below 1 ulp), its branches as selects. Its
// 32-bit word arithmetic is done on the 64-bit bits, its integer tests on exact doubles.
template <typename V>
V log_of_normal(const V& x, double extra_exponent) {
  using Bits = BitsOf<V>;
  constexpr double ln2_hi = 0x1.62e42feep-1, ln2_lo = 0x1.a39ef35793c76p-33;
  constexpr double Lg1 = 6.666666666666735130e-01, Lg2 = 3.999999999940941908e-01,
                   Lg3 = 2.857142874366239149e-01, Lg4 = 2.222219843214978396e-01,
                   Lg5 = 1.818357216161805012e-01, Lg6 = 1.531383769920937332e-01,
                   Lg7 = 1.479819860511658591e-01;
  const Bits bits = bits_of(x);
  const Bits biased_exponent = bits >> 52;
  const Bits high = (bits >> 32) & Bits(std::uint64_t{0x000fffff});
  // Normalise x to [sqrt(2)/2, sqrt(2)): 1 + f, with k (one more when the mantissa is above
  // sqrt(2)'s) the power of two taken out.
  const Bits above = (high + Bits(std::uint64_t{0x95f64})) & Bits(std::uint64_t{0x100000});
  const Bits normalised = ((high | (above ^ Bits(std::uint64_t{0x3ff00000}))) << 32) |
                          (bits & Bits(std::uint64_t{0xffffffff}));
  const V f = double_of(normalised) - 1.0;
  const V dk =
      ((small_integer_value<V>(biased_exponent) - 1023.0) + small_integer_value<V>(above >> 20)) +
      extra_exponent;
  const V mantissa_high = small_integer_value<V>(high);

  // -2^-20 <= f < 2^-20 (e_log.c's (0x000fffff & (2 + high)) < 3).
  const auto near_one = (mantissa_high >= 0xffffe) | (mantissa_high == 0.0);

  const V s = f / (2.0 + f);
  const V z = s * s;
  const V w = z * z;
  const V t1 = w * (Lg2 + w * (Lg4 + w * Lg6));
  const V t2 = z * (Lg1 + w * (Lg3 + w * (Lg5 + w * Lg7)));
  const V R = t2 + t1;
  // e_log.c's two forms (with dk = 0 its k = 0 forms: the same values), both computed and one
  // chosen by a mask: the choice depends on x's leading bits, which for the polar method's
  // random s a branch would mispredict half the time. e_log.c's test
  // ((high - 0x6147a) | (0x6b851 - high)) > 0 is 0x6147a <= high <= 0x6b851.
  const V hfsq = 0.5 * f * f;
  const V with_square = dk * ln2_hi - ((hfsq - (s * (hfsq + R) + dk * ln2_lo)) - f);
  const V without = dk * ln2_hi - ((s * (f - R) - dk * ln2_lo) - f);
  const auto take_square = (mantissa_high >= 0x6147a) & (mantissa_high <= 0x6b851);
  const V general = lane_select(take_square, with_square, without);
  if (!lane_any(near_one)) return general;     // (three random x in a million are near one)
  const V at_one = dk * ln2_hi + dk * ln2_lo;  // f == 0 (for k == 0: +0)
  const V near_one_R = f * f * (0.5 - 0.33333333333333333 * f);
  const V near_one_log = dk * ln2_hi - ((near_one_R - dk * ln2_lo) - f);
  return lane_select(near_one, lane_select(f == 0.0, at_one, near_one_log), general);
}

}  // namespace lane_math_detail

/// The natural logarithm: msun's e_log.c (error below 1 ulp). log(0) = -inf, log of a
/// negative number or NaN is NaN, log(inf) = inf.
inline double lane_log(double x) {
  if (!(x > 0.0)) return x == 0.0 ? -HUGE_VAL : std::nan("");
  if (x == HUGE_VAL) return x;
  if (x < 0x1p-1022) return lane_math_detail::log_of_normal(x * 0x1p54, -54.0);  // subnormal
  return lane_math_detail::log_of_normal(x, 0.0);
}

/// log x in lanes for x positive, normal and finite in every lane (as the polar method's s in
/// (0, 1) is): each lane lane_log of its own x, bit for bit.
template <typename V>
V lane_log_of_normal(const V& x) {
  return lane_math_detail::log_of_normal(x, 0.0);
}

namespace lane_math_detail {

// s_atan.c's series: atan r = r - r atan_series(r) on |r| <= 7/16 (s1 + s2 of s_atan.c).
template <typename V>
V atan_series(const V& r) {
  constexpr double AT0 = 3.33333333333329318027e-01, AT1 = -1.99999999998764832476e-01,
                   AT2 = 1.42857142725034663711e-01, AT3 = -1.11111104054623557880e-01,
                   AT4 = 9.09088713343650656196e-02, AT5 = -7.69187620504482999495e-02,
                   AT6 = 6.66107313738753120669e-02, AT7 = -5.83357013379057348645e-02,
                   AT8 = 4.97687799461593236017e-02, AT9 = -3.65315727442169155270e-02,
                   AT10 = 1.62858201153657823623e-02;
  const V z = r * r;
  const V w = z * z;
  const V s1 = z * (AT0 + w * (AT2 + w * (AT4 + w * (AT6 + w * (AT8 + w * AT10)))));
  const V s2 = w * (AT1 + w * (AT3 + w * (AT5 + w * (AT7 + w * AT9))));
  return s1 + s2;
}

// atan x for |x| < 0.4375 (no reduction): x / 1 is x, so s_atan.c's division is left out.
template <typename V>
V atan_unreduced(const V& x) {
  return lane_select(lane_abs(x) < 0x1p-29, x, x - x * atan_series(x));
}

// atan x for |x| < 2^66, not NaN: fdlibm's s_atan.c (error below 1 ulp), its reduction to
// four intervals around atan(0.5), atan(1), atan(1.5) and atan(inf) chosen per lane by
// selects; x / 1 and -1 / |x| keep the divisions alike in every lane.
template <typename V>
V atan_finite(const V& x) {
  constexpr double hi0 = 4.63647609000806093515e-01, hi1 = 7.85398163397448278999e-01,
                   hi2 = 9.82793723247329054082e-01, hi3 = 1.57079632679489655800e+00;
  constexpr double lo0 = 2.26987774529616870924e-17, lo1 = 3.06161699786838301793e-17,
                   lo2 = 1.39033110312309984516e-17, lo3 = 6.12323399573676603587e-17;
  const V a = lane_abs(x);
  const auto small = a < 0.4375;  // no reduction (s_atan.c's id = -1)
  if (lane_all(small)) return atan_unreduced(x);
  const auto first = a < 0.6875;   // id 0: (2|x| - 1) / (2 + |x|)
  const auto second = a < 1.1875;  // id 1: (|x| - 1) / (|x| + 1)
  const auto third = a < 2.4375;   // id 2: (|x| - 1.5) / (1 + 1.5 |x|); beyond, id 3: -1 / |x|
  const V numerator =
      lane_select(small, x,
                  lane_select(first, 2.0 * a - 1.0,
                              lane_select(second, a - 1.0, lane_select(third, a - 1.5, V(-1.0)))));
  const V denominator =
      lane_select(small, V(1.0),
                  lane_select(first, 2.0 + a,
                              lane_select(second, a + 1.0, lane_select(third, 1.0 + 1.5 * a, a))));
  const V r = numerator / denominator;
  const V s = atan_series(r);
  const V unreduced = r - r * s;
  const V hi =
      lane_select(first, V(hi0), lane_select(second, V(hi1), lane_select(third, V(hi2), V(hi3))));
  const V lo =
      lane_select(first, V(lo0), lane_select(second, V(lo1), lane_select(third, V(lo2), V(lo3))));
  const V reduced = hi - ((r * s - lo) - r);
  const V result = lane_select(small, unreduced, lane_select(x < 0.0, -reduced, reduced));
  return lane_select(a < 0x1p-29, x, result);  // atan x = x to the last bit (and -0 stays)
}

}  // namespace lane_math_detail

/// atan x: fdlibm's s_atan.c (error below 1 ulp); +-pi/2 for |x| >= 2^66, NaN for NaN.
template <typename V>
V lane_atan(const V& x) {
  using namespace lane_math_detail;
  constexpr double pi_over_2 = 1.57079632679489655800e+00, lo3 = 6.12323399573676603587e-17;
  const V a = lane_abs(x);
  if (lane_all(a < 0x1p66)) return atan_finite(x);  // (NaN is not below)
  const V finite = atan_finite(lane_select(a < 0x1p66, x, V(0.0)));
  const V huge = lane_select(x < 0.0, V(-pi_over_2 - lo3), V(pi_over_2 + lo3));
  return lane_select(x != x, x + x, lane_select(a < 0x1p66, finite, huge));
}

/// atan2(y, x), the angle of the point (x, y) in [-pi, pi]: fdlibm's e_atan2.c (error below
/// 1 ulp) with its special cases per lane by selects (signed zeros, infinities, NaN as the C
/// library's). fdlibm's shortcut atan2(y, 1) = atan y is not taken: the general path gives
/// atan(|y / 1|) with y's sign, the same value but for |y| > 2^60, where both round to
/// +-pi/2.
template <typename V>
V lane_atan2(const V& y, const V& x) {
  using namespace lane_math_detail;
  constexpr double pi = 3.1415926535897931160e+00, pi_lo = 1.2246467991473531772e-16,
                   pi_over_2 = 1.5707963267948965580e+00, pi_over_4 = 7.8539816339744827900e-01;
  const V ay = lane_abs(y);
  const V ax = lane_abs(x);
  // The sign bits (of zeros too), as exact doubles compared in the doubles' mask type.
  const auto x_negative = small_integer_value<V>(bits_of(x) >> 63) == 1.0;
  const auto y_negative = small_integer_value<V>(bits_of(y) >> 63) == 1.0;
  const auto signed_y = [&](const V& angle) { return lane_select(y_negative, -angle, angle); };

  // The general case: z = atan |y / x|, by the exponents' difference k (e_atan2.c's
  // (iy - ix) >> 20 on the high words, here on their exact values as doubles).
  const V high_y = small_integer_value<V>((bits_of(ay) >> 32));
  const V high_x = small_integer_value<V>((bits_of(ax) >> 32));
  const V word_difference = high_y - high_x;
  const auto y_dominates = word_difference >= 61.0 * 0x1p20;  // k > 60
  const auto x_dominates = word_difference < -60.0 * 0x1p20;  // k < -60
  const auto ordinary = (ay < HUGE_VAL) & (ax < HUGE_VAL) & (ax > 0.0) & (ay > 0.0);
  // Where every lane is finite and not zero, and no lane's quotient is past the ends of the
  // general case, the special cases below select nothing: left out.
  if (lane_all(ordinary & !y_dominates & !(x_dominates & x_negative))) {
    const V z = lane_atan(ay / ax);
    return signed_y(lane_select(x_negative, pi - (z - pi_lo), z));
  }
  const V z = lane_select(y_dominates, V(pi_over_2 + 0.5 * pi_lo),
                          lane_select(x_dominates & x_negative, V(0.0),
                                      lane_atan(lane_select(ordinary, ay / ax, V(1.0)))));
  // Quadrants: x >= 0: +-z; x < 0: +-(pi - (z - pi_lo)); where y dominates, +-z either way.
  const V left = pi - (z - pi_lo);
  V angle = signed_y(lane_select(x_negative & !y_dominates, left, z));

  // y = 0 (and x not NaN): +-0 for x >= +0, +-pi for x <= -0.
  angle = lane_select(ay == 0.0, lane_select(x_negative, signed_y(V(pi)), y), angle);
  // x = 0, y not 0: +-pi/2.
  angle = lane_select((ax == 0.0) & (ay != 0.0), signed_y(V(pi_over_2)), angle);
  // x infinite: +-pi/4, +-3 pi/4 for y infinite, else +-0, +-pi; y infinite, x finite: +-pi/2.
  const V both_infinite = lane_select(x_negative, V(3.0 * pi_over_4), V(pi_over_4));
  const V x_infinite = lane_select(x_negative, V(pi), V(0.0));
  angle = lane_select((ax == HUGE_VAL) & (ay != 0.0),
                      signed_y(lane_select(ay == HUGE_VAL, both_infinite, x_infinite)), angle);
  angle = lane_select((ay == HUGE_VAL) & (ax < HUGE_VAL), signed_y(V(pi_over_2)), angle);
  return lane_select((x != x) | (y != y), x + y, angle);
}

/// e^x for |x| <= 700: msun's e_exp.c (error below 1 ulp), on both lane types; outside that
/// range a lane's result is that of the C library.
template <typename V>
V lane_exp(const V& x) {
  using namespace lane_math_detail;
  constexpr double ln2_hi = 0x1.62e42feep-1, ln2_lo = 0x1.a39ef35793c76p-33,
                   inverse_ln2 = 0x1.71547652b82fep+0;
  constexpr double P1 = 1.66666666666666019037e-01, P2 = -2.77777777770155933842e-03,
                   P3 = 6.61375632143793436117e-05, P4 = -1.65339022054652515390e-06,
                   P5 = 4.13813679705723846039e-08;
  constexpr double limit = 700.0;
  const auto within = lane_abs(x) <= limit;
  const V in_range = lane_select(within, x, V(0.0));
  // x = k ln2 + r, |r| <= ln2 / 2; k ln2_hi is exact (ln2_hi has 32 significant bits).
  const V k = (in_range * inverse_ln2 + round_to_integer) - round_to_integer;
  const V hi = in_range - k * ln2_hi;
  const V lo = k * ln2_lo;
  const V r = hi - lo;
  const V t = r * r;
  const V c = r - t * (P1 + t * (P2 + t * (P3 + t * (P4 + t * P5))));
  const V y = 1.0 - ((lo - (r * c) / (2.0 - c)) - hi);
  // y 2^k in two exact steps, so that neither factor overflows nor is subnormal: y 2^k is a
  // normal double for |x| <= 700, so any such split gives its exact value. 2^e from e's
  // value: the integer e + 1023 is the mantissa of 2^52 + e + 1023, shifted to the exponent.
  const V half = (k * 0.5 + round_to_integer) - round_to_integer;
  const auto power = [](const V& e) {
    return double_of((bits_of((e + 1023.0) + 0x1p52) - bits_of(V(0x1p52))) << 52);
  };
  const V result = y * power(half) * power(k - half);
  if (lane_any(!within)) {
    auto values = Lanes<V>::to_array(result);
    const auto arguments = Lanes<V>::to_array(x);
    for (std::size_t i = 0; i < values.size(); ++i)
      if (!(std::abs(arguments[i]) <= limit)) values[i] = std::exp(arguments[i]);
    return Lanes<V>::from_array(values);
  }
  return result;
}

}  // namespace bikeofc::core
