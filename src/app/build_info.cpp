#include "app/build_info.hpp"

#include <H5public.h>
#include <fftw3.h>
#include <mpi.h>
#include <petscversion.h>

#include "core/case_schema.hpp"
#include "salto_git_commit.hpp" // generated at build time: SALTO_GIT_COMMIT

namespace salto {
namespace {

// The first line of the MPI library's own description ("Open MPI v4.1.4").
std::string mpi_version() {
  char text[MPI_MAX_LIBRARY_VERSION_STRING] = {};
  int length = 0;
  MPI_Get_library_version(text, &length);
  std::string line(text, static_cast<std::size_t>(length));
  return line.substr(0, line.find_first_of(",\n"));
}

std::string hdf5_version() {
  unsigned major = 0, minor = 0, release = 0;
  H5get_libversion(&major, &minor, &release);
  return std::to_string(major) + "." + std::to_string(minor) + "." + std::to_string(release);
}

// The choices the case schema offers for a key: what this build can run.
toml::array choices_of(const std::string& key) {
  toml::array out;
  if (const KeySpec* spec = find_key_spec(key))
    for (const auto& choice : spec->choices)
      out.push_back(choice);
  return out;
}

} // namespace

toml::table build_info() {
  toml::table libraries{{"mpi", mpi_version()},
                        {"petsc", std::to_string(PETSC_VERSION_MAJOR) + "." +
                                      std::to_string(PETSC_VERSION_MINOR) + "." +
                                      std::to_string(PETSC_VERSION_SUBMINOR)},
                        {"hdf5", hdf5_version()},
                        {"fftw", std::string(fftw_version)}};
  toml::table compiled_in{{"flow.scheme", choices_of("flow.scheme")},
                          {"flow.pressure.solver", choices_of("flow.pressure.solver")},
                          {"flow.sgs.model", choices_of("flow.sgs.model")},
                          {"flow.mode", choices_of("flow.mode")}};
  return toml::table{{"version", SALTO_VERSION},       {"commit", SALTO_GIT_COMMIT},
                     {"build_type", SALTO_BUILD_TYPE}, {"compiler", SALTO_COMPILER},
                     {"flags", SALTO_CXX_FLAGS},       {"choices", compiled_in},
                     {"libraries", libraries}};
}

std::string version_text() {
  const toml::table info = build_info();
  const auto text = [&](const toml::table& t, const char* key) {
    return toml::get<std::string>(t.at(key));
  };
  std::string out = "salto " + text(info, "version") + " (commit " + text(info, "commit") + ")\n";
  out += "build: " + text(info, "build_type") + ", " + text(info, "compiler") + ", " +
         text(info, "flags") + "\n";
  for (const auto& [key, values] : info.at("choices").as_table()) {
    out += key + ":";
    for (const auto& v : values.as_array())
      out += " " + v.as_string().str;
    out += "\n";
  }
  const toml::table& libs = info.at("libraries").as_table();
  out += "libraries: MPI " + text(libs, "mpi") + ", PETSc " + text(libs, "petsc") + ", HDF5 " +
         text(libs, "hdf5") + ", FFTW " + text(libs, "fftw");
  return out;
}

} // namespace salto
