#include "algorithms/parameters.h"

#include <charconv>
#include <cmath>
#include <sstream>

#include "algorithms/input_error.h"

namespace oabench {

std::pair<std::string, std::string> ParseAssignment(std::string_view text) {
  const size_t equals = text.find('=');
  if (equals == std::string_view::npos || equals == 0) {
    throw InputError("--set '" + std::string(text) + "': expected KEY=VALUE");
  }
  return {std::string(text.substr(0, equals)), std::string(text.substr(equals + 1))};
}

std::string FormatNumber(double value) {
  std::ostringstream out;
  out.precision(12);
  out << value;
  return out.str();
}

ParameterTable& ParameterTable::Real(std::string name, double* value, double min, double max,
                                     std::string help) {
  specs_.push_back({std::move(name), value, min, max, false, std::move(help)});
  return *this;
}

ParameterTable& ParameterTable::Integer(std::string name, double* value, double min, double max,
                                        std::string help) {
  specs_.push_back({std::move(name), value, min, max, true, std::move(help)});
  return *this;
}

ParameterTable& ParameterTable::Flag(std::string name, double* value, std::string help) {
  return Integer(std::move(name), value, 0, 1, std::move(help));
}

const ParameterSpec* ParameterTable::Find(std::string_view key) const {
  for (const ParameterSpec& spec : specs_) {
    if (spec.name == key) return &spec;
  }
  return nullptr;
}

namespace {

std::string RangeText(const ParameterSpec& spec) {
  std::string kind = spec.integer ? "a whole number" : "a number";
  return kind + " in [" + FormatNumber(spec.min) + ", " + FormatNumber(spec.max) + "]";
}

void CheckValue(const ParameterSpec& spec, double value, std::string_view shown) {
  if (!std::isfinite(value) || value < spec.min || value > spec.max ||
      (spec.integer && value != std::floor(value))) {
    throw InputError("parameter '" + spec.name + "': expected " + RangeText(spec) + ", got " +
                     std::string(shown));
  }
}

}  // namespace

void ParameterTable::Set(std::string_view key, std::string_view text) const {
  const ParameterSpec* spec = Find(key);
  if (spec == nullptr) {
    std::string valid;
    for (const ParameterSpec& s : specs_) valid += (valid.empty() ? "" : ", ") + s.name;
    throw InputError(
        "unknown parameter '" + std::string(key) +
        "'; expected one of the valid parameters: " + (valid.empty() ? "(none)" : valid));
  }
  double value = 0.0;
  const char* begin = text.data();
  const char* end = text.data() + text.size();
  const auto [ptr, ec] = std::from_chars(begin, end, value);
  if (text.empty() || ec != std::errc() || ptr != end) {
    throw InputError("parameter '" + spec->name + "': expected " + RangeText(*spec) + ", got '" +
                     std::string(text) + "'");
  }
  CheckValue(*spec, value, text);
  *spec->value = value;
}

void ParameterTable::Apply(const ParameterAssignments& assignments) const {
  for (const auto& [key, text] : assignments) Set(key, text);
}

void ParameterTable::CheckRanges(std::string_view owner) const {
  for (const ParameterSpec& spec : specs_) {
    try {
      CheckValue(spec, *spec.value, FormatNumber(*spec.value));
    } catch (const InputError& e) {
      throw InputError(std::string(owner) + ": " + e.what());
    }
  }
}

}  // namespace oabench
