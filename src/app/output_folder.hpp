#pragma once
// A run's output folder, held for the run's life. Taken only once every input
// is read and checked: it is the run's first write. Holding it locks the
// folder (one run per folder, core/folder_lock.hpp), removes what an
// interrupted run left (`NAME.tmp...` of salto's outputs, named on stderr)
// and an earlier run's outputs, so no stale file sits beside the new ones.
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "core/folder_lock.hpp"

namespace salto {

// salto's own outputs, by file name (what a new run in a folder replaces).
const std::vector<std::string>& output_file_names();

class OutputFolder {
public:
  // Collective. `keep`: the files a continued run goes on from (its
  // checkpoint, its appended outputs, an input inside the folder). `command`:
  // how the lock file names this run. InputError (exit 2) when the folder is
  // another run's, or cannot be written.
  OutputFolder(const std::filesystem::path& folder, const std::vector<std::filesystem::path>& keep,
               const std::string& command);

private:
  std::optional<FolderLock> lock_; // the root rank's
};

// Collective: the same clearing in a folder of the run's folder (a group's),
// which the run's lock covers.
void clear_output_folder(const std::filesystem::path& folder,
                         const std::vector<std::filesystem::path>& keep);

} // namespace salto
