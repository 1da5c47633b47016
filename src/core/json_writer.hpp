#pragma once
// Writes a TOML value tree (tables, arrays, scalars) as JSON with
// nlohmann-json: the summary of a run is built as a toml::value so the
// resolved case echoes unchanged. Keys are sorted; non-finite numbers are null.
#include <ostream>
#include <toml.hpp>

namespace salto {

void write_json(std::ostream& out, const toml::value& v);

} // namespace salto
