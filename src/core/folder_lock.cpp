#include "core/folder_lock.hpp"

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cstring>
#include <ctime>
#include <map>

#include "core/errors.hpp"

namespace salto {

namespace fs = std::filesystem;

namespace {

// Folders this process holds, with how many FolderLocks hold each.
std::map<std::string, int>& held_here() {
  static std::map<std::string, int> held;
  return held;
}

std::string utc_now() {
  const std::time_t now = std::chrono::system_clock::to_time_t(std::chrono::system_clock::now());
  std::tm utc{};
  gmtime_r(&now, &utc);
  char text[32];
  std::strftime(text, sizeof text, "%Y-%m-%dT%H:%M:%SZ", &utc);
  return text;
}

std::string holder_record(const std::string& command) {
  char host[256] = {};
  gethostname(host, sizeof host - 1);
  return "pid " + std::to_string(getpid()) + " on " + host + " since " + utc_now() + ": " +
         command + "\n";
}

// What the lock file says of the run holding it (its first line).
std::string read_holder(int fd) {
  char text[512] = {};
  const ssize_t n = pread(fd, text, sizeof text - 1, 0);
  std::string line = n > 0 ? std::string(text, static_cast<std::size_t>(n)) : "";
  line = line.substr(0, line.find('\n'));
  return line.empty() ? "a run that has not written its record yet" : line;
}

} // namespace

FolderLock::FolderLock(const fs::path& folder, const std::string& command) {
  std::error_code ec;
  fs::create_directories(folder, ec);
  if (ec)
    throw InputError("output folder '" + folder.string() + "' cannot be used (" + ec.message() +
                     "); choose another with -o");
  key_ = fs::canonical(folder, ec).string();
  if (auto it = held_here().find(key_); it != held_here().end()) {
    ++it->second;
    return;
  }
  const fs::path file = folder / kFileName;
  fd_ = ::open(file.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
  if (fd_ < 0)
    throw InputError("output folder '" + folder.string() + "' cannot be used (" + file.string() +
                     ": " + std::strerror(errno) + "); choose another with -o");
  if (::flock(fd_, LOCK_EX | LOCK_NB) != 0) {
    const int why = errno;
    const std::string holder = read_holder(fd_);
    ::close(fd_);
    fd_ = -1;
    if (why == EWOULDBLOCK)
      throw FolderInUse("output folder '" + folder.string() + "' is in use by another salto run (" +
                        holder + "): wait for it to end, or choose another folder with -o");
    throw InputError("output folder '" + folder.string() + "' cannot be locked (" +
                     std::strerror(why) + "); choose another with -o");
  }
  const std::string record = holder_record(command);
  if (::ftruncate(fd_, 0) != 0 ||
      ::pwrite(fd_, record.data(), record.size(), 0) != static_cast<ssize_t>(record.size())) {
    ::close(fd_);
    fd_ = -1;
    throw InputError("output folder '" + folder.string() + "' cannot be used (" + file.string() +
                     ": " + std::strerror(errno) + "); choose another with -o");
  }
  held_here()[key_] = 1;
}

FolderLock::~FolderLock() {
  auto it = held_here().find(key_);
  if (it != held_here().end() && --it->second == 0) held_here().erase(it);
  if (fd_ >= 0) ::close(fd_); // releases the lock
}

} // namespace salto
