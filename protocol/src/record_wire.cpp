#include "record_wire.hpp"

#include <optional>

#include "bikeofc/core/record_fields.hpp"

namespace bikeofc::protocol::wire {

// Each wire struct has a member of each core member's name (schemas/bikeofc.idl), and the
// counts are checked here, so that a field missing on either side does not compile.
static_assert(core::member_count<bikeofc_msg_TrialOutcome>() ==
                  core::field_count<core::TrialResult> + 2,
              "TrialOutcome: trial, the fields of core::TrialResult, run_seconds");
static_assert(core::member_count<bikeofc_msg_MeasureMoments>() ==
                  core::member_count<core::MeasureMoments>(),
              "MeasureMoments: the members of core::MeasureMoments");
static_assert(core::member_count<bikeofc_msg_TrialBlockSummary>() ==
                  core::member_count<core::TrialBlockSummary>(),
              "TrialBlockSummary: the members of core::TrialBlockSummary");
static_assert(core::member_count<bikeofc_msg_SampledStability>() ==
                  core::field_count<core::DiscreteStability>,
              "SampledStability: the fields of core::DiscreteStability");
static_assert(core::member_count<bikeofc_msg_ContinuousStability>() ==
                  core::field_count<core::ContinuousStability>,
              "ContinuousStability: the fields of core::ContinuousStability");

namespace {

// An absent value is a null pointer on the wire; a present one points into the record,
// which outlives the write (dds_write only reads it).
template <class Value>
void to_wire_value(const Value& value, Value& wire) {
  wire = value;
}
void to_wire_value(const std::optional<double>& value, double*& wire) {
  wire = value ? const_cast<double*>(&*value) : nullptr;
}
template <class Value, class Wire>
void from_wire_value(const Wire& wire, Value& value) {
  value = wire;
}
void from_wire_value(double* const& wire, std::optional<double>& value) {
  value = wire ? std::optional<double>(*wire) : std::nullopt;
}

void moments_to_wire(const core::MeasureMoments& moments, bikeofc_msg_MeasureMoments& wire) {
  wire = {moments.count, moments.mean, moments.m2, moments.min, moments.max};
}
core::MeasureMoments moments_from_wire(const bikeofc_msg_MeasureMoments& wire) {
  return {wire.count, wire.mean, wire.m2, wire.min, wire.max};
}

}  // namespace

#define BIKEOFC_TO_WIRE(member, name, unit, help) to_wire_value(record.member, wire.member);
#define BIKEOFC_FROM_WIRE(member, name, unit, help) from_wire_value(wire.member, record.member);

// Not formatted: clang-format 14 runs a field-list macro without a semicolon into the next
// function's signature.
// clang-format off
void to_wire(const core::TrialResult& record, bikeofc_msg_TrialOutcome& wire) {
  BIKEOFC_TRIAL_RESULT_FIELDS(BIKEOFC_TO_WIRE)
}
core::TrialResult from_wire(const bikeofc_msg_TrialOutcome& wire) {
  core::TrialResult record;
  BIKEOFC_TRIAL_RESULT_FIELDS(BIKEOFC_FROM_WIRE)
  return record;
}
void to_wire(const core::DiscreteStability& record, bikeofc_msg_SampledStability& wire) {
  BIKEOFC_SAMPLED_STABILITY_FIELDS(BIKEOFC_TO_WIRE)
}
core::DiscreteStability from_wire(const bikeofc_msg_SampledStability& wire) {
  core::DiscreteStability record;
  BIKEOFC_SAMPLED_STABILITY_FIELDS(BIKEOFC_FROM_WIRE)
  return record;
}
void to_wire(const core::ContinuousStability& record, bikeofc_msg_ContinuousStability& wire) {
  BIKEOFC_CONTINUOUS_STABILITY_FIELDS(BIKEOFC_TO_WIRE)
}
core::ContinuousStability from_wire(const bikeofc_msg_ContinuousStability& wire) {
  core::ContinuousStability record;
  BIKEOFC_CONTINUOUS_STABILITY_FIELDS(BIKEOFC_FROM_WIRE)
  return record;
}
// clang-format on

#undef BIKEOFC_TO_WIRE
#undef BIKEOFC_FROM_WIRE

#define BIKEOFC_MEASURE_TO_WIRE(member, set) moments_to_wire(block.member, wire.member);
#define BIKEOFC_MEASURE_FROM_WIRE(member, set) block.member = moments_from_wire(wire.member);

void to_wire(const core::TrialBlockSummary& block, bikeofc_msg_TrialBlockSummary& wire) {
  wire.first_trial = block.first_trial;
  wire.trials = block.trials;
  wire.skids = block.skids;
  wire.falls = block.falls;
  wire.skid_bits = block.skid_bits;
  wire.fell_bits = block.fell_bits;
  BIKEOFC_SUMMARY_MEASURES(BIKEOFC_MEASURE_TO_WIRE)
  wire.run_seconds = block.run_seconds;
}
core::TrialBlockSummary from_wire(const bikeofc_msg_TrialBlockSummary& wire) {
  core::TrialBlockSummary block;
  block.first_trial = wire.first_trial;
  block.trials = wire.trials;
  block.skids = wire.skids;
  block.falls = wire.falls;
  block.skid_bits = wire.skid_bits;
  block.fell_bits = wire.fell_bits;
  BIKEOFC_SUMMARY_MEASURES(BIKEOFC_MEASURE_FROM_WIRE)
  block.run_seconds = wire.run_seconds;
  return block;
}

#undef BIKEOFC_MEASURE_TO_WIRE
#undef BIKEOFC_MEASURE_FROM_WIRE

}  // namespace bikeofc::protocol::wire
