#include "core/hdf5_file.hpp"

#include <sys/resource.h>
#include <sys/statvfs.h>

#include <cmath>
#include <filesystem>
#include <stdexcept>

#include "core/errors.hpp"
#include "core/mpi_comm.hpp"

namespace salto {

namespace {
// HDF5 says little of why a write failed, and the MPI-IO layer under it
// clears errno on its way out: the two causes a user can mend are looked up.
std::string why_not_written(const std::string& path) {
  struct rlimit limit {};
  if (getrlimit(RLIMIT_FSIZE, &limit) == 0 && limit.rlim_cur != RLIM_INFINITY) {
    std::error_code ec;
    if (std::filesystem::file_size(path, ec) + (1U << 20) > limit.rlim_cur)
      return "the file-size limit (ulimit -f) of " +
             std::to_string(static_cast<unsigned long long>(limit.rlim_cur)) + " bytes";
  }
  const std::filesystem::path folder = std::filesystem::path(path).parent_path();
  struct statvfs fs {};
  if (statvfs(folder.empty() ? "." : folder.c_str(), &fs) == 0 &&
      static_cast<double>(fs.f_bavail) * static_cast<double>(fs.f_frsize) < 1048576.0)
    return "no space left on the device";
  if (!std::filesystem::is_directory(folder.empty() ? "." : folder)) return "its folder is gone";
  const std::string reason = system_reason();
  return reason.empty() ? "the HDF5 library refused it" : reason;
}
} // namespace

H5File::H5File(const std::string& path, Mode mode, MPI_Comm comm) : comm_(comm), path_(path) {
  H5Handle fapl(H5Pcreate(H5P_FILE_ACCESS), H5Pclose);
  H5Pset_fapl_mpio(fapl.get(), comm, MPI_INFO_NULL);
  H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr); // errors become exceptions below
  const hid_t id =
      mode == Mode::Create
          ? H5Fcreate(path.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, fapl.get())
          : H5Fopen(path.c_str(), mode == Mode::Append ? H5F_ACC_RDWR : H5F_ACC_RDONLY, fapl.get());
  if (id < 0) {
    if (mode == Mode::Read) throw InputError(path + ": cannot open as an HDF5 file");
    throw OutputError(path + ": cannot create the file (" + why_not_written(path) + ")");
  }
  file_ = H5Handle(id, H5Fclose);
}

namespace {
struct SlabSelection {
  H5Handle file_space, mem_space;
};

SlabSelection select_slab(const ChannelGrid& g, int ny_extent, hid_t file_space_id) {
  SlabSelection s;
  s.file_space = H5Handle(file_space_id, H5Sclose);
  const hsize_t start[3] = {static_cast<hsize_t>(g.k0), 0, 0};
  const hsize_t count[3] = {static_cast<hsize_t>(g.nz_local), static_cast<hsize_t>(ny_extent),
                            static_cast<hsize_t>(g.nx)};
  H5Sselect_hyperslab(s.file_space.get(), H5S_SELECT_SET, start, nullptr, count, nullptr);
  s.mem_space = H5Handle(H5Screate_simple(3, count, nullptr), H5Sclose);
  return s;
}

H5Handle intermediate_groups() {
  H5Handle lcpl(H5Pcreate(H5P_LINK_CREATE), H5Pclose);
  H5Pset_create_intermediate_group(lcpl.get(), 1);
  return lcpl;
}

H5Handle collective_transfer() {
  H5Handle dxpl(H5Pcreate(H5P_DATASET_XFER), H5Pclose);
  H5Pset_dxpl_mpio(dxpl.get(), H5FD_MPIO_COLLECTIVE);
  return dxpl;
}
} // namespace

void H5File::write_field(const std::string& name, const Field3& f, int ny_extent,
                         const ChannelGrid& g) {
  const hsize_t dims[3] = {static_cast<hsize_t>(g.nz), static_cast<hsize_t>(ny_extent),
                           static_cast<hsize_t>(g.nx)};
  H5Handle space(H5Screate_simple(3, dims, nullptr), H5Sclose);
  const H5Handle lcpl = intermediate_groups();
  H5Handle dset(H5Dcreate2(file_.get(), name.c_str(), H5T_NATIVE_DOUBLE, space.get(), lcpl.get(),
                           H5P_DEFAULT, H5P_DEFAULT),
                H5Dclose);
  if (!dset.valid())
    throw OutputError(path_ + ": cannot create dataset " + name + " (" + why_not_written(path_) +
                      ")");
  std::vector<double> buffer(static_cast<std::size_t>(g.nz_local) * ny_extent * g.nx);
  std::size_t n = 0;
  for (int k = 0; k < g.nz_local; ++k)
    for (int j = 0; j < ny_extent; ++j)
      for (int i = 0; i < g.nx; ++i)
        buffer[n++] = f(i, j, k);
  SlabSelection sel = select_slab(g, ny_extent, H5Dget_space(dset.get()));
  H5Handle dxpl = collective_transfer();
  if (H5Dwrite(dset.get(), H5T_NATIVE_DOUBLE, sel.mem_space.get(), sel.file_space.get(), dxpl.get(),
               buffer.data()) < 0)
    throw OutputError(path_ + ": cannot write dataset " + name + " (" + why_not_written(path_) +
                      ")");
}

