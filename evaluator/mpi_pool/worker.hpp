#pragma once
// A worker rank of the pool on MPI: says hello with its thread count, evaluates the jobs
// rank 0 sends on that many threads of its own (each episode in its own world, as in the
// thread pool), answers each by its job id, and stops when told, or when rank 0 has been
// silent for the liveness timeout.

#include "evaluator/mpi_pool/remote_workers.hpp"
#include "evaluator/mpi_pool/transport.hpp"
#include "robot_model/robot_model.hpp"

namespace eros::evaluator::mpi {

/// Returns the process's exit code: 0 when stopped by rank 0, 1 when rank 0 was lost.
int run_worker(const robot_model::RobotModel& model, Transport& transport, int threads,
               const LivenessSettings& liveness = {});

}  // namespace eros::evaluator::mpi
