#include "evaluator/mpi_pool/mpi_module.hpp"

#include <dlfcn.h>

#include <filesystem>
#include <stdexcept>

namespace eros::evaluator::mpi {

std::vector<std::string> module_candidates() {
  std::error_code error;
  const std::filesystem::path binary = std::filesystem::read_symlink("/proc/self/exe", error);
  if (error) return {};
  const std::filesystem::path folder = binary.parent_path();
  return {(folder / "lib/eros/liberos_mpi.so").string(), (folder.parent_path() / "lib/eros/liberos_mpi.so").string()};
}

std::unique_ptr<Transport> start_mpi() {
  using Start = Transport* (*)(char* error, unsigned long error_size);
  std::string looked, why;
  for (const std::string& candidate : module_candidates()) {
    std::error_code error;
    if (!std::filesystem::is_regular_file(candidate, error)) {
      looked += (looked.empty() ? "" : ", ") + candidate;
      continue;
    }
    // RTLD_GLOBAL: Open MPI's own components, loaded by libmpi later, look up its symbols.
    void* module = ::dlopen(candidate.c_str(), RTLD_NOW | RTLD_GLOBAL);
    if (!module) throw std::runtime_error("cannot load the MPI module '" + candidate + "': " + ::dlerror());
    const auto start = reinterpret_cast<Start>(::dlsym(module, "eros_mpi_start"));
    if (!start) throw std::runtime_error("'" + candidate + "' is not eros's MPI module (no eros_mpi_start)");
    char message[512] = {};
    Transport* transport = start(message, sizeof message);
    if (!transport) throw std::runtime_error(std::string("MPI did not start: ") + message);
    return std::unique_ptr<Transport>(transport);  // the module stays loaded for the process's life
  }
  throw std::runtime_error("this eros has no MPI backend (looked for " + looked +
                           "): install libopenmpi-dev and openmpi-bin, then configure and build again");
}

}  // namespace eros::evaluator::mpi
