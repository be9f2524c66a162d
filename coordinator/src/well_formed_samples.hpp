#pragma once
// Taking samples from a reader and dropping the malformed ones (Received::malformed: a wrong
// protocol version, out-of-range fields): each is counted and logged ("dropped a malformed
// <what>: <why>"), never handed on. Templates over the handler, so that the results' hot
// path pays no call through a std::function and no allocation per sample.

#include <cstddef>
#include <cstdint>
#include <limits>
#include <string>
#include <vector>

#include "bikeofc/protocol/endpoints.hpp"
#include "coordinator_log.hpp"

namespace bikeofc::coordinator {

/// Hands every well-formed sample of `samples` to `handle` (which may move from it), in
/// order; counts each malformed one in `malformed` and logs it as a malformed `what`.
template <class Message, class Handle>
void for_each_well_formed(std::vector<protocol::Received<Message>>& samples, const char* what,
                          std::int64_t& malformed, Handle&& handle) {
  for (protocol::Received<Message>& received : samples) {
    if (!received.malformed.empty()) {
      ++malformed;
      log(std::string("dropped a malformed ") + what + ": " + received.malformed);
      continue;
    }
    handle(received);
  }
}

/// Takes at most `max_samples` from `reader` and hands them on as for_each_well_formed does.
/// Returns how many were taken, malformed ones included (fewer than `max_samples`: the
/// reader is empty for now).
template <class Message, class Handle>
std::size_t take_well_formed(const protocol::Reader<Message>& reader, const char* what,
                             std::int64_t& malformed, Handle&& handle,
                             std::size_t max_samples = std::numeric_limits<std::size_t>::max()) {
  std::vector<protocol::Received<Message>> taken = reader.take(max_samples);
  for_each_well_formed(taken, what, malformed, handle);
  return taken.size();
}

}  // namespace bikeofc::coordinator
