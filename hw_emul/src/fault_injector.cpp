// Counter-based fault decisions.
#include "weft/hw_emul/fault_injector.hpp"

#include <cmath>

#include "weft/core/error.hpp"

namespace weft::hw_emul {
namespace {

std::uint64_t mix(std::uint64_t x) {  // SplitMix64's finalizer: a good hash of a counter
  x += 0x9E3779B97F4A7C15ULL;
  x = (x ^ (x >> 30)) * 0xBF58476D1CE4E5B9ULL;
  x = (x ^ (x >> 27)) * 0x94D049BB133111EBULL;
  return x ^ (x >> 31);
}

}  // namespace

FaultInjector::FaultInjector(std::uint64_t seed, const FaultRates& r) : seed_(seed) {
  rates_ = {r.dropped_frame, r.noisy_frame, r.grasp_slip, r.ik_failure, r.double_pick};
  for (double rate : rates_) {
    require(rate >= 0 && rate <= 1, ErrorCode::invalid_argument, "fault rates must lie in [0, 1]");
  }
}

bool FaultInjector::occurs(Fault fault) {
  const int k = static_cast<int>(fault);
  const std::uint64_t event = events_[k]++;
  const double u =
      static_cast<double>(mix(seed_ ^ mix((event << 3) | static_cast<std::uint64_t>(k))) >> 11) * 0x1.0p-53;
  const bool happens = u < rates_[k];
  injected_[k] += happens ? 1 : 0;
  return happens;
}

}  // namespace weft::hw_emul
