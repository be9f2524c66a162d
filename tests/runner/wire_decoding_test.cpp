// The DDS receive path without a network (protocol/wire_decoding.hpp), which the message
// fuzzer drives: a writer's bytes of every topic decode to a valid message; cut short or
// with a field out of range they are refused, by Cyclone's normalization or by the
// endpoint's validation with its reason, never taken as a message.

#include "bikeofc/protocol/wire_decoding.hpp"

#include <gtest/gtest.h>

namespace bikeofc::protocol {
namespace {

TEST(WireDecoding, EveryTopicsSampleDecodesAndTruncationsAreRefused) {
  for (int t = 0; t < wire_topic_count; ++t) {
    const auto topic = static_cast<WireTopic>(t);
    const std::vector<std::uint8_t> bytes = example_serialized(topic);
    ASSERT_GT(bytes.size(), 8u);
    const Decoded whole = decode_serialized(topic, bytes);
    EXPECT_TRUE(whole.deserialized && whole.valid) << "topic " << t << ": " << whole.why;
    std::size_t refused = 0;
    for (std::size_t size = 0; size < bytes.size(); ++size) {
      const Decoded cut = decode_serialized(topic, std::span(bytes.data(), size));
      if (!cut.deserialized) ++refused;
      EXPECT_EQ(cut.valid, cut.deserialized && cut.why.empty()) << "a verdict without its reason";
    }
    // Short of its last member's bytes, nearly every cut is refused by Cyclone itself.
    EXPECT_GE(refused, bytes.size() - 4) << "topic " << t;
  }
}

TEST(WireDecoding, AWorkerStatusOfTooManySlotsIsRefusedNamingTheField) {
  std::vector<std::uint8_t> bytes = example_serialized(WireTopic::worker_status);
  // The example announces 2 slots; set the int32 holding 2 to 5000 wherever it is, and one
  // of the candidates is the slot count.
  bool refused = false;
  for (std::size_t i = 0; i + 4 <= bytes.size(); i += 4) {
    if (bytes[i] != 2 || bytes[i + 1] != 0 || bytes[i + 2] != 0 || bytes[i + 3] != 0) continue;
    auto changed = bytes;
    changed[i] = 0x88;
    changed[i + 1] = 0x13;  // 5000
    const Decoded decoded = decode_serialized(WireTopic::worker_status, changed);
    if (decoded.deserialized && !decoded.valid &&
        decoded.why.find("slots = 5000: must be in [0, 4096]") != std::string::npos)
      refused = true;
  }
  EXPECT_TRUE(refused);
}

}  // namespace
}  // namespace bikeofc::protocol
