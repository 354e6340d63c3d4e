// Organized point clouds in PCL's PCD format (ascii, binary and binary_compressed).
#pragma once

#include <string>

#include "weft/core/point_cloud.hpp"

namespace weft::io {

enum class PcdEncoding { ascii, binary, binary_compressed };

// Reads the x, y, z fields (F4 or F8) of an organized PCD; other fields (rgba, normals) are ignored. The
// header is checked before PCL sees the file, since PCL's reader crashes or hangs on some corrupt headers.
// Rejected with ErrorCode::bad_file: missing or unreadable files, corrupt or inconsistent headers, missing
// x/y/z, unorganized clouds (HEIGHT 1) and truncated or undecodable data.
OrganizedCloud read_pcd(const std::string& path);

// Writes x, y, z as F4 fields; ascii uses 9 significant digits, so every float reads back exactly.
void write_pcd(const std::string& path, const OrganizedCloud& cloud,
               PcdEncoding encoding = PcdEncoding::binary_compressed);

}  // namespace weft::io
