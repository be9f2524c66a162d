// The views' math functions for an SQLite without its own (sql_math_functions.hpp).

#include "sql_math_functions.hpp"

#include <sqlite3.h>

#include <cmath>
#include <string>

namespace bikeofc::storage::detail {
namespace {

template <double (*function)(double), bool (*in_domain)(double)>
void unary_math_function(sqlite3_context* context, int, sqlite3_value** arguments) {
  if (sqlite3_value_type(arguments[0]) == SQLITE_NULL) {
    sqlite3_result_null(context);
    return;
  }
  const double x = sqlite3_value_double(arguments[0]);
  if (!in_domain(x)) {
    sqlite3_result_null(context);
  } else {
    sqlite3_result_double(context, function(x));
  }
}

void power_function(sqlite3_context* context, int, sqlite3_value** arguments) {
  if (sqlite3_value_type(arguments[0]) == SQLITE_NULL ||
      sqlite3_value_type(arguments[1]) == SQLITE_NULL) {
    sqlite3_result_null(context);
    return;
  }
  sqlite3_result_double(
      context, std::pow(sqlite3_value_double(arguments[0]), sqlite3_value_double(arguments[1])));
}

double square_root(double x) { return std::sqrt(x); }
double natural_log(double x) { return std::log(x); }
double exponential(double x) { return std::exp(x); }
bool non_negative(double x) { return x >= 0; }
bool positive(double x) { return x > 0; }
bool any_number(double) { return true; }

}  // namespace

void ensure_math_functions(Connection& connection) {
  struct Function {
    const char* name;
    int arguments;
    void (*implementation)(sqlite3_context*, int, sqlite3_value**);
  };
  const Function functions[] = {{"sqrt", 1, unary_math_function<square_root, non_negative>},
                                {"ln", 1, unary_math_function<natural_log, positive>},
                                {"exp", 1, unary_math_function<exponential, any_number>},
                                {"power", 2, power_function}};
  for (const Function& f : functions) {
    const std::string probe_sql =
        std::string("SELECT ") + f.name + (f.arguments == 1 ? "(4.0)" : "(4.0, 0.5)");
    sqlite3_stmt* probe = nullptr;
    const bool available = sqlite3_prepare_v2(connection.handle(), probe_sql.c_str(), -1, &probe,
                                              nullptr) == SQLITE_OK;
    sqlite3_finalize(probe);
    if (!available) {
      sqlite3_create_function_v2(connection.handle(), f.name, f.arguments,
                                 SQLITE_UTF8 | SQLITE_DETERMINISTIC, nullptr, f.implementation,
                                 nullptr, nullptr, nullptr);
    }
  }
}

}  // namespace bikeofc::storage::detail
