#pragma once

#include <string>

#include "environments/scene.h"

namespace oabench {

// Reads a scene file (the YAML of docs/contract.md, plus the optional
// `robot`, `control` and `sensor` sections documented in scenes/README.md), loads its meshes
// (paths relative to the scene file's folder) and checks it whole: unknown keys, wrong types,
// non-finite numbers, impossible values, a start or goal outside the bounds or inside an
// obstacle. Every error is an InputError whose message starts "file:line:column: key: ".
Scene LoadScene(const std::string& path);

// The same, from text already in memory; `file` names it in messages and anchors mesh paths.
Scene ParseScene(const std::string& text, const std::string& file);

}  // namespace oabench
