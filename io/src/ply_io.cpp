// PLY (Turk, "The PLY Polygon File Format"): a text header of elements and typed properties, then the body
// in ascii or binary little endian. Parsed here, strictly, because no PLY library ships with Debian 12.
#include <algorithm>
#include <array>
#include <bit>
#include <charconv>
#include <cstdint>
#include <cstring>
#include <optional>
#include <span>
#include <sstream>
#include <string_view>

#include "file_bytes.hpp"
#include "polygon.hpp"
#include "weft/io/mesh_io.hpp"

namespace weft::io {
namespace {

static_assert(std::endian::native == std::endian::little,
              "the binary PLY reader and writer assume a little-endian host");

enum class PlyType { int8, uint8, int16, uint16, int32, uint32, float32, float64 };

struct PlyProperty {
  std::string name;
  PlyType type = PlyType::float32;
  bool is_list = false;
  PlyType count_type = PlyType::uint8;  // lists only
};

struct PlyElement {
  std::string name;
  std::uint64_t count = 0;
  std::vector<PlyProperty> properties;

  int find(std::string_view property) const {
    for (std::size_t i = 0; i < properties.size(); ++i) {
      if (properties[i].name == property) return static_cast<int>(i);
    }
    return -1;
  }
};

struct PlyHeader {
  bool binary = false;
  std::vector<PlyElement> elements;
  std::size_t body_offset = 0;
};

std::optional<PlyType> parse_type(std::string_view name) {
  if (name == "char" || name == "int8") return PlyType::int8;
  if (name == "uchar" || name == "uint8") return PlyType::uint8;
  if (name == "short" || name == "int16") return PlyType::int16;
  if (name == "ushort" || name == "uint16") return PlyType::uint16;
  if (name == "int" || name == "int32") return PlyType::int32;
  if (name == "uint" || name == "uint32") return PlyType::uint32;
  if (name == "float" || name == "float32") return PlyType::float32;
  if (name == "double" || name == "float64") return PlyType::float64;
  return std::nullopt;
}

bool is_integer(PlyType type) { return type != PlyType::float32 && type != PlyType::float64; }

std::size_t size_of(PlyType type) {
  switch (type) {
    case PlyType::int8:
    case PlyType::uint8: return 1;
    case PlyType::int16:
    case PlyType::uint16: return 2;
    case PlyType::int32:
    case PlyType::uint32:
    case PlyType::float32: return 4;
    case PlyType::float64: return 8;
  }
  return 0;
}

// ---- header -------------------------------------------------------------------------------------------

PlyType require_type(const std::string& path, const std::string& name, int line) {
  const std::optional<PlyType> type = parse_type(name);
  if (!type)
    throw file_error(path, "corrupt PLY header, line " + std::to_string(line) + ": unknown type '" + name + "'");
  return *type;
}

void parse_property(const std::string& path, const std::vector<std::string>& words, int line, PlyHeader& header) {
  if (header.elements.empty()) throw file_error(path, "corrupt PLY header: a property before any element");
  PlyProperty property;
  if (words.size() == 5 && words[1] == "list") {
    property.is_list = true;
    property.count_type = require_type(path, words[2], line);
    property.type = require_type(path, words[3], line);
    property.name = words[4];
    if (!is_integer(property.count_type))
      throw file_error(path, "corrupt PLY header: list " + property.name + " has a float count");
  } else if (words.size() == 3 && words[1] != "list") {
    property.type = require_type(path, words[1], line);
    property.name = words[2];
  } else {
    throw file_error(path, "corrupt PLY header, line " + std::to_string(line) + ": malformed property");
  }
  header.elements.back().properties.push_back(property);
}

void parse_element(const std::string& path, const std::vector<std::string>& words, int line, PlyHeader& header) {
  PlyElement element;
  bool count_ok = false;
  if (words.size() == 3) {
    const char* end = words[2].data() + words[2].size();
    const auto [ptr, ec] = std::from_chars(words[2].data(), end, element.count);
    count_ok = ec == std::errc() && ptr == end;
  }
  if (!count_ok) throw file_error(path, "corrupt PLY header, line " + std::to_string(line) + ": malformed element");
  element.name = words[1];
  for (const PlyElement& other : header.elements) {
    if (other.name == element.name) throw file_error(path, "corrupt PLY header: element " + element.name + " twice");
  }
  header.elements.push_back(element);
}

void parse_format(const std::string& path, const std::vector<std::string>& words, PlyHeader& header) {
  if (words.size() == 3 && words[1] == "ascii") return;
  if (words.size() == 3 && words[1] == "binary_little_endian") {
    header.binary = true;
    return;
  }
  if (words.size() == 3 && words[1] == "binary_big_endian") {
    throw file_error(path, "binary_big_endian PLY is not supported (ascii and binary_little_endian are)");
  }
  throw file_error(path, "corrupt PLY header: unknown format line");
}

PlyHeader parse_header(const std::string& path, std::string_view bytes) {
  if (bytes.substr(0, 4) != "ply\n" && bytes.substr(0, 5) != "ply\r\n")
    throw file_error(path, "not a PLY file (no 'ply' magic)");
  PlyHeader header;
  bool has_format = false;
  std::size_t at = 0;
  for (int line = 1;; ++line) {
    const std::size_t end = bytes.find('\n', at);
    if (end == std::string_view::npos) throw file_error(path, "truncated PLY: no end_header");
    std::istringstream in{std::string(bytes.substr(at, end - at))};
    at = end + 1;
    std::vector<std::string> words;
    for (std::string word; in >> word;) words.push_back(word);
    if (line == 1 || words.empty() || words[0] == "comment" || words[0] == "obj_info") continue;
    if (words[0] == "end_header") break;
    if (words[0] == "format") {
      parse_format(path, words, header);
      has_format = true;
    } else if (words[0] == "element") {
      parse_element(path, words, line, header);
    } else if (words[0] == "property") {
      parse_property(path, words, line, header);
    } else {
      throw file_error(path,
                       "corrupt PLY header, line " + std::to_string(line) + ": unknown keyword '" + words[0] + "'");
    }
  }
  if (!has_format) throw file_error(path, "corrupt PLY header: no format line");
  header.body_offset = at;
  return header;
}

// ---- body ---------------------------------------------------------------------------------------------

// Reads little-endian values from the binary body; nullopt when the body ends first.
class BinaryCursor {
 public:
  explicit BinaryCursor(std::string_view body) : body_(body) {}

