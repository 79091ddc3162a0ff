#pragma once
// What the two files of plga_bench._core share: value conversions, scenarios by name, and the entry point
// of language_model.cpp.
#include <cstdint>
#include <string>
#include <vector>

#include <pybind11/pybind11.h>
#include <nlohmann/json.hpp>

#include "config/scenario.hpp"

namespace plga::python {

namespace py = pybind11;

/// A JSON value as the Python object json.loads gives.
py::object to_python(const nlohmann::json& j);
/// A str as UTF-8; UserError naming `where` for anything else (a lone surrogate cannot be encoded).
std::string text_of(const py::handle& value, const std::string& where);

/// The scenarios of scenarios/, by name.
std::vector<std::string> scenario_names();
/// A name of scenarios/ ("ripe") or a path to a scenario file, personalised for `participant`.
Scenario load_scenario(const std::string& name_or_file, const std::string& participant);

/// One built-in work item with `lm` ("offline", "oracle", or a Python object with complete(messages) -> str):
/// {"record", "timing"}. `epochs` -1 keeps the default.
py::dict train_eval(const std::string& name, const std::string& method, std::uint64_t seed,
                    const std::string& participant, const py::object& lm, const std::string& head, int epochs,
                    const std::string& cache);

}  // namespace plga::python
