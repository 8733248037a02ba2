#pragma once

#include <memory>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "algorithms/avoider.h"
#include "algorithms/parameters.h"

namespace oabench {

// A registered avoider type: its name, one line about it, and a factory that applies
// `--set`-style assignments to the type's default parameters (throwing InputError on a bad key
// or value) before constructing it.
struct AvoiderEntry {
  std::string_view name;
  std::string_view description;
  std::unique_ptr<Avoider> (*create)(const ParameterAssignments& assignments);
  // The default parameters, as a table of name, default value, range and meaning.
  std::vector<ParameterSpec> (*defaults)();
};

// The registered avoiders in alphabetical order: one explicit table, no static registration.
std::span<const AvoiderEntry> AvoiderRegistry();

// The registered avoiders' names, comma-separated, as an unknown name's message lists them.
std::string RegisteredAvoiderNames();

// Creates an avoider by name. Throws InputError listing the valid names for an unknown one, and
// for a bad assignment one that starts "avoider 'NAME': " and then says which key and why.
std::unique_ptr<Avoider> CreateAvoider(std::string_view name,
                                       const ParameterAssignments& assignments = {});

// The factory every registry entry uses: AvoiderT has a nested `Parameters` struct and a
// constructor taking it.
template <class AvoiderT>
std::unique_ptr<Avoider> CreateWithAssignments(const ParameterAssignments& assignments) {
  typename AvoiderT::Parameters parameters;
  parameters.Describe().Apply(assignments);
  parameters.Validate();
  return std::make_unique<AvoiderT>(parameters);
}

// Describes the default parameters of AvoiderT. The returned specs point into a static copy of
// the defaults, which is only read.
template <class AvoiderT>
std::vector<ParameterSpec> DefaultParameterSpecs() {
  static typename AvoiderT::Parameters defaults;
  return defaults.Describe().specs();
}

}  // namespace oabench
