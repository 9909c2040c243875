#include "cli/common.hpp"

namespace eros::cli {
int bench_command(int, char**) { return 1; }
}  // namespace eros::cli
