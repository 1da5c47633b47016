// HDF5 reads: a dataset salto did not write the way it writes its own
// (another element type, chunked storage) is refused as an InputError before
// libhdf5 sizes conversion buffers from the file's header; one holding a NaN
// or an infinity after it is read.
#include <gtest/gtest.h>
#include <mpi.h>
#include <unistd.h>

#include <cstdio>
#include <limits>
#include <string>
#include <vector>

#include "core/errors.hpp"
#include "core/hdf5_file.hpp"

using salto::H5File;
using salto::H5Handle;

namespace {
std::string scratch_path() {
  return "/tmp/salto_h5test_" + std::to_string(getpid()) + ".h5";
}

// One dataset of four values of the given type and creation properties,
// written with plain serial HDF5 (as a foreign tool would).
void write_foreign(const std::string& path, hid_t type, hid_t dcpl,
                   const std::vector<double>& v = {1.0, 2.0, 3.0, 4.0}) {
  const H5Handle file(H5Fcreate(path.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT), H5Fclose);
  const hsize_t dims[1] = {4};
  const H5Handle space(H5Screate_simple(1, dims, nullptr), H5Sclose);
  const H5Handle dset(
      H5Dcreate2(file.get(), "values", type, space.get(), H5P_DEFAULT, dcpl, H5P_DEFAULT),
      H5Dclose);
  H5Dwrite(dset.get(), H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, v.data());
}

std::string read_error(const std::string& path) {
  try {
    H5File f(path, H5File::Mode::Read, MPI_COMM_SELF);
    (void)f.read_array("values");
  } catch (const salto::InputError& e) {
    return e.what();
  }
  return "";
}
} // namespace

TEST(Hdf5File, ReadsItsOwnLayout) {
  const std::string path = scratch_path();
  write_foreign(path, H5T_IEEE_F64LE, H5P_DEFAULT);
  H5File f(path, H5File::Mode::Read, MPI_COMM_SELF);
  EXPECT_EQ(f.read_array("values"), (std::vector<double>{1.0, 2.0, 3.0, 4.0}));
  std::remove(path.c_str());
}

TEST(Hdf5File, RefusesAnotherElementType) {
  const std::string path = scratch_path();
  for (const hid_t type : {H5T_IEEE_F32LE, H5T_STD_I64LE}) {
    write_foreign(path, type, H5P_DEFAULT);
    EXPECT_NE(read_error(path).find("does not hold 8-byte floats"), std::string::npos);
  }
  std::remove(path.c_str());
}

TEST(Hdf5File, RefusesChunkedStorage) {
  const std::string path = scratch_path();
  const H5Handle dcpl(H5Pcreate(H5P_DATASET_CREATE), H5Pclose);
  const hsize_t chunk[1] = {2};
  H5Pset_chunk(dcpl.get(), 1, chunk);
  write_foreign(path, H5T_IEEE_F64LE, dcpl.get());
  EXPECT_NE(read_error(path).find("not stored contiguously"), std::string::npos);
  std::remove(path.c_str());
}

TEST(Hdf5File, RefusesNonFiniteValues) {
  const std::string path = scratch_path();
  for (const double bad :
       {std::numeric_limits<double>::quiet_NaN(), -std::numeric_limits<double>::infinity()}) {
    write_foreign(path, H5T_IEEE_F64LE, H5P_DEFAULT, {1.0, bad, 3.0, 4.0});
    const std::string e = read_error(path);
    EXPECT_NE(e.find("dataset 'values' holds 1 non-finite value"), std::string::npos) << e;
    EXPECT_NE(e.find(path), std::string::npos) << e;
  }
  std::remove(path.c_str());
}
