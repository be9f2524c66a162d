#pragma once
// Fixed-capacity delay lines for the sensorimotor delays of the trial (MODEL.md section 5):
// no allocation, no dynamic sizes, so the trial loop stays allocation-free.

#include <array>
#include <cassert>

namespace bikeofc::core {

/// A delay of `delay()` steps, 0 <= delay <= Capacity, with the history it needs to serve
/// values by age. Each step() pushes the newest value and returns the one pushed `delay`
/// steps earlier (the value itself when delay = 0, as a plain copy: a zero delay changes no
/// bit). Before `delay` values have been pushed, the line returns its initial value, the
/// history before t = 0.
template <typename T, int Capacity>
class DelayLine {
  static_assert(Capacity >= 1);

 public:
  /// @pre 0 <= delay <= Capacity (validate() of the spec guarantees it; checked by assert).
  DelayLine(int delay, const T& initial) : delay_(delay) {
    assert(delay >= 0 && delay <= Capacity);
    values_.fill(initial);
  }

  int delay() const { return delay_; }

  /// The value pushed `age` steps ago, 1 <= age <= delay (age 1 is the latest push).
  const T& ago(int age) const {
    assert(age >= 1 && age <= delay_);
    int index = head_ - age;
    if (index < 0) index += delay_;
    return values_[static_cast<std::size_t>(index)];
  }

  /// Applies f to every value the line holds, history before t = 0 included (the batched
  /// trial restarts one lane's history when it starts a new trial in it).
  template <typename F>
  void for_each_value(const F& f) {
    for (T& value : values_) f(value);
  }

  /// Pushes `newest` and returns the value from `delay` steps ago.
  T step(const T& newest) {
    if (delay_ == 0) return newest;
    T oldest = values_[static_cast<std::size_t>(head_)];
    values_[static_cast<std::size_t>(head_)] = newest;
    if (++head_ == delay_) head_ = 0;
    return oldest;
  }

 private:
  std::array<T, Capacity> values_;
  int delay_;
  int head_ = 0;  // slot of the oldest value, overwritten by the next push
};

}  // namespace bikeofc::core
