#include "bikeofc/storage/experiment_progress.hpp"

#include "bikeofc/kinds/storage_kinds.hpp"

namespace bikeofc::storage {

nlohmann::json progress_json(const ExperimentRow& row) {
  nlohmann::json entry{{progress_key::id, row.id},
                       {progress_key::name, row.name},
                       {progress_key::status, to_string(row.status)},
                       {progress_key::kind, spec::kind_name(row.computation)},
                       {progress_key::results, spec::results_noun(row.computation)},
                       {progress_key::results_done, row.results_done},
                       {progress_key::results_total, row.results_total},
                       {progress_key::results_failed, row.results_failed},
                       {progress_key::results_retried, row.results_retried},
                       {progress_key::created_at, row.created_at},
                       {progress_key::updated_at, row.updated_at}};
  if (!row.status_message.empty()) entry[progress_key::message] = row.status_message;
  if (row.adaptive) {
    entry[progress_key::adaptive] = std::visit(
        [&]<class Kind>(const Kind&) {
          return detail::StorageKind<Kind>::progress_json(*row.adaptive);
        },
        row.computation);
  }
  return entry;
}

nlohmann::json failed_jobs_json(const std::vector<FailedJob>& jobs) {
  nlohmann::json list = nlohmann::json::array();
  for (const auto& job : jobs) {
    list.push_back({{"point", job.point},
                    {"first_trial", job.first_trial},
                    {"count", job.count},
                    {"error", job.error},
                    {"failed_at", job.failed_at}});
  }
  return list;
}

std::vector<FailedJob> failed_jobs_from_json(const nlohmann::json& list) {
  std::vector<FailedJob> jobs;
  for (const auto& item : list) {
    jobs.push_back({item.at("point").get<std::int64_t>(),
                    item.at("first_trial").get<std::int64_t>(),
                    item.at("count").get<std::int64_t>(), item.at("error").get<std::string>(),
                    item.at("failed_at").get<std::string>()});
  }
  return jobs;
}

}  // namespace bikeofc::storage
