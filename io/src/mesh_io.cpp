// read_mesh: the extension picks the format; the format readers check the contents.
#include "weft/io/mesh_io.hpp"

#include "file_bytes.hpp"

namespace weft::io {

TriangleMesh read_mesh(const std::string& path) {
  const std::string extension = lowercase_extension(path);
  if (extension == ".ply") return read_ply(path);
  if (extension == ".obj") return read_obj(path);
  throw file_error(path, "unknown mesh extension '" + extension + "' (weft reads .ply and .obj)");
}

}  // namespace weft::io