  std::optional<double> next(PlyType type) {
    const std::size_t size = size_of(type);
    if (body_.size() - at_ < size) return std::nullopt;
    const char* p = body_.data() + at_;
    at_ += size;
    switch (type) {
      case PlyType::int8: return load<std::int8_t>(p);
      case PlyType::uint8: return load<std::uint8_t>(p);
      case PlyType::int16: return load<std::int16_t>(p);
      case PlyType::uint16: return load<std::uint16_t>(p);
      case PlyType::int32: return load<std::int32_t>(p);
      case PlyType::uint32: return load<std::uint32_t>(p);
      case PlyType::float32: return load<float>(p);
      case PlyType::float64: return load<double>(p);
    }
    return std::nullopt;
  }
  std::string failure() const { return "the file ends early (truncated)"; }
  std::optional<std::string> trailing() const {
    if (at_ == body_.size()) return std::nullopt;
    return std::to_string(body_.size() - at_) + " bytes follow the last element (header and data disagree)";
  }

 private:
  template <class T>
  static double load(const char* p) {
    T value;
    std::memcpy(&value, p, sizeof(T));
    return static_cast<double>(value);
  }

  std::string_view body_;
  std::size_t at_ = 0;
};

// Reads whitespace-separated numbers from the ascii body; integer types must hold integers.
class AsciiCursor {
 public:
  explicit AsciiCursor(std::string_view body) : body_(body) {}

