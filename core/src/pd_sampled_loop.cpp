// The PD rider's sampled loop (pd_sampled_loop.hpp).

#include "pd_sampled_loop.hpp"

#include <vector>

#include "bikeofc/core/check.hpp"
#include "bikeofc/core/controller_spec.hpp"

namespace bikeofc::core {

Eigen::MatrixXd pd_sampled_loop(const PdSampledPlant& plant,
                                const std::array<Eigen::Matrix<double, 2, 4>, 5>& gains,
                                const std::array<double, 5>& delays, double h) {
  const Eigen::Index base = plant.Phi.rows();
  BIKEOFC_CHECK(base >= 4 && plant.Phi.cols() == base && plant.Gamma.rows() == base &&
                    plant.Gamma.cols() == 2,
                "pd_sampled_loop: Phi must be square, at least 4 x 4, and Gamma its rows x 2");
  // Each feedback path feeds one input (a row of its gain) with one scalar signal c X, so
  // its delay line needs that scalar only: n_i numbers rather than n_i lean states. This
  // keeps the matrix about a third smaller than (X_k, ..., X_{k-N}) (the eigenvalue solve,
  // cubic in the size, is what a stability map spends its time on).
  struct Channel {
    int input;                      // 0: steering angle, 1: hip torque
    Eigen::Matrix<double, 1, 4> c;  // the signal, c X
    int age;                        // its delay in intervals
    Eigen::Index offset;            // where its line starts (ages 1..age) in the state
  };
  std::vector<Channel> channels;
  Eigen::Index n = base;
  for (std::size_t t = 0; t < delays.size(); ++t) {
    for (int input = 0; input < 2; ++input) {
      if (gains[t].row(input).isZero(0.0)) continue;
      const int age = delay_intervals(delays[t], h);
      channels.push_back({input, gains[t].row(input), age, n});
      n += age;
    }
  }
  Eigen::MatrixXd loop = Eigen::MatrixXd::Zero(n, n);
  loop.topLeftCorner(base, base) = plant.Phi;
  for (const Channel& channel : channels) {
    const Eigen::VectorXd b = plant.Gamma.col(channel.input);
    if (channel.age == 0) {
      loop.topLeftCorner(base, 4) += b * channel.c;  // s_{k+1} += b c X_k
      continue;
    }
    loop.block(0, channel.offset + channel.age - 1, base, 1) +=
        b;                                            // the signal from age intervals ago
    loop.block(channel.offset, 0, 1, 4) = channel.c;  // the line's newest entry: c X_k
    for (int a = 2; a <= channel.age; ++a)
      loop(channel.offset + a - 1, channel.offset + a - 2) = 1.0;  // shift
  }
  return loop;
}

}  // namespace bikeofc::core
