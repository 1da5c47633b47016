#pragma once
// What made this binary: salto's version and git commit, the build type and
// compiler flags, the choices compiled in, and the versions of the libraries
// it runs on. `salto --version` prints it; every summary.json carries it, so a
// result says which code and build produced it.
#include <string>
#include <toml.hpp>

namespace salto {

// The block as a table (summary.json's `build`).
toml::table build_info();

// The same, as the lines `salto --version` prints.
std::string version_text();

} // namespace salto
