#include "app/output_folder.hpp"

#include <algorithm>
#include <cstdio>
#include <fstream>

#include "core/errors.hpp"
#include "core/mpi_comm.hpp"

namespace salto {

namespace fs = std::filesystem;

const std::vector<std::string>& output_file_names() {
  static const std::vector<std::string> names = {
      "summary.json",     "profiles.csv", "history.csv",    "fields.h5",    "fields.xdmf",
      "checkpoint.h5",    "jumps.csv",    "dispersion.csv", "particles.h5", "particles.xdmf",
      "trajectories.csv", "snapshots.h5", "results.toml",   "results.csv"};
  return names;
}

namespace {

// An interrupted write's temporary: NAME.tmp of one of salto's outputs, or a
// file the MPI-IO layer made beside it (NAME.tmp-...).
bool is_leftover(const std::string& file) {
  if (file == ".salto_write_probe") return true;
  return std::any_of(output_file_names().begin(), output_file_names().end(),
                     [&](const std::string& name) { return file.rfind(name + ".tmp", 0) == 0; });
}

void remove_leftovers(const fs::path& folder) {
  std::error_code ec;
  std::string removed;
  for (const auto& entry : fs::directory_iterator(folder, ec)) {
    const std::string name = entry.path().filename().string();
    if (!entry.is_regular_file(ec) || !is_leftover(name)) continue;
    if (fs::remove(entry.path(), ec)) removed += (removed.empty() ? "" : ", ") + name;
  }
  if (!removed.empty())
    std::fprintf(stderr, "salto: removed what an interrupted run left in %s: %s\n",
                 folder.string().c_str(), removed.c_str());
}

bool is_kept(const fs::path& file, const std::vector<fs::path>& keep) {
  std::error_code ec;
  return std::any_of(keep.begin(), keep.end(), [&](const fs::path& k) {
    return fs::exists(k) && fs::equivalent(k, file, ec);
  });
}

// Root: the clearing itself; returns why the folder cannot be used, or "".
std::string clear_on_root(const fs::path& folder, const std::vector<fs::path>& keep) {
  std::error_code ec;
  fs::create_directories(folder, ec);
  if (ec) return ec.message();
  remove_leftovers(folder);
  for (const std::string& name : output_file_names())
    if (!is_kept(folder / name, keep)) fs::remove(folder / name, ec);
  // Groups of an earlier run (their names may differ from this run's).
  const fs::path groups = folder / "groups";
  const std::string top = fs::weakly_canonical(groups, ec).string() + "/";
  const bool holds_kept = std::any_of(keep.begin(), keep.end(), [&](const fs::path& k) {
    return fs::weakly_canonical(k, ec).string().rfind(top, 0) == 0;
  });
  if (fs::is_directory(groups, ec) && !holds_kept) fs::remove_all(groups, ec);
  const fs::path probe = folder / ".salto_write_probe";
  std::ofstream(probe) << "probe\n";
  const bool written = fs::exists(probe) && fs::file_size(probe, ec) > 0;
  fs::remove(probe, ec);
  return written ? "" : "files cannot be written there";
}

void refuse_unless_usable(const fs::path& folder, const std::string& why) {
  if (Comm().sum(static_cast<long long>(why.empty() ? 0 : 1)) > 0)
    throw InputError("output folder '" + folder.string() + "' cannot be used (" +
                     (why.empty() ? "see rank 0" : why) + "); choose another with -o");
}

} // namespace

void clear_output_folder(const fs::path& folder, const std::vector<fs::path>& keep) {
  refuse_unless_usable(folder, Comm().is_root() ? clear_on_root(folder, keep) : "");
}

OutputFolder::OutputFolder(const fs::path& folder, const std::vector<fs::path>& keep,
                           const std::string& command) {
  const Comm world;
  std::string refused; // the lock's own message, said as it is
  long long in_use = 0;
  if (world.is_root()) try {
      lock_.emplace(folder, command);
    } catch (const FolderInUse& e) {
      refused = e.what();
      in_use = 1;
    } catch (const InputError& e) {
      refused = e.what();
    }
  if (world.sum(in_use) > 0)
    throw FolderInUse(refused.empty() ? "output folder '" + folder.string() + "' is in use"
                                      : refused);
  if (world.sum(static_cast<long long>(refused.empty() ? 0 : 1)) > 0)
    throw InputError(refused.empty() ? "output folder '" + folder.string() + "' refused on rank 0"
                                     : refused);
  clear_output_folder(folder, keep);
}

} // namespace salto