  std::optional<double> next(PlyType type) {
    skip_space();
    const std::size_t start = at_;
    while (at_ < body_.size() && !is_space(body_[at_])) ++at_;
    token_ = body_.substr(start, at_ - start);
    if (token_.empty()) return std::nullopt;
    const char* first = token_.data() + (token_[0] == '+' ? 1 : 0);
    const char* last = token_.data() + token_.size();
    if (is_integer(type)) {
      std::int64_t value = 0;
      const auto [ptr, ec] = std::from_chars(first, last, value);
      if (ec != std::errc() || ptr != last) return std::nullopt;
      return static_cast<double>(value);
    }
    double value = 0;
    const auto [ptr, ec] = std::from_chars(first, last, value);
    if (ec != std::errc() || ptr != last) return std::nullopt;
    return value;
  }
  std::string failure() const {
    if (token_.empty()) return "the file ends early (truncated)";
    return "'" + std::string(token_.substr(0, 32)) + "' is not a number of the declared type";
  }
  std::optional<std::string> trailing() {
    skip_space();
    if (at_ == body_.size()) return std::nullopt;
    return "text follows the last element (header and data disagree)";
  }

 private:
  static bool is_space(char c) { return c == ' ' || c == '\t' || c == '\n' || c == '\r'; }
  void skip_space() {
    while (at_ < body_.size() && is_space(body_[at_])) ++at_;
  }

