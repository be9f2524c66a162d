// The schema's CHECK lists and their widening (check_lists.hpp).

#include "check_lists.hpp"

#include <algorithm>
#include <regex>

#include "bikeofc/core/parameter_registry.hpp"
#include "bikeofc/kinds/storage_kinds.hpp"
#include "bikeofc/spec/computation.hpp"
#include "bikeofc/storage/experiment_status.hpp"
#include "results_schema.hpp"
#include "table_rebuild.hpp"

namespace bikeofc::storage::detail {
namespace {

template <class Names>
std::vector<std::string> strings(const Names& names) {
  return {std::begin(names), std::end(names)};
}

}  // namespace

const std::vector<CheckList>& check_lists() {
  static const std::vector<CheckList> lists = [] {
    const core::Parameter* model = core::find_parameter("model");
    std::vector<CheckList> every{
        {"experiments", "status", strings(stored_status_names())},
        {"experiments", "kind", strings(spec::kind_names())},
        {"points", "model", strings(model->choices)},
    };
    spec::for_each_kind([&]<class Kind>(std::type_identity<Kind>) {
      for (CheckList& list : StorageKind<Kind>::check_lists()) every.push_back(std::move(list));
    });
    return every;
  }();
  return lists;
}

std::optional<std::vector<std::string>> stored_check_list(Connection& connection,
                                                          const CheckList& list) {
  auto select =
      connection.cached("SELECT sql FROM sqlite_schema WHERE type = 'table' AND name = ?");
  select->bind(1, std::string_view(list.table));
  if (!select->step()) return std::nullopt;
  const std::string sql = select->column_text(0);
  // "column IN ('a', 'b', ...)" as any version's DDL spells it (a list broken over lines too);
  // the column names are our schema's identifiers, never user text.
  std::smatch in_list;
  if (!std::regex_search(
          sql, in_list,
          std::regex("\\b" + list.column + "\\s+IN\\s*\\(([^)]*)\\)", std::regex::icase))) {
    return std::nullopt;
  }
  std::vector<std::string> names;
  const std::string quoted = in_list[1];
  const std::regex name("'([^']*)'");
  for (auto it = std::sregex_iterator(quoted.begin(), quoted.end(), name);
       it != std::sregex_iterator(); ++it) {
    names.push_back((*it)[1]);
  }
  return names;
}

std::vector<CheckList> widened_check_lists(Connection& connection) {
  std::vector<CheckList> lists = check_lists();
  bool narrower = false;
  for (CheckList& list : lists) {
    const auto stored = stored_check_list(connection, list);
    if (!stored) continue;  // the schema script makes the table as this build has it
    for (const std::string& name : list.names) {
      narrower = narrower || std::find(stored->begin(), stored->end(), name) == stored->end();
    }
    for (const std::string& name : *stored) {
      if (std::find(list.names.begin(), list.names.end(), name) == list.names.end())
        list.names.push_back(name);  // a newer build's: kept
    }
  }
  if (!narrower) return {};
  return lists;
}

void widen_check_lists(Connection& connection) {
  const std::vector<CheckList> lists = widened_check_lists(connection);
  if (lists.empty()) return;
  std::vector<std::string> tables;
  for (const CheckList& list : lists) {
    const auto stored = stored_check_list(connection, list);
    if (!stored) continue;
    const bool lacks_one = std::any_of(list.names.begin(), list.names.end(), [&](const auto& name) {
      return std::find(stored->begin(), stored->end(), name) == stored->end();
    });
    if (lacks_one && std::find(tables.begin(), tables.end(), list.table) == tables.end())
      tables.push_back(list.table);
  }
  rebuild_tables(connection, tables, results_schema_sql(lists));
}

}  // namespace bikeofc::storage::detail
