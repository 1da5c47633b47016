#pragma once
// Serialises a TOML value tree (tables, arrays, scalars) as JSON; the summary
// of a run is built as a toml::value so the resolved case echoes unchanged.
#include <ostream>
#include <toml.hpp>

namespace salto {

void write_json(std::ostream& out, const toml::value& v, int indent = 0);

} // namespace salto
