#pragma once
// JSON from sdm's reports and summaries as Python objects (dicts, lists, numbers, None), through
// Python's own json module so that numbers and nulls come out as `json.loads` of the file would.
#include <pybind11/pybind11.h>

#include <nlohmann/json.hpp>

namespace sdm::python {

inline pybind11::object fromJson(const nlohmann::json& json) {
  return pybind11::module_::import("json").attr("loads")(json.dump());
}

}  // namespace sdm::python
