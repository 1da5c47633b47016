#include "core/atomic_file.hpp"

#include <system_error>

#include "core/errors.hpp"

namespace salto {

AtomicFile::AtomicFile(std::filesystem::path path)
    : path_(std::move(path)), tmp_(path_.string() + ".tmp"), out_(tmp_) {
  if (!out_)
    throw OutputError(tmp_.string() + ": cannot create the file (" + system_reason() + ")");
}

AtomicFile::~AtomicFile() {
  if (committed_) return;
  out_.close();
  std::error_code ignored;
  std::filesystem::remove(tmp_, ignored);
}

void AtomicFile::commit() {
  out_.flush();
  const bool written = static_cast<bool>(out_);
  out_.close();
  if (!written || out_.fail())
    throw OutputError(tmp_.string() + ": cannot write the file (" + system_reason() + ")");
  std::error_code ec;
  std::filesystem::rename(tmp_, path_, ec);
  if (ec)
    throw OutputError(path_.string() + ": cannot put the written file in place (" + ec.message() +
                      ")");
  committed_ = true;
}

} // namespace salto
