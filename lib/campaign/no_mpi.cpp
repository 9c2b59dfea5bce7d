// MpiWorld without MPI: gouge-campaign then runs on the local pool only.
#include <gouge/campaign/executor.hpp>

#include <stdexcept>

namespace gouge::campaign {

bool mpi_built() noexcept { return false; }

MpiWorld::MpiWorld(int&, char**&) {
  throw std::runtime_error("this gouge-campaign was built without MPI (configure with GOUGE_MPI=ON and an MPI "
                           "installation, e.g. Debian's libopenmpi-dev); run it without mpirun for the local pool");
}

MpiWorld::~MpiWorld() = default;

int MpiWorld::max(int value) const { return value; }

}  // namespace gouge::campaign
