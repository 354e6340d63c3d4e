// PCD files through PCL's PCDReader/PCDWriter, behind weft's own header check (pcd_header.hpp).
#include "weft/io/pcd_io.hpp"

#include <pcl/PCLPointCloud2.h>
#include <pcl/io/pcd_io.h>

#include <cmath>
#include <cstring>
#include <exception>

#include "file_bytes.hpp"
#include "pcd_header.hpp"
#include "weft/io/pcl_convert.hpp"

namespace weft::io {
namespace {

// The F4 or F8 value of `field` in the point starting at `point`.
float read_coordinate(const std::uint8_t* point, const pcl::PCLPointField& field) {
  if (field.datatype == pcl::PCLPointField::FLOAT64) {
    double value = 0;
    std::memcpy(&value, point + field.offset, sizeof(value));
    return static_cast<float>(value);
  }
  float value = 0;
  std::memcpy(&value, point + field.offset, sizeof(value));
  return value;
}

const pcl::PCLPointField& find_field(const std::string& path, const pcl::PCLPointCloud2& blob, const char* name) {
  for (const pcl::PCLPointField& field : blob.fields) {
    const bool is_float =
        field.datatype == pcl::PCLPointField::FLOAT32 || field.datatype == pcl::PCLPointField::FLOAT64;
    if (field.name == name && is_float) return field;
  }
  throw file_error(path, std::string("PCL read no float field ") + name);
}

// Copies x, y, z out of PCL's packed points; a point with any non-finite coordinate becomes missing.
OrganizedCloud cloud_from_blob(const std::string& path, const pcl::PCLPointCloud2& blob) {
  const pcl::PCLPointField* axes[3] = {&find_field(path, blob, "x"), &find_field(path, blob, "y"),
                                       &find_field(path, blob, "z")};
  OrganizedCloud cloud(static_cast<int>(blob.width), static_cast<int>(blob.height));
  Image<float>* planes[3] = {&cloud.x, &cloud.y, &cloud.z};
  for (int v = 0; v < cloud.height(); ++v) {
    for (int u = 0; u < cloud.width(); ++u) {
      const std::uint8_t* point = blob.data.data() + (static_cast<std::size_t>(v) * blob.width + u) * blob.point_step;
      float xyz[3];
      for (int a = 0; a < 3; ++a) xyz[a] = read_coordinate(point, *axes[a]);
      if (!std::isfinite(xyz[0]) || !std::isfinite(xyz[1]) || !std::isfinite(xyz[2])) continue;
      for (int a = 0; a < 3; ++a) planes[a]->at(u, v) = xyz[a];
    }
  }
  return cloud;
}

}  // namespace

OrganizedCloud read_pcd(const std::string& path) {
  const PcdHeader header = read_pcd_header(path);
  pcl::PCLPointCloud2 blob;
  int status = -1;
  try {
    pcl::PCDReader reader;
    status = reader.read(path, blob);
  } catch (const std::exception& e) {
    throw file_error(path, std::string("PCL cannot read it: ") + e.what());
  }
  if (status < 0)
    throw file_error(path, "PCL cannot read it (corrupt or truncated data, code " + std::to_string(status) + ")");
  const bool as_announced = blob.width == header.width && blob.height == header.height &&
                            blob.data.size() == static_cast<std::size_t>(blob.width) * blob.height * blob.point_step;
  if (!as_announced) {
    throw file_error(path, "PCL read " + std::to_string(blob.width) + "x" + std::to_string(blob.height) + " points (" +
                               std::to_string(blob.data.size()) + " bytes), the header announces " +
                               std::to_string(header.width) + "x" + std::to_string(header.height));
  }
  return cloud_from_blob(path, blob);
}

void write_pcd(const std::string& path, const OrganizedCloud& cloud, PcdEncoding encoding) {
  if (cloud.size() == 0) {
    throw file_error(path, "cannot write an empty " + std::to_string(cloud.width()) + "x" +
                               std::to_string(cloud.height()) + " cloud");
  }
  const pcl::PointCloud<pcl::PointXYZ> points = to_pcl(cloud);
  int status = -1;
  try {
    pcl::PCDWriter writer;
    // 9 significant digits is std::numeric_limits<float>::max_digits10: ascii floats read back exactly.
    if (encoding == PcdEncoding::ascii) status = writer.writeASCII(path, points, 9);
    if (encoding == PcdEncoding::binary) status = writer.writeBinary(path, points);
    if (encoding == PcdEncoding::binary_compressed) status = writer.writeBinaryCompressed(path, points);
  } catch (const std::exception& e) {
    throw file_error(path, std::string("PCL cannot write it: ") + e.what());
  }
  if (status < 0) throw file_error(path, "PCL cannot write it (code " + std::to_string(status) + ")");
}

}  // namespace weft::io
