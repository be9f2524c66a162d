#pragma once
// Taking samples from a reader and dropping the malformed ones (Received::malformed: a wrong
// protocol version, out-of-range fields): each is counted and logged ("dropped a malformed
// <what>: <why>"), never handed on. The coordinator and the worker take every topic this way.
// Templates over the handler, so that the results' hot path pays no call through a
// std::function and no allocation per sample.

#include <cstddef>
#include <cstdint>
#include <limits>
#include <string>
#include <string_view>
#include <vector>

#include "bikeofc/protocol/endpoints.hpp"
#include "bikeofc/protocol/service_log.hpp"

namespace bikeofc::protocol {

/// A service's count of the samples it dropped, each logged under the service's name.
class DroppedSamples {
 public:
  explicit DroppedSamples(std::string_view component) : component_(component) {}
  /// Counts one dropped sample and logs `reason` ("dropped a malformed request: ...").
  void drop(const std::string& reason) {
    ++count_;
    log_line(component_, reason);
  }
  std::int64_t count() const { return count_; }

 private:
  std::string_view component_;
  std::int64_t count_ = 0;
};

/// Hands every well-formed sample of `samples` to `handle` (which may move from it), in
/// order; drops each malformed one as a malformed `what`.
template <class Message, class Handle>
void for_each_well_formed(std::vector<Received<Message>>& samples, const char* what,
                          DroppedSamples& dropped, Handle&& handle) {
  for (Received<Message>& received : samples) {
    if (!received.malformed.empty()) {
      dropped.drop(std::string("dropped a malformed ") + what + ": " + received.malformed);
      continue;
    }
    handle(received);
  }
}

/// Takes at most `max_samples` from `reader` and hands them on as for_each_well_formed does.
/// Returns how many were taken, malformed ones included (fewer than `max_samples`: the
/// reader is empty for now).
template <class Message, class Handle>
std::size_t take_well_formed(const Reader<Message>& reader, const char* what,
                             DroppedSamples& dropped, Handle&& handle,
                             std::size_t max_samples = std::numeric_limits<std::size_t>::max()) {
  std::vector<Received<Message>> taken = reader.take(max_samples);
  for_each_well_formed(taken, what, dropped, handle);
  return taken.size();
}

}  // namespace bikeofc::protocol