  std::string_view body_;
  std::size_t at_ = 0;
  std::string_view token_;
};

// Which vertex property feeds x, y, z, u, v (-1: none).
std::array<int, 5> vertex_slots(const std::string& path, const PlyElement& vertex) {
  std::array<int, 5> slots{vertex.find("x"), vertex.find("y"), vertex.find("z"), -1, -1};
  if (slots[0] < 0 || slots[1] < 0 || slots[2] < 0) throw file_error(path, "PLY vertex element lacks x, y or z");
  const std::pair<const char*, const char*> uv_names[] = {
      {"u", "v"}, {"s", "t"}, {"texture_u", "texture_v"}, {"texture_s", "texture_t"}};
  for (const auto& [u, v] : uv_names) {
    const int iu = vertex.find(u);
    const int iv = vertex.find(v);
    if ((iu < 0) != (iv < 0))
      throw file_error(path, std::string("PLY vertex has ") + (iu < 0 ? v : u) + " without its pair");
    if (iu >= 0 && slots[3] < 0) {
      slots[3] = iu;
      slots[4] = iv;
    }
  }
  for (int s = 0; s < 5; ++s) {
    if (slots[s] >= 0 && vertex.properties[slots[s]].is_list) throw file_error(path, "PLY vertex coordinate is a list");
  }
  return slots;
}

int face_list(const std::string& path, const PlyElement& face) {
  int list = face.find("vertex_indices");
  if (list < 0) list = face.find("vertex_index");
  if (list < 0 || !face.properties[list].is_list || !is_integer(face.properties[list].type)) {
    throw file_error(path, "PLY face element has no integer vertex_indices list");
  }
  return list;
}

// What the body yields before faces are triangulated.
struct PlyMeshParts {
  TriangleMesh mesh;
  std::vector<int> corners;           // every face's vertex indices, one face after another
  std::vector<std::size_t> face_end;  // one past each face's last corner
};

// The row is named only on failure, so a million-vertex file builds no strings.
template <class Cursor>
double next_value(Cursor& cursor, PlyType type, const std::string& path, const PlyElement& element, std::uint64_t row) {
  const std::optional<double> value = cursor.next(type);
  if (!value) throw file_error(path, element.name + " " + std::to_string(row) + ": " + cursor.failure());
  return *value;
}

template <class Cursor>
void read_element(Cursor& cursor, const PlyElement& element, const std::string& path, PlyMeshParts& parts) {
  const bool is_vertex = element.name == "vertex";
  const bool is_face = element.name == "face";
  std::array<int, 5> slots{-1, -1, -1, -1, -1};
  if (is_vertex) slots = vertex_slots(path, element);
  const int list = is_face ? face_list(path, element) : -1;
  const bool has_uv = slots[3] >= 0;
  // Nothing to read per row; looping over a garbage count of 10^12 would only hang.
  if (element.properties.empty()) return;
  for (std::uint64_t row = 0; row < element.count; ++row) {
    double values[5] = {0, 0, 0, 0, 0};
    for (int p = 0; p < static_cast<int>(element.properties.size()); ++p) {
      const PlyProperty& property = element.properties[p];
      if (property.is_list) {
        const double count = next_value(cursor, property.count_type, path, element, row);
        if (count < 0) throw file_error(path, element.name + " " + std::to_string(row) + ": negative list length");
        for (std::uint64_t k = 0; k < static_cast<std::uint64_t>(count); ++k) {
          const double item = next_value(cursor, property.type, path, element, row);
          // Clamped, so an index too large for int still reaches append_face's range check.
          if (p == list) parts.corners.push_back(static_cast<int>(std::clamp(item, -1.0, 2147483647.0)));
        }
        continue;
      }
      const double value = next_value(cursor, property.type, path, element, row);
      for (int s = 0; s < 5; ++s) {
        if (slots[s] == p) values[s] = value;
      }
    }
    if (is_face) parts.face_end.push_back(parts.corners.size());
    if (!is_vertex) continue;
    parts.mesh.vertices.emplace_back(static_cast<float>(values[0]), static_cast<float>(values[1]),
                                     static_cast<float>(values[2]));
    if (has_uv) parts.mesh.uv.emplace_back(static_cast<float>(values[3]), static_cast<float>(values[4]));
  }
}

template <class Cursor>
PlyMeshParts read_body(Cursor cursor, const PlyHeader& header, const std::string& path) {
  PlyMeshParts parts;
  for (const PlyElement& element : header.elements) read_element(cursor, element, path, parts);
  if (const std::optional<std::string> extra = cursor.trailing()) throw file_error(path, *extra);
  return parts;
}

void check_elements(const std::string& path, const PlyHeader& header) {
  bool has_vertex = false;
  for (const PlyElement& element : header.elements) {
    if (element.name == "vertex") has_vertex = true;
    if (element.name == "vertex" && element.count > 2147483647u) throw file_error(path, "PLY has too many vertices");
  }
  if (!has_vertex) throw file_error(path, "PLY has no vertex element");
}

void append_le(std::string& out, const void* value, std::size_t size) {
  out.append(static_cast<const char*>(value), size);
}

}  // namespace

TriangleMesh read_ply(const std::string& path) {
  const std::string bytes = read_file_bytes(path);
  const PlyHeader header = parse_header(path, bytes);
  check_elements(path, header);
  const std::string_view body = std::string_view(bytes).substr(header.body_offset);
  PlyMeshParts parts =
      header.binary ? read_body(BinaryCursor(body), header, path) : read_body(AsciiCursor(body), header, path);
  std::size_t begin = 0;
  for (std::size_t f = 0; f < parts.face_end.size(); ++f) {
    const std::span<const int> corners(parts.corners.data() + begin, parts.face_end[f] - begin);
    append_face(corners, parts.mesh.vertices, parts.mesh.triangles, path, "face " + std::to_string(f));
    begin = parts.face_end[f];
  }
  if (parts.mesh.vertices.empty()) throw file_error(path, "PLY has no vertices");
  validate(parts.mesh, path.c_str());
  return std::move(parts.mesh);
}

void write_ply(const std::string& path, const TriangleMesh& mesh) {
  validate(mesh, path.c_str());
  if (mesh.vertices.empty()) throw file_error(path, "cannot write a mesh with no vertices");
  const bool has_uv = !mesh.uv.empty();
  std::string out = "ply\nformat binary_little_endian 1.0\ncomment written by weft\nelement vertex " +
                    std::to_string(mesh.vertices.size()) + "\nproperty float x\nproperty float y\nproperty float z\n";
  if (has_uv) out += "property float u\nproperty float v\n";
  out += "element face " + std::to_string(mesh.triangles.size()) +
         "\nproperty list uchar int vertex_indices\nend_header\n";
  for (std::size_t i = 0; i < mesh.vertices.size(); ++i) {
    append_le(out, mesh.vertices[i].data(), 3 * sizeof(float));
    if (has_uv) append_le(out, mesh.uv[i].data(), 2 * sizeof(float));
  }
  for (const Eigen::Vector3i& triangle : mesh.triangles) {
    const std::uint8_t corner_count = 3;
    const std::int32_t corners[3] = {triangle[0], triangle[1], triangle[2]};
    append_le(out, &corner_count, 1);
    append_le(out, corners, sizeof(corners));
  }
  write_file_bytes(path, out);
}

}  // namespace weft::io
