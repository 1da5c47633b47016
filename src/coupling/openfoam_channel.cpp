#include "coupling/openfoam_channel.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <regex>
#include <sstream>

#include "core/errors.hpp"
#include "core/mpi_comm.hpp"

namespace salto {

namespace fs = std::filesystem;

bool is_openfoam_case(const std::string& path) {
  return fs::is_directory(path) && fs::is_regular_file(fs::path(path) / "system" / "controlDict");
}

std::vector<double> read_openfoam_vectors(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw InputError(path + ": OpenFOAM field not found or unreadable");
  std::stringstream buffer;
  buffer << in.rdbuf();
  const std::string text = buffer.str();
  if (text.find("FoamFile") == std::string::npos)
    throw InputError(path + ": not an OpenFOAM field file (no FoamFile header)");
  if (text.find("format      binary") != std::string::npos ||
      text.find("format binary") != std::string::npos)
    throw InputError(path + ": binary OpenFOAM fields are not read; write them with "
                            "writeFormat ascii");
  const std::size_t field = text.find("internalField");
  if (field == std::string::npos) throw InputError(path + ": no internalField");
  const std::size_t list = text.find("nonuniform", field);
  const std::size_t line_end = text.find('\n', field);
  if (list == std::string::npos || list > line_end)
    throw InputError(path + ": internalField is not a nonuniform list (a uniform field "
                            "holds no flow to replay)");
  // "nonuniform List<vector> \nN\n(\n(x y z)\n...)"
  std::size_t pos = text.find('>', list);
  if (pos == std::string::npos) throw InputError(path + ": malformed internalField");
  char* end = nullptr;
  const long count = std::strtol(text.c_str() + pos + 1, &end, 10);
  if (count <= 0) throw InputError(path + ": malformed internalField (no entry count)");
  pos = static_cast<std::size_t>(end - text.c_str());
  pos = text.find('(', pos);
  if (pos == std::string::npos) throw InputError(path + ": malformed internalField");
  ++pos;
  std::vector<double> values;
  values.reserve(static_cast<std::size_t>(count) * 3);
  const char* p = text.c_str() + pos;
  for (long n = 0; n < count; ++n) {
    while (*p == ' ' || *p == '\n' || *p == '\r' || *p == '\t')
      ++p;
    if (*p != '(')
      throw InputError(path + ": entry " + std::to_string(n) + " of " + std::to_string(count) +
                       " is not a vector (x y z)");
    ++p;
    for (int c = 0; c < 3; ++c) {
      const double v = std::strtod(p, &end);
      if (end == p)
        throw InputError(path + ": entry " + std::to_string(n) + " has fewer than 3 numbers");
      // strtod reads "nan" and "inf" as numbers: a field holding them is corrupt.
      if (!std::isfinite(v))
        throw InputError(path + ": entry " + std::to_string(n) + " holds a non-finite value (" +
                         std::string(p, static_cast<std::size_t>(end - p)) +
                         "): a corrupt field, refused");
      values.push_back(v);
      p = end;
    }
    while (*p == ' ')
      ++p;
    if (*p != ')')
      throw InputError(path + ": entry " + std::to_string(n) + " has more than 3 numbers");
    ++p;
  }
  return values;
}

namespace {

// The distinct values of one coordinate (to a tolerance of the extent), sorted.
std::vector<double> levels(const std::vector<double>& xyz, int c, double tolerance) {
  std::vector<double> v;
  for (std::size_t n = c; n < xyz.size(); n += 3)
    v.push_back(xyz[n]);
  std::sort(v.begin(), v.end());
  std::vector<double> out;
  for (double x : v)
    if (out.empty() || x - out.back() > tolerance) out.push_back(x);
  return out;
}

int level_of(const std::vector<double>& lv, double x) {
  const auto it = std::lower_bound(lv.begin(), lv.end(), x - 1e-9 * (lv.back() - lv.front() + 1));
  return static_cast<int>(it - lv.begin());
}

// A time directory's name as OpenFOAM writes it: a finite decimal number
// ("100", "0.005", "1e-05"); not "inf", "nan" or "0x65", which strtod reads.
bool is_time_name(const std::string& name, double& t) {
  static const std::regex decimal(R"([+-]?([0-9]+\.?[0-9]*|\.[0-9]+)([eE][+-]?[0-9]+)?)");
  if (!std::regex_match(name, decimal)) return false;
  t = std::strtod(name.c_str(), nullptr);
  return std::isfinite(t);
}

// What a time directory's U holds: "nonuniform", "uniform", or "" (no U, or
// no internalField line in it).
std::string internal_field_kind(const fs::path& u) {
  std::ifstream in(u);
  std::string line;
  while (std::getline(in, line))
    if (line.rfind("internalField", 0) == 0)
      return line.find("nonuniform") != std::string::npos ? "nonuniform" : "uniform";
  return "";
}

// The case's time directories by time (s), and the cell centres C of the
// first directory that holds them ("" if none). The earliest directory may
// hold a uniform U (a case's initial condition, 0/U): it is left out, and
// said so; any other without a nonuniform U is refused naming it.
struct TimeDirectories {
  std::map<double, std::string> dirs;
  std::string centres;
};

TimeDirectories time_directories(const std::string& case_dir) {
  std::map<double, fs::path> all;
  for (const auto& entry : fs::directory_iterator(case_dir)) {
    double t = 0.0;
    if (entry.is_directory() && is_time_name(entry.path().filename().string(), t))
      all.emplace(t, entry.path());
  }
  TimeDirectories found;
  for (const auto& [t, dir] : all) {
    if (fs::is_regular_file(dir / "C") && found.centres.empty())
      found.centres = (dir / "C").string();
    const std::string kind = internal_field_kind(dir / "U");
    if (kind == "nonuniform") {
      found.dirs.emplace(t, dir.string());
      continue;
    }
    if (kind == "uniform" && t == all.begin()->first) {
      if (Comm().is_root())
        std::fprintf(stderr,
                     "salto: OpenFOAM case %s: %s holds a uniform U (the initial condition): "
                     "left out of the replay\n",
                     case_dir.c_str(), (dir / "U").string().c_str());
      continue;
    }
    throw InputError((dir / "U").string() +
                     (kind == "uniform" ? ": a uniform U in a time directory after the first "
                                          "(no flow to replay); remove the directory"
                                        : ": missing or without an internalField; a time "
                                          "directory of the replay needs a nonuniform U"));
  }
  return found;
}

} // namespace

OpenFoamChannel::OpenFoamChannel(const std::string& case_dir, const ChannelGrid& g, double u_tau,
                                 double h)
    : g_(g), u_tau_(u_tau), h_(h) {
  if (!is_openfoam_case(case_dir))
    throw InputError(case_dir + ": not an OpenFOAM case (no system/controlDict)");
  if (!(u_tau > 0.0) || !(h > 0.0))
    throw InputError("flow.replay.openfoam_u_tau and flow.replay.openfoam_h must be > 0 to "
                     "read the OpenFOAM case " +
                     case_dir);
  const auto [dirs, centres] = time_directories(case_dir);
  if (centres.empty())
    throw InputError(case_dir + ": no cell centres C in any time directory (run postProcess "
                                "-func writeCellCentres)");
  if (dirs.size() < 2)
    throw InputError(case_dir + ": fewer than two time directories with a nonuniform U");
  for (const auto& [t, dir] : dirs) {
    times_.push_back(t * u_tau_ / h_);
    dirs_.push_back(dir);
  }
  map_mesh(centres, g);
}

void OpenFoamChannel::map_mesh(const std::string& centres, const ChannelGrid& g) {
  const std::vector<double> c = read_openfoam_vectors(centres);
  const std::size_t cells = c.size() / 3;
  double lo[3] = {1e300, 1e300, 1e300}, hi[3] = {-1e300, -1e300, -1e300};
  for (std::size_t n = 0; n < cells; ++n)
    for (int d = 0; d < 3; ++d) {
      lo[d] = std::min(lo[d], c[3 * n + d]);
      hi[d] = std::max(hi[d], c[3 * n + d]);
    }
  std::vector<double> lv[3];
  for (int d = 0; d < 3; ++d)
    lv[d] = levels(c, d, 1e-6 * (hi[d] - lo[d] + h_));
  nx_ = static_cast<int>(lv[0].size());
  ny_ = static_cast<int>(lv[1].size());
  nz_ = static_cast<int>(lv[2].size());
  if (static_cast<std::size_t>(nx_) * ny_ * nz_ != cells || nx_ < 2 || nz_ < 2 || ny_ < 2)
    throw InputError(centres + ": the cell centres are not a structured channel mesh (" +
                     std::to_string(nx_) + " x " + std::to_string(ny_) + " x " +
                     std::to_string(nz_) + " levels for " + std::to_string(cells) + " cells)");
  // Uniform in x and z, centres at (i + 1/2) spacing: the box is n spacing.
  const double dx = (lv[0].back() - lv[0].front()) / (nx_ - 1);
  const double dz = (lv[2].back() - lv[2].front()) / (nz_ - 1);
  const double lx = nx_ * dx / h_, lz = nz_ * dz / h_;
  if (std::abs(lx - g.lx) > 1e-3 * g.lx || std::abs(lz - g.lz) > 1e-3 * g.lz ||
      std::abs(lv[0].front() - 0.5 * dx) > 1e-3 * dx ||
      std::abs(lv[2].front() - 0.5 * dz) > 1e-3 * dz)
    throw InputError(centres + ": the OpenFOAM box is " + short_number(lx) + " x " +
                     short_number(lz) + " h (from x = " + short_number(lv[0].front() - 0.5 * dx) +
                     ", z = " + short_number(lv[2].front() - 0.5 * dz) + "), the case's " +
                     short_number(g.lx) + " x " + short_number(g.lz) +
                     " h from 0: set flow.grid.lx, lz (and flow.replay.openfoam_h)");
  if (lv[1].front() <= 0.0 || lv[1].back() >= 2.0 * h_)
    throw InputError(centres + ": cell centres outside the walls y = 0 and 2h (h = " +
                     short_number(h_) + " m: flow.replay.openfoam_h)");
  for (double y : lv[1])
    y_centres_.push_back(y / h_);
  place_.resize(cells);
  for (std::size_t n = 0; n < cells; ++n) {
    const int i = level_of(lv[0], c[3 * n]), j = level_of(lv[1], c[3 * n + 1]),
              k = level_of(lv[2], c[3 * n + 2]);
    place_[n] = (static_cast<std::size_t>(k) * ny_ + j) * nx_ + i;
  }
}

void OpenFoamChannel::read(std::size_t n, WallCondition bottom, WallCondition top, MPI_Comm comm,
                           FlowState& s) const {
  const std::string file = (fs::path(dirs_.at(n)) / "U").string();
  const std::vector<double> u = read_openfoam_vectors(file);
  if (u.size() != 3 * place_.size())
    throw InputError(file + ": " + std::to_string(u.size() / 3) + " cells, the mesh's C has " +
                     std::to_string(place_.size()));
  const bool zero_bottom = bottom == WallCondition::NoSlip, zero_top = top == WallCondition::NoSlip;
  SourceComponent comp[3];
  for (int c = 0; c < 3; ++c) {
    std::vector<double> raw(place_.size());
    for (std::size_t q = 0; q < place_.size(); ++q)
      raw[place_[q]] = u[3 * q + c] / u_tau_;
    // The wall-normal velocity is zero at either wall.
    comp[c] = with_wall_rows(raw, nx_, nz_, y_centres_, 0.0, 2.0, zero_bottom || c == 1,
                             zero_top || c == 1);
    comp[c].dx = g_.lx / nx_;
    comp[c].dz = g_.lz / nz_;
    comp[c].x_offset = comp[c].z_offset = 0.5;
  }
  for (int k = 0; k < g_.nz_local; ++k)
    for (int j = 0; j <= g_.ny; ++j)
      for (int i = 0; i < g_.nx; ++i) {
        if (j < g_.ny) {
          s.u(i, j, k) = comp[0].sample(g_.x_face(i), g_.yc(j), g_.z_centre(k));
          s.w(i, j, k) = comp[2].sample(g_.x_centre(i), g_.yc(j), g_.z_face(k));
        }
        s.v(i, j, k) = (j == 0 || j == g_.ny)
                           ? 0.0
                           : comp[1].sample(g_.x_centre(i), g_.y_face[j], g_.z_centre(k));
      }
  s.time = times_.at(n);
  apply_boundary_conditions(s, bottom, top, comm);
}

} // namespace salto
