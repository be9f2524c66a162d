// libFuzzer target for the DDS message decoders (issue 28, item 7): the first byte picks one
// of the protocol's topics, the rest is a sample's bytes as they arrive off the network,
// taken through Cyclone DDS's normalization and deserialization and the endpoint's
// validation (protocol/wire_decoding.hpp). Any bytes must end in a message or a reason:
// never a crash, a leak, undefined behaviour or an exception. Built and run by scripts/fuzz,
// which sets BIKEOFC_FUZZ_SEED_DIR: one valid sample of each topic is written there first.

#include <cstdint>
#include <cstdlib>
#include <fstream>
#include <span>
#include <string>

#include "bikeofc/protocol/wire_decoding.hpp"

using bikeofc::protocol::WireTopic;

extern "C" int LLVMFuzzerInitialize(int*, char***) {
  const char* directory = std::getenv("BIKEOFC_FUZZ_SEED_DIR");
  if (directory == nullptr) return 0;
  for (int topic = 0; topic < bikeofc::protocol::wire_topic_count; ++topic) {
    const auto bytes = bikeofc::protocol::example_serialized(static_cast<WireTopic>(topic));
    // The seeds must decode, or the fuzzer would start from nothing valid.
    if (!bikeofc::protocol::decode_serialized(static_cast<WireTopic>(topic), bytes).valid)
      std::abort();
    std::ofstream seed(std::string(directory) + "/seed-" + std::to_string(topic), std::ios::binary);
    seed.put(static_cast<char>(topic));
    seed.write(reinterpret_cast<const char*>(bytes.data()),
               static_cast<std::streamsize>(bytes.size()));
  }
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size < 1) return 0;
  const auto topic = static_cast<WireTopic>(data[0] % bikeofc::protocol::wire_topic_count);
  (void)bikeofc::protocol::decode_serialized(topic, std::span(data + 1, size - 1));
  return 0;
}
