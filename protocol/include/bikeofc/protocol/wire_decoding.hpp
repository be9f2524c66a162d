#pragma once
// The receive path of every topic's samples without a network, for the DDS message fuzzer
// (fuzz/dds_message_fuzzer.cpp): bytes as they arrive off the wire (CDR, little-endian)
// go through Cyclone DDS's own normalization and deserialization, as a reader's would, then
// through the endpoint's validation on take (the from_wire conversions of
// protocol/src/*_from_wire.cpp). Any bytes must end in a message or a reason, never in a crash or
// undefined behaviour.

#include <cstdint>
#include <span>
#include <string>
#include <vector>

namespace bikeofc::protocol {

enum class WireTopic { worker_status, job, job_result, request, reply, worker_notice, coordinator };
inline constexpr int wire_topic_count = 7;

struct Decoded {
  bool deserialized = false;  // Cyclone accepted the bytes as a sample of the topic's type
  bool valid = false;         // and the endpoint's validation accepted the sample
  std::string why;            // the validation's reason when !valid
};

Decoded decode_serialized(WireTopic topic, std::span<const std::uint8_t> bytes);

/// A typical valid sample of the topic, serialized as a writer would send it (the fuzzer's
/// seeds; decode_serialized accepts it).
std::vector<std::uint8_t> example_serialized(WireTopic topic);

}  // namespace bikeofc::protocol
