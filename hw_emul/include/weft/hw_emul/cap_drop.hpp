// A knit cap dropped on the table as in seed 004 §V-B.3: "held the knit cap in the middle at different
// orientations and dropped it from a height of about 50 cm", simulated until it lies still.
#pragma once

#include <Eigen/Core>
#include <cstdint>

#include "weft/hw_emul/cloth_simulation.hpp"
#include "weft/hw_emul/garment.hpp"

namespace weft::hw_emul {

// `cap` (any garment in its rest shape) turned to a seeded uniformly random orientation, its centre
// `height_m` above the table point `centre`, dropped and settled. Returns it in its settled, world-frame
// shape with its rest shape kept. Throws weft::Error for a height under 5 cm or over 1.5 m.
Garment dropped_cap(const Garment& cap, const Eigen::Vector2f& centre, std::uint64_t seed, float height_m = 0.5f,
                    const ClothParameters& parameters = {});

// The direction (x, y, unit) from the middle of the lying cap's points to the middle of its opening's rim:
// which way the opening points, the decision seed 004 §V-B.2 leaves to the user.
Eigen::Vector2d opening_heading(const Garment& cap);

}  // namespace weft::hw_emul
