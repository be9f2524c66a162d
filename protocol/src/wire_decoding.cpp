#include "bikeofc/protocol/wire_decoding.hpp"

#include <cstdlib>
#include <cstring>

#include "dds/ddsi/ddsi_cdrstream.h"
#include "wire_format.hpp"

namespace bikeofc::protocol {

namespace {

using wire::WireFormat;

template <class Message>
Decoded decode_as(std::span<const std::uint8_t> bytes) {
  using Wire = typename WireFormat<Message>::Wire;
  const dds_topic_descriptor_t* descriptor = WireFormat<Message>::descriptor();
  Decoded decoded;
  // Nothing to decode in no bytes (and Cyclone's normalizer must not see a null buffer).
  if (bytes.empty() || bytes.size() > (1u << 24)) return decoded;
  // Normalization rewrites in place and reads aligned words: an aligned copy.
  std::vector<std::uint64_t> data((bytes.size() + 7) / 8);
  std::memcpy(data.data(), bytes.data(), bytes.size());
  const auto size = static_cast<std::uint32_t>(bytes.size());
  const std::uint32_t xcdr = dds_stream_minimum_xcdr_version(descriptor->m_ops);
  std::uint32_t offset = 0;
  if (dds_stream_normalize_data(reinterpret_cast<char*>(data.data()), &offset, size, false, xcdr,
                                descriptor->m_ops) == nullptr)
    return decoded;
  std::vector<std::uint64_t> sample((descriptor->m_size + 7) / 8 + 1, 0);
  dds_istream_t stream;
  dds_istream_init(&stream, size, data.data(), xcdr);
  dds_stream_read(&stream, reinterpret_cast<char*>(sample.data()), descriptor->m_ops);
  dds_istream_fini(&stream);
  decoded.deserialized = true;
  const auto message =
      WireFormat<Message>::from_wire(*reinterpret_cast<const Wire*>(sample.data()));
  decoded.valid = message.accepted();
  if (!decoded.valid) decoded.why = message.refusal().why;
  if (!decoded.valid && decoded.why.empty()) std::abort();  // a refusal without its reason
  dds_stream_free_sample(sample.data(), descriptor->m_ops);
  return decoded;
}

template <class Message>
std::vector<std::uint8_t> serialize(const Message& message) {
  const dds_topic_descriptor_t* descriptor = WireFormat<Message>::descriptor();
  dds_ostream_t stream;
  const std::uint32_t xcdr = dds_stream_minimum_xcdr_version(descriptor->m_ops);
  dds_ostream_init(&stream, 0, xcdr);
  wire::with_wire(message, [&](const auto& wire) {
    (void)dds_stream_write(&stream, reinterpret_cast<const char*>(&wire), descriptor->m_ops);
  });
  std::vector<std::uint8_t> bytes(stream.m_buffer, stream.m_buffer + stream.m_index);
  dds_ostream_fini(&stream);
  return bytes;
}

}  // namespace

std::vector<std::uint8_t> example_serialized(WireTopic topic) {
  switch (topic) {
    case WireTopic::worker_status:
      return serialize(WorkerStatus{
          "host-1-ab", "host:1", "0.2.0+x", "gcc", 2, WorkerState::ready, 10, {{0, 7, 3}}});
    case WireTopic::job: {
      JobAssignment job;
      job.worker_id = "host-1-ab";
      job.coordinator_id = "coordinator-host-2-cd";
      job.assignment_id = 7;
      job.work = TrialRange{0, 2};
      job.point_json = R"({"model":"sdp"})";
      job.nonce = 99;
      return serialize(job);
    }
    case WireTopic::job_result: {
      JobResult result;
      result.worker_id = "host-1-ab";
      result.coordinator_id = "coordinator-host-2-cd";
      result.assignment_id = 7;
      result.work = TrialRange{0, 2};
      result.ok = true;
      result.outcome = std::vector<TrialOutcome>{{0, {}, 0.1}, {1, {}, 0.1}};
      return serialize(result);
    }
    case WireTopic::request:
      return serialize(Request{"r1", "client", RequestKind::status, 0, ""});
    case WireTopic::reply:
      return serialize(Reply{"r1", "coordinator-host-2-cd", ReplyStatus::ok, "", "{}"});
    case WireTopic::worker_notice:
      return serialize(WorkerNotice{"host-1-ab", "coordinator-host-2-cd", NoticeKind::rejected,
                                    "another core version"});
    case WireTopic::coordinator:
      return serialize(CoordinatorAnnouncement{"coordinator-host-2-cd", "host", 2, "/x.db",
                                               "2026-12-24T18:00:00.000000Z"});
  }
  return {};
}

Decoded decode_serialized(WireTopic topic, std::span<const std::uint8_t> bytes) {
  switch (topic) {
    case WireTopic::worker_status:
      return decode_as<WorkerStatus>(bytes);
    case WireTopic::job:
      return decode_as<JobAssignment>(bytes);
    case WireTopic::job_result:
      return decode_as<JobResult>(bytes);
    case WireTopic::request:
      return decode_as<Request>(bytes);
    case WireTopic::reply:
      return decode_as<Reply>(bytes);
    case WireTopic::worker_notice:
      return decode_as<WorkerNotice>(bytes);
    case WireTopic::coordinator:
      return decode_as<CoordinatorAnnouncement>(bytes);
  }
  return {};
}

}  // namespace bikeofc::protocol
