// The organized cloud of a profiling input: a depth frame in mm seen by a Kinect-like camera centred on it.
#pragma once

#include <cstdint>

#include "weft/core/image.hpp"
#include "weft/core/point_cloud.hpp"

namespace weft::harness {

OrganizedCloud profile_cloud(ConstImageView<std::uint16_t> depth_mm);

}  // namespace weft::harness
