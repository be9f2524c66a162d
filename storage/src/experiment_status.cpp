#include "bikeofc/storage/experiment_status.hpp"

#include <stdexcept>
#include <string>

namespace bikeofc::storage {
namespace {

constexpr ExperimentStatus kEveryStatus[] = {
    ExperimentStatus::accepting,   ExperimentStatus::queued, ExperimentStatus::running,
    ExperimentStatus::done,        ExperimentStatus::failed, ExperimentStatus::cancelled,
    ExperimentStatus::interrupted,
};

}  // namespace

std::string_view to_string(ExperimentStatus status) {
  switch (status) {
    case ExperimentStatus::accepting:
      return "accepting";
    case ExperimentStatus::queued:
      return "queued";
    case ExperimentStatus::running:
      return "running";
    case ExperimentStatus::done:
      return "done";
    case ExperimentStatus::failed:
      return "failed";
    case ExperimentStatus::cancelled:
      return "cancelled";
    case ExperimentStatus::interrupted:
      return "interrupted";
  }
  throw std::logic_error("ExperimentStatus out of range");
}

std::vector<std::string_view> stored_status_names() {
  std::vector<std::string_view> names;
  for (const ExperimentStatus status : kEveryStatus) {
    if (status != ExperimentStatus::interrupted) names.push_back(to_string(status));
  }
  return names;
}

ExperimentStatus experiment_status_from_string(std::string_view text) {
  std::string allowed;
  for (const ExperimentStatus status : kEveryStatus) {
    if (to_string(status) == text) return status;
    allowed += (allowed.empty() ? "" : ", ") + std::string(to_string(status));
  }
  throw std::invalid_argument("experiment status \"" + std::string(text) + "\": must be one of " +
                              allowed);
}

bool is_finished(ExperimentStatus status) {
  switch (status) {
    case ExperimentStatus::accepting:
    case ExperimentStatus::queued:
    case ExperimentStatus::running:
    case ExperimentStatus::interrupted:
      return false;
    case ExperimentStatus::done:
    case ExperimentStatus::failed:
    case ExperimentStatus::cancelled:
      return true;
  }
  throw std::logic_error("ExperimentStatus out of range");
}

bool is_resumable(ExperimentStatus status) {
  switch (status) {
    case ExperimentStatus::queued:
    case ExperimentStatus::running:
    case ExperimentStatus::interrupted:
    case ExperimentStatus::failed:
      return true;
    case ExperimentStatus::accepting:
    case ExperimentStatus::done:
    case ExperimentStatus::cancelled:
      return false;
  }
  throw std::logic_error("ExperimentStatus out of range");
}

ExperimentStatus reported_status(ExperimentStatus stored, std::int64_t results_done,
                                 bool coordinator_open) {
  if (coordinator_open) return stored;
  const bool started = stored == ExperimentStatus::running ||
                       (stored == ExperimentStatus::queued && results_done > 0);
  return started ? ExperimentStatus::interrupted : stored;
}

}  // namespace bikeofc::storage
