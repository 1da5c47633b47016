#pragma once
// An output text file that appears whole or not at all: written to NAME.tmp and
// renamed over NAME on commit(), so a run killed mid-write (or a full disk)
// never leaves a truncated summary or profile where a good one was.
#include <filesystem>
#include <fstream>
#include <string>

namespace salto {

class AtomicFile {
public:
  explicit AtomicFile(std::filesystem::path path);
  ~AtomicFile(); // an uncommitted file's temporary is removed; NAME is untouched
  AtomicFile(const AtomicFile&) = delete;
  AtomicFile& operator=(const AtomicFile&) = delete;

  [[nodiscard]] std::ofstream& stream() { return out_; }
  // Flushes, checks every write succeeded (throws OutputError naming the file
  // otherwise; the destructor then removes the temporary) and renames the
  // temporary over the target.
  void commit();

private:
  std::filesystem::path path_, tmp_;
  std::ofstream out_;
  bool committed_ = false;
};

} // namespace salto
