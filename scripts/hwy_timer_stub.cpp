// Preloaded under callgrind by scripts/cosim_bench.sh. Highway's library measures its timer
// when it loads, with RDTSCP, which valgrind 3.19 does not decode on a host whose CPUID lacks it;
// these definitions stand in for that measurement. erp never reads Highway's timer, and the
// count is taken inside the array model's evaluation alone.
#include <cstdint>

namespace hwy {
namespace platform {

std::uint64_t TimerResolution() { return 1; }
double InvariantTicksPerSecond() { return 1e9; }

}  // namespace platform
}  // namespace hwy
