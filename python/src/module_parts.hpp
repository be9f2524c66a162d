#pragma once
// The parts of the native module bikeofc._bikeofc (module.cpp): the result database
// (database_bindings.cpp) and single points through the core (point_bindings.cpp). Both
// hand Python the rows the command line prints, converted from the same JSON values.

#include <pybind11/pybind11.h>

#include <nlohmann/json.hpp>

namespace bikeofc::python {

/// A JSON value as Python objects: objects as dicts (in key order), arrays as lists, null
/// as None; numbers keep their type (integers as int, doubles as float, bit for bit).
pybind11::object to_python(const nlohmann::ordered_json& value);
pybind11::object to_python(const nlohmann::json& value);

void bind_database(pybind11::module_& module);
void bind_points(pybind11::module_& module);

}  // namespace bikeofc::python