H5Handle H5File::open_dataset(const std::string& name) const {
  H5Handle dset(H5Dopen2(file_.get(), name.c_str(), H5P_DEFAULT), H5Dclose);
  if (!dset.valid()) throw InputError(path_ + ": no dataset '" + name + "'");
  // salto writes 8-byte floats, stored whole: a corrupt header can claim an
  // element type or a layout (gigabyte elements, chunks) that makes libhdf5
  // allocate and fill gigabytes of conversion buffers before it fails.
  const H5Handle type(H5Dget_type(dset.get()), H5Tclose);
  const H5Handle dcpl(H5Dget_create_plist(dset.get()), H5Pclose);
  if (!type.valid() || H5Tget_class(type.get()) != H5T_FLOAT || H5Tget_size(type.get()) != 8)
    throw InputError(path_ + ": dataset '" + name +
                     "' does not hold 8-byte floats (a corrupt or foreign file)");
  if (!dcpl.valid() || H5Pget_layout(dcpl.get()) != H5D_CONTIGUOUS)
    throw InputError(
        path_ + ": dataset '" + name +
        "' is not stored contiguously, as salto writes it (a corrupt or foreign file)");
  return dset;
}

void H5File::read_field(const std::string& name, Field3& f, int ny_extent, const ChannelGrid& g) {
  const H5Handle dset = open_dataset(name);
  H5Handle space(H5Dget_space(dset.get()), H5Sclose);
  hsize_t dims[3] = {0, 0, 0};
  if (H5Sget_simple_extent_ndims(space.get()) != 3 ||
      H5Sget_simple_extent_dims(space.get(), dims, nullptr) != 3 ||
      dims[0] != static_cast<hsize_t>(g.nz) || dims[1] != static_cast<hsize_t>(ny_extent) ||
      dims[2] != static_cast<hsize_t>(g.nx))
    throw InputError(path_ + ": dataset '" + name + "' does not match the case grid (nx, ny, nz)");
  SlabSelection sel = select_slab(g, ny_extent, H5Dget_space(dset.get()));
  std::vector<double> buffer(static_cast<std::size_t>(g.nz_local) * ny_extent * g.nx);
  H5Handle dxpl = collective_transfer();
  if (H5Dread(dset.get(), H5T_NATIVE_DOUBLE, sel.mem_space.get(), sel.file_space.get(), dxpl.get(),
              buffer.data()) < 0)
    throw InputError(path_ + ": cannot read dataset '" + name + "'");
  refuse_nonfinite(name, buffer, true);
  std::size_t n = 0;
  for (int k = 0; k < g.nz_local; ++k)
    for (int j = 0; j < ny_extent; ++j)
      for (int i = 0; i < g.nx; ++i)
        f(i, j, k) = buffer[n++];
}

void H5File::write_array(const std::string& name, const std::vector<double>& values,
                         std::size_t cols) {
  write_rows(name, values.data(), values.size(), cols);
}

void H5File::write_root_array(const std::string& name, const std::vector<double>& values,
                              std::size_t cols) {
  auto count = static_cast<unsigned long long>(values.size());
  MPI_Bcast(&count, 1, MPI_UNSIGNED_LONG_LONG, 0, comm_);
  write_rows(name, values.data(), static_cast<std::size_t>(count), cols);
}

void H5File::write_text(const std::string& name, const std::string& text) {
  write_root_array(name, std::vector<double>(text.begin(), text.end()));
}

std::string H5File::read_text(const std::string& name) {
  const std::vector<double> codes = read_array(name);
  std::string text;
  text.reserve(codes.size());
  for (const double c : codes) {
    if (c < -128.0 || c > 255.0 || c != std::floor(c))
      throw InputError(path_ + ": dataset '" + name + "' is not text (a corrupt file)");
    text.push_back(static_cast<char>(static_cast<int>(c)));
  }
  return text;
}

