// MpiWorld with MPI (built when CMake finds MPI and GOUGE_MPI is on).
#include <gouge/campaign/executor.hpp>

// the C interface only: OpenMPI's and MPICH's mpi.h otherwise pull in their C++ bindings
#define OMPI_SKIP_MPICXX 1
#define MPICH_SKIP_MPICXX 1
#include <mpi.h>

namespace gouge::campaign {

bool mpi_built() noexcept { return true; }

MpiWorld::MpiWorld(int& argc, char**& argv) {
  MPI_Init(&argc, &argv);
  MPI_Comm_rank(MPI_COMM_WORLD, &rank_);
  MPI_Comm_size(MPI_COMM_WORLD, &size_);
}

MpiWorld::~MpiWorld() { MPI_Finalize(); }

int MpiWorld::max(int value) const {
  int out = value;
  MPI_Allreduce(&value, &out, 1, MPI_INT, MPI_MAX, MPI_COMM_WORLD);
  return out;
}

}  // namespace gouge::campaign
