// Test helper: max |a - b| / max |a| over u, v, w of two checkpoints; exits 1
// when it exceeds the tolerance. Usage: compare_checkpoints A.h5 B.h5 TOL
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>

#include "core/hdf5_file.hpp"
#include "core/mpi_comm.hpp"

int main(int argc, char** argv) {
  salto::MpiSession mpi(&argc, &argv);
  if (argc != 4) {
    std::fprintf(stderr, "usage: compare_checkpoints A.h5 B.h5 TOL\n");
    return 2;
  }
  int rc = 0;
  {
    salto::H5File a(argv[1], salto::H5File::Mode::Read, MPI_COMM_SELF);
    salto::H5File b(argv[2], salto::H5File::Mode::Read, MPI_COMM_SELF);
    const double tol = std::atof(argv[3]);
    const double ta = a.read_scalar("time"), tb = b.read_scalar("time");
    const auto ya = a.read_array("grid_y_face");
    salto::GridSpec spec;
    spec.ny = static_cast<int>(ya.size()) - 1;
    // Datasets are [nz][ny][nx]: read them whole on one rank.
    hid_t d = H5Dopen2(a.id(), "u", H5P_DEFAULT);
    hid_t s = H5Dget_space(d);
    hsize_t dims[3];
    H5Sget_simple_extent_dims(s, dims, nullptr);
    H5Sclose(s);
    H5Dclose(d);
    spec.nz = static_cast<int>(dims[0]);
    spec.nx = static_cast<int>(dims[2]);
    salto::ChannelGrid g(spec, 0, 1);
    double worst = 0.0;
    for (const char* name : {"u", "v", "w"}) {
      const int ext = std::string(name) == "v" ? g.ny + 1 : g.ny;
      salto::Field3 fa(g.nx, g.ny, g.nz), fb(g.nx, g.ny, g.nz);
      a.read_field(name, fa, ext, g);
      b.read_field(name, fb, ext, g);
      double diff = 0.0, scale = 0.0;
      for (int k = 0; k < g.nz; ++k)
        for (int j = 0; j < ext; ++j)
          for (int i = 0; i < g.nx; ++i) {
            diff = std::max(diff, std::abs(fa(i, j, k) - fb(i, j, k)));
            scale = std::max(scale, std::abs(fa(i, j, k)));
          }
      const double rel = diff / std::max(scale, 1e-300);
      worst = std::max(worst, rel);
      std::printf("%s: max |a-b| = %.3e, relative %.3e\n", name, diff, rel);
    }
    std::printf("time: %.15g vs %.15g\n", ta, tb);
    if (!(worst <= tol) || std::abs(ta - tb) > 1e-12 * std::max(1.0, std::abs(ta))) {
      std::printf("FAIL: relative difference %.3e above %.1e\n", worst, tol);
      rc = 1;
    } else {
      std::printf("OK: relative difference %.3e within %.1e\n", worst, tol);
    }
  }
  return rc;
}
