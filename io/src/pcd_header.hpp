// weft's own reading of a PCD header, checked for consistency before PCL's reader sees the file: PCL's
// reader segfaults on garbage or empty files and hangs on a corrupt binary_compressed size field.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "weft/io/pcd_io.hpp"

namespace weft::io {

struct PcdField {
  std::string name;
  int size = 4;     // bytes per element: 1, 2, 4 or 8
  char type = 'F';  // I (signed), U (unsigned) or F (float)
  int count = 1;    // elements per point
};

struct PcdHeader {
  std::vector<PcdField> fields;
  std::int64_t width = 0;
  std::int64_t height = 0;
  std::int64_t points = 0;
  PcdEncoding encoding = PcdEncoding::ascii;
  std::size_t data_offset = 0;  // byte where the data starts, just after the DATA line
  std::size_t point_size = 0;   // bytes per point in binary encodings: sum of size · count

  const PcdField* find(const std::string& name) const;
};

// Parses the header of `path` and checks it: consistent field lists, WIDTH·HEIGHT = POINTS, an organized
// cloud (HEIGHT > 1), F4 or F8 x, y and z fields, and (binary encodings) enough bytes for the data it
// announces. Every failure is a file_error naming what is wrong.
PcdHeader read_pcd_header(const std::string& path);

}  // namespace weft::io
