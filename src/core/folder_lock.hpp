#pragma once
// One run per output folder: an advisory lock (flock) on FOLDER/.salto.lock,
// held for the object's life. The kernel drops it when the process ends, so a
// killed run never leaves its folder locked. The lock file names its holder
// (pid, host, start time, command) for the run that is refused.
#include <filesystem>
#include <string>

#include "core/errors.hpp"

namespace salto {

// The folder is another run's (exit 2, as any refused input).
struct FolderInUse : InputError {
  using InputError::InputError;
};

class FolderLock {
public:
  // Creates FOLDER and its lock file when missing, and takes the lock without
  // waiting; InputError naming the holder when another process has it. A
  // folder this process holds already is held once more (a sweep that runs
  // its combinations as one LES in its own folder). `command`: what the lock
  // file says this run is.
  FolderLock(const std::filesystem::path& folder, const std::string& command);
  ~FolderLock();
  FolderLock(const FolderLock&) = delete;
  FolderLock& operator=(const FolderLock&) = delete;

  static constexpr const char* kFileName = ".salto.lock";

private:
  std::string key_; // the folder's canonical path, in this process's table of held folders
  int fd_ = -1;     // the locked file; -1 when this process held the folder already
};

} // namespace salto