void H5File::write_rows(const std::string& name, const double* values, std::size_t count,
                        std::size_t cols) {
  const int rank_dims = cols > 1 ? 2 : 1;
  const hsize_t dims[2] = {cols > 1 ? count / cols : count, cols};
  H5Handle space(H5Screate_simple(rank_dims, dims, nullptr), H5Sclose);
  const H5Handle lcpl = intermediate_groups();
  H5Handle dset(H5Dcreate2(file_.get(), name.c_str(), H5T_NATIVE_DOUBLE, space.get(), lcpl.get(),
                           H5P_DEFAULT, H5P_DEFAULT),
                H5Dclose);
  if (!dset.valid())
    throw OutputError(path_ + ": cannot create dataset " + name + " (" + why_not_written(path_) +
                      ")");
  if (count == 0) return; // every rank knows: nothing to write
  // Rank 0 writes; the others take part in the collective call with nothing.
  int rank = 0;
  MPI_Comm_rank(comm_, &rank);
  H5Handle file_space(H5Dget_space(dset.get()), H5Sclose);
  H5Handle mem_space(H5Screate_simple(rank_dims, dims, nullptr), H5Sclose);
  if (rank != 0) {
    H5Sselect_none(file_space.get());
    H5Sselect_none(mem_space.get());
  }
  H5Handle dxpl = collective_transfer();
  if (H5Dwrite(dset.get(), H5T_NATIVE_DOUBLE, mem_space.get(), file_space.get(), dxpl.get(),
               values) < 0)
    throw OutputError(path_ + ": cannot write dataset " + name + " (" + why_not_written(path_) +
                      ")");
}

std::vector<double> H5File::read_array(const std::string& name) {
  const H5Handle dset = open_dataset(name);
  H5Handle space(H5Dget_space(dset.get()), H5Sclose);
  const hssize_t n = H5Sget_simple_extent_npoints(space.get());
  // salto's files store their datasets whole and uncompressed: a size the
  // file cannot hold is a corrupt header, refused before it is allocated.
  std::error_code ec;
  const auto file_bytes = std::filesystem::file_size(path_, ec);
  if (n < 0 || (!ec && static_cast<double>(n) * sizeof(double) > static_cast<double>(file_bytes)))
    throw InputError(path_ + ": dataset '" + name + "' claims " +
                     (n < 0 ? std::string("no readable size") : std::to_string(n) + " values") +
                     ", more than the file holds (a corrupt file)");
  std::vector<double> values(static_cast<std::size_t>(n));
  if (values.empty()) return values;
  H5Handle dxpl = collective_transfer();
  if (H5Dread(dset.get(), H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, dxpl.get(), values.data()) < 0)
    throw InputError(path_ + ": cannot read dataset '" + name + "'");
  refuse_nonfinite(name, values, false);
  return values;
}

void H5File::refuse_nonfinite(const std::string& name, const std::vector<double>& values,
                              bool slab) const {
  long long bad = count_nonfinite(values.data(), values.size());
  // A slab is this rank's part: every rank must throw, or the others would wait.
  if (slab) bad = Comm(comm_).sum(bad);
  if (bad > 0)
    throw InputError(path_ + ": dataset '" + name + "' holds " + std::to_string(bad) +
                     " non-finite value(s) (NaN or infinity): a corrupt state, refused");
}

double H5File::read_scalar(const std::string& name) {
  const auto v = read_array(name);
  if (v.size() != 1) throw InputError(path_ + ": '" + name + "' is not a scalar");
  return v[0];
}

bool H5File::has(const std::string& name) const {
  return H5Lexists(file_.get(), name.c_str(), H5P_DEFAULT) > 0;
}

void H5File::close() {
  const hid_t id = file_.release();
  if (id >= 0 && H5Fclose(id) < 0)
    throw OutputError(path_ + ": cannot finish the file (" + why_not_written(path_) + ")");
}

void write_hdf5_atomically(const std::string& path, MPI_Comm comm,
                           const std::function<void(H5File&)>& write) {
  const std::string tmp = path + ".tmp";
  try {
    errno = 0;
    H5File f(tmp, H5File::Mode::Create, comm);
    write(f);
    f.close();
  } catch (...) {
    // A failed write leaves the file it replaces, and no temporary beside it.
    std::error_code ignored;
    if (Comm(comm).is_root()) std::filesystem::remove(tmp, ignored);
    throw;
  }
  std::string why; // the root's rename
  if (Comm(comm).is_root()) {
    std::error_code ec;
    std::filesystem::rename(tmp, path, ec);
    if (ec) {
      why = ec.message();
      std::filesystem::remove(tmp, ec);
    }
  }
  if (Comm(comm).sum(static_cast<long long>(why.empty() ? 0 : 1)) > 0)
    throw OutputError(path + ": cannot put the written file in place (" +
                      (why.empty() ? "see rank 0" : why) + ")");
}

} // namespace salto
