// GoogleTest main for MPI: every rank runs every test; only rank 0 prints.
#include <gtest/gtest.h>
#include <mpi.h>

#include "core/mpi_comm.hpp"
#include "flow/poisson_petsc.hpp"

int main(int argc, char** argv) {
  salto::MpiSession mpi(&argc, &argv);
  int rc = 0;
  {
    salto::PetscSession petsc;
    ::testing::InitGoogleTest(&argc, argv);
    int rank = 0;
    MPI_Comm_rank(MPI_COMM_WORLD, &rank);
    if (rank != 0) {
      auto& listeners = ::testing::UnitTest::GetInstance()->listeners();
      delete listeners.Release(listeners.default_result_printer());
    }
    rc = RUN_ALL_TESTS();
    // A failure on any rank fails the run.
    MPI_Allreduce(MPI_IN_PLACE, &rc, 1, MPI_INT, MPI_MAX, MPI_COMM_WORLD);
  }
  return rc;
}
