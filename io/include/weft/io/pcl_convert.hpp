// Conversions between weft's organized cloud and PCL's pcl::PointCloud<pcl::PointXYZ>.
#pragma once

#include <pcl/point_cloud.h>
#include <pcl/point_types.h>

#include "weft/core/point_cloud.hpp"

namespace weft::io {

// Keeps the organization (width, height, row-major points); is_dense is false when any point is missing.
pcl::PointCloud<pcl::PointXYZ> to_pcl(const OrganizedCloud& cloud);

// Rejects unorganized clouds (height 1) and clouds whose point count disagrees with width·height. A point
// with any non-finite coordinate becomes a missing point (NaN in x, y and z), as OrganizedCloud requires.
OrganizedCloud from_pcl(const pcl::PointCloud<pcl::PointXYZ>& cloud);

}  // namespace weft::io
