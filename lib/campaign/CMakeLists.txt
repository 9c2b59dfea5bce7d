# gouge::campaign — grids of experiments, the local process pool and the MPI executor, the merged
# tables. MPI (Debian's libopenmpi-dev) is used when GOUGE_MPI is ON and CMake finds it.
find_package(tomlplusplus REQUIRED)
find_package(nlohmann_json REQUIRED)
target_sources(gouge_campaign PRIVATE campaign.cpp executor.cpp)
target_link_libraries(gouge_campaign PUBLIC gouge_experiment
                      PRIVATE tomlplusplus::tomlplusplus nlohmann_json::nlohmann_json)
if(GOUGE_MPI)
  set(MPI_CXX_SKIP_MPICXX ON)  # MPI's C interface from C++, without the deprecated C++ bindings
  find_package(MPI COMPONENTS CXX)
endif()
if(MPI_CXX_FOUND)
  set(GOUGE_HAVE_MPI ON CACHE INTERNAL "gouge_campaign links MPI")
  target_sources(gouge_campaign PRIVATE mpi.cpp)
  target_link_libraries(gouge_campaign PRIVATE MPI::MPI_CXX)
  message(STATUS "gouge-campaign: MPI executor (MPI ${MPI_CXX_VERSION}, ${MPIEXEC_EXECUTABLE})")
else()
  set(GOUGE_HAVE_MPI OFF CACHE INTERNAL "gouge_campaign links MPI")
  target_sources(gouge_campaign PRIVATE no_mpi.cpp)
  message(STATUS "gouge-campaign: no MPI (GOUGE_MPI=${GOUGE_MPI}); local pool only")
endif()
