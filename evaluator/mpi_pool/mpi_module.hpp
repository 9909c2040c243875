#pragma once
// Starts MPI for `--backend mpi`. MPI lives in a module (liberos_mpi.so, built when CMake
// finds MPI) loaded only here, so that the binary itself neither links nor starts Open MPI:
// `eros eval` and the thread pool start as fast as before and never need mpirun.

#include <memory>
#include <string>
#include <vector>

#include "evaluator/mpi_pool/transport.hpp"

namespace eros::evaluator::mpi {

/// Where the module is looked for, relative to the running binary: `lib/eros/` beside it
/// (the build tree) and `../lib/eros/` (an install prefix).
std::vector<std::string> module_candidates();

/// Loads the module, initialises MPI (MPI_Init_thread, serialized) and returns this rank's
/// end; MPI is finalised when it is destroyed. Throws std::runtime_error naming what is
/// missing when the build has no MPI module or MPI does not start.
std::unique_ptr<Transport> start_mpi();

}  // namespace eros::evaluator::mpi
