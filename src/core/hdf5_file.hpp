#pragma once
// Parallel HDF5 (MPI-IO) access to slab-decomposed fields, with RAII handles.
// Datasets are stored C-ordered as [z][y][x], each rank writing its z-slab.
#include <hdf5.h>
#include <mpi.h>

#include <functional>
#include <string>
#include <vector>

#include "core/field.hpp"
#include "core/grid.hpp"

namespace salto {

class H5Handle {
public:
  H5Handle() = default;
  H5Handle(hid_t id, herr_t (*close)(hid_t)) : id_(id), close_(close) {}
  ~H5Handle() { reset(); }
  H5Handle(H5Handle&& o) noexcept : id_(o.id_), close_(o.close_) { o.id_ = -1; }
  H5Handle& operator=(H5Handle&& o) noexcept {
    if (this != &o) {
      reset();
      id_ = o.id_;
      close_ = o.close_;
      o.id_ = -1;
    }
    return *this;
  }
  H5Handle(const H5Handle&) = delete;
  H5Handle& operator=(const H5Handle&) = delete;
  [[nodiscard]] hid_t get() const { return id_; }
  [[nodiscard]] bool valid() const { return id_ >= 0; }
  void reset() {
    if (id_ >= 0 && close_) close_(id_);
    id_ = -1;
  }
  // The id, no longer closed by this handle.
  [[nodiscard]] hid_t release() {
    const hid_t id = id_;
    id_ = -1;
    return id;
  }

private:
  hid_t id_ = -1;
  herr_t (*close_)(hid_t) = nullptr;
};

class H5File {
public:
  enum class Mode { Create, Read, Append };
  H5File(const std::string& path, Mode mode, MPI_Comm comm);

  // Dataset names may contain '/': the groups are created as needed.
  // Writes rows j in [0, ny_extent) of the slab (ny_extent = ny for centred
  // and x/z-face fields, ny + 1 for v).
  void write_field(const std::string& name, const Field3& f, int ny_extent, const ChannelGrid& g);
  void read_field(const std::string& name, Field3& f, int ny_extent, const ChannelGrid& g);
  // Small replicated arrays and scalars (every rank passes the same values).
  // cols > 1 stores a (size/cols) x cols table.
  void write_array(const std::string& name, const std::vector<double>& values,
                   std::size_t cols = 1);
  [[nodiscard]] std::vector<double> read_array(const std::string& name);
  // An array only the root holds (what the other ranks pass is ignored, its
  // size included): records gathered onto the root.
  void write_root_array(const std::string& name, const std::vector<double>& values,
                        std::size_t cols = 1);
  // The root's text, stored as its byte values, so that reading it back goes
  // through read_array's checks like every other dataset.
  void write_text(const std::string& name, const std::string& text);
  [[nodiscard]] std::string read_text(const std::string& name);
  void write_scalar(const std::string& name, double value) { write_array(name, {value}); }
  [[nodiscard]] double read_scalar(const std::string& name);
  [[nodiscard]] bool has(const std::string& name) const;
  [[nodiscard]] hid_t id() const { return file_.get(); }
  // Closes the file now, so that what the close writes can fail aloud
  // (OutputError naming the file); the destructor cannot say.
  void close();

private:
  // Rows of `cols` values, `count` values in all (the same on every rank);
  // rank 0's `values` are written.
  void write_rows(const std::string& name, const double* values, std::size_t count,
                  std::size_t cols);
  // The dataset, refused (InputError) unless it holds contiguous 8-byte floats.
  [[nodiscard]] H5Handle open_dataset(const std::string& name) const;
  // Every value salto stores is finite: a NaN or an infinity read back is a
  // corrupt file (InputError naming it and the dataset). `slab`: the values are
  // this rank's part of a field, so the count is summed over the ranks.
  void refuse_nonfinite(const std::string& name, const std::vector<double>& values,
                        bool slab) const;
  H5Handle file_;
  MPI_Comm comm_;
  std::string path_;
};

// Writes `path` through `write` as PATH.tmp, renamed when whole, so a crash
// never leaves a broken file under the name (collective).
void write_hdf5_atomically(const std::string& path, MPI_Comm comm,
                           const std::function<void(H5File&)>& write);

} // namespace salto
