// Faults injected by seed and rate (issue 5 part 5): dropped or noisy camera frames, a grasp that slips, an
// IK failure, two garments lifted at once. The same seed and the same sequence of events give the same faults.
#pragma once

#include <array>
#include <cstdint>

namespace weft::hw_emul {

enum class Fault { dropped_frame, noisy_frame, grasp_slip, ik_failure, double_pick };
inline constexpr int fault_kinds = 5;

struct FaultRates {          // probability per event, each in [0, 1]
  double dropped_frame = 0;  // per capture: the camera delivers nothing (weft::Error device_failure)
  double noisy_frame = 0;    // per capture: axial noise ×noisy_frame_factor and scattered missing pixels
  double grasp_slip = 0;     // per successful grasp: the cloth slides out during the next arm motion
  double ik_failure = 0;     // per IK query: the solver reports no solution for a reachable pose
  double double_pick = 0;    // per successful grasp: a second garment under the jaws is lifted as well
};

class FaultInjector {
 public:
  // Throws weft::Error for a rate outside [0, 1] or NaN.
  FaultInjector(std::uint64_t seed, const FaultRates& rates);
  // Decides the next event of this kind. Each kind draws from its own counter-based stream keyed by
  // (seed, kind, event number), so adding camera frames never changes which grasps slip.
  bool occurs(Fault fault);
  int injected(Fault fault) const { return injected_[static_cast<int>(fault)]; }
  std::uint64_t seed() const { return seed_; }

 private:
  std::uint64_t seed_;
  std::array<double, fault_kinds> rates_{};
  std::array<std::uint64_t, fault_kinds> events_{};
  std::array<int, fault_kinds> injected_{};
};

}  // namespace weft::hw_emul
