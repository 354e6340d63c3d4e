// Wavefront OBJ (v, vt, f) parsed strictly: tinyobjloader, the Debian-packaged alternative, turns a malformed
// number into 0 and skips unknown lines, so a garbage file would load as a silently wrong or empty mesh.
#include <algorithm>
#include <charconv>
#include <locale>
#include <map>
#include <optional>
#include <span>
#include <sstream>
#include <string_view>
#include <utility>
#include <vector>

#include "file_bytes.hpp"
#include "polygon.hpp"
#include "weft/io/mesh_io.hpp"

namespace weft::io {
namespace {

constexpr int no_index = -1;

struct ObjCorner {
  int v = no_index;
  int vt = no_index;
};

// What the statements yield before texture coordinates are attached and faces triangulated.
struct ObjParts {
  std::vector<Eigen::Vector3f> vertices;
  std::vector<Eigen::Vector2f> texcoords;
  int normal_count = 0;
  std::vector<ObjCorner> corners;
  std::vector<std::size_t> face_end;  // one past each face's last corner
  std::vector<int> face_line;
  std::optional<bool> faces_have_vt;  // set by the first face; every other face must agree
};

class ObjParser {
 public:
  ObjParser(const std::string& path, int line) : path_(path), line_(line) {}

  [[noreturn]] void fail(const std::string& what) const {
    throw file_error(path_, "line " + std::to_string(line_) + ": " + what);
  }

  float number(std::string_view token) const {
    if (!token.empty() && token[0] == '+') token.remove_prefix(1);
    double value = 0;
    const auto [ptr, ec] = std::from_chars(token.data(), token.data() + token.size(), value);
    if (ec != std::errc() || ptr != token.data() + token.size()) {
      // Appended, not "'" + std::string: GCC 12 warns a false -Wrestrict inside that operator+.
      fail(std::string("'").append(token.substr(0, 32)) + "' is not a number");
    }
    return static_cast<float>(value);
  }

  std::vector<float> numbers(const std::vector<std::string_view>& tokens) const {
    std::vector<float> values;
    for (const std::string_view& token : tokens) values.push_back(number(token));
    return values;
  }

  // A 1-based (or negative, counting back from the last defined) index into `count` defined elements.
  int index(std::string_view token, int count, const char* kind) const {
    int value = 0;
    const auto [ptr, ec] = std::from_chars(token.data(), token.data() + token.size(), value);
    if (ec != std::errc() || ptr != token.data() + token.size())
      fail("'" + std::string(token.substr(0, 32)) + "' is not an index");
    const int resolved = value > 0 ? value - 1 : count + value;
    if (value == 0 || resolved < 0 || resolved >= count) {
      fail(std::string(kind) + " index " + std::to_string(value) + " is out of range (" + std::to_string(count) +
           " defined so far)");
    }
    return resolved;
  }

  void vertex(const std::vector<std::string_view>& args, ObjParts& parts) const {
    // x y z, x y z w (w = 1 only: rational vertices have no meaning for a triangle mesh), x y z r g b.
    if (args.size() != 3 && args.size() != 4 && args.size() != 6) fail("v needs 3, 4 or 6 numbers");
    const std::vector<float> values = numbers(args);
    if (values.size() == 4 && values[3] != 1.0f) fail("v with a weight w != 1 is not supported");
    parts.vertices.emplace_back(values[0], values[1], values[2]);
  }

  void texcoord(const std::vector<std::string_view>& args, ObjParts& parts) const {
    if (args.size() != 2 && args.size() != 3) fail("vt needs 2 or 3 numbers");
    const std::vector<float> values = numbers(args);
    parts.texcoords.emplace_back(values[0], values[1]);
  }

  void normal(const std::vector<std::string_view>& args, ObjParts& parts) const {
    if (args.size() != 3) fail("vn needs 3 numbers");
    numbers(args);
    ++parts.normal_count;
  }

  // v, v/vt, v//vn or v/vt/vn.
  ObjCorner corner(std::string_view token, const ObjParts& parts) const {
    const std::size_t slash1 = token.find('/');
    const std::size_t slash2 = slash1 == std::string_view::npos ? slash1 : token.find('/', slash1 + 1);
    ObjCorner c;
    c.v = index(token.substr(0, slash1), static_cast<int>(parts.vertices.size()), "vertex");
    if (slash1 == std::string_view::npos) return c;
    const std::string_view vt =
        token.substr(slash1 + 1, slash2 == std::string_view::npos ? slash2 : slash2 - slash1 - 1);
    if (!vt.empty()) c.vt = index(vt, static_cast<int>(parts.texcoords.size()), "texture coordinate");
    if (slash2 != std::string_view::npos) index(token.substr(slash2 + 1), parts.normal_count, "normal");
    if (vt.empty() && slash2 == std::string_view::npos) fail("malformed face corner '" + std::string(token) + "'");
    return c;
  }

  void face(const std::vector<std::string_view>& args, ObjParts& parts) const {
    if (args.size() < 3) fail("a face needs at least 3 corners");
    for (const std::string_view& arg : args) {
      const ObjCorner c = corner(arg, parts);
      const bool has_vt = c.vt != no_index;
      if (!parts.faces_have_vt) parts.faces_have_vt = has_vt;
      if (*parts.faces_have_vt != has_vt) fail("faces mix corners with and without texture coordinates");
      parts.corners.push_back(c);
    }
    parts.face_end.push_back(parts.corners.size());
    parts.face_line.push_back(line_);
  }

 private:
  const std::string& path_;
  int line_;
};

bool is_ignored(std::string_view keyword) {
  // Normals are recomputed by weft; grouping, materials, smoothing and display hints do not change geometry;
  // line and point elements are not surfaces.
  static const std::string_view ignored[] = {
      "vp",       "o",        "g",   "s",      "mg",     "usemtl",     "mtllib",    "l",     "p",    "bevel",
      "c_interp", "d_interp", "lod", "maplib", "usemap", "shadow_obj", "trace_obj", "ctech", "stech"};
  for (const std::string_view& k : ignored) {
    if (keyword == k) return true;
  }
  return false;
}

bool is_free_form(std::string_view keyword) {
  static const std::string_view free_form[] = {"cstype", "deg",  "bmat", "step", "curv", "curv2", "surf",
                                               "parm",   "trim", "hole", "scrv", "sp",   "end",   "con"};
  for (const std::string_view& k : free_form) {
    if (keyword == k) return true;
  }
  return false;
}

std::vector<std::string_view> split_words(std::string_view line) {
  std::vector<std::string_view> words;
  std::size_t at = 0;
  while (true) {
    at = line.find_first_not_of(" \t", at);
    if (at == std::string_view::npos) return words;
    const std::size_t end = std::min(line.find_first_of(" \t", at), line.size());
    words.push_back(line.substr(at, end - at));
    at = end;
  }
}

void parse_statement(const ObjParser& parser, std::string_view line, ObjParts& parts) {
  if (!line.empty() && line.back() == '\\') parser.fail("line continuation ('\\') is not supported");
  std::vector<std::string_view> words = split_words(line);
  if (words.empty()) return;
  const std::string_view keyword = words[0];
  words.erase(words.begin());
  if (keyword == "v") return parser.vertex(words, parts);
  if (keyword == "vt") return parser.texcoord(words, parts);
  if (keyword == "vn") return parser.normal(words, parts);
  if (keyword == "f") return parser.face(words, parts);
  if (is_ignored(keyword)) return;
  if (is_free_form(keyword)) parser.fail("free-form geometry ('" + std::string(keyword) + "') is not supported");
  parser.fail("unknown statement '" + std::string(keyword.substr(0, 32)) + "' (is this an OBJ file?)");
}

ObjParts parse_statements(const std::string& path, std::string_view text) {
  ObjParts parts;
  std::size_t at = 0;
  for (int line = 1; at < text.size(); ++line) {
    const std::size_t end = std::min(text.find('\n', at), text.size());
    std::string_view content = text.substr(at, end - at);
    at = end + 1;
    content = content.substr(0, content.find('#'));
    if (!content.empty() && content.back() == '\r') content.remove_suffix(1);
    parse_statement(ObjParser(path, line), content, parts);
  }
  return parts;
}

// OBJ indexes positions and texture coordinates separately; weft has one uv per vertex. A vertex keeps the
// first vt it is used with and is duplicated for every other one.
std::vector<int> attach_texcoords(ObjParts& parts, TriangleMesh& mesh) {
  std::vector<int> final_index(parts.corners.size());
  const bool textured = parts.faces_have_vt.value_or(false);
  const std::size_t original_count = parts.vertices.size();
  mesh.vertices = std::move(parts.vertices);
  if (!textured) {
    for (std::size_t i = 0; i < parts.corners.size(); ++i) final_index[i] = parts.corners[i].v;
    return final_index;
  }
  // A vertex no face uses gets its own-numbered vt when the file pairs them one to one, else (0, 0).
  const bool paired = parts.texcoords.size() == original_count;
  mesh.uv.assign(original_count, Eigen::Vector2f::Zero());
  std::vector<int> vt_of(original_count, no_index);
  std::map<std::pair<int, int>, int> duplicates;
  for (std::size_t i = 0; i < original_count; ++i) {
    if (paired) mesh.uv[i] = parts.texcoords[i];
  }
  for (std::size_t i = 0; i < parts.corners.size(); ++i) {
    const ObjCorner c = parts.corners[i];
    if (vt_of[c.v] == no_index || vt_of[c.v] == c.vt) {
      vt_of[c.v] = c.vt;
      mesh.uv[c.v] = parts.texcoords[c.vt];
      final_index[i] = c.v;
      continue;
    }
    auto [it, inserted] = duplicates.try_emplace({c.v, c.vt}, static_cast<int>(mesh.vertices.size()));
    if (inserted) {
      mesh.vertices.push_back(mesh.vertices[c.v]);
      mesh.uv.push_back(parts.texcoords[c.vt]);
    }
    final_index[i] = it->second;
  }
  return final_index;
}

}  // namespace

TriangleMesh read_obj(const std::string& path) {
  const std::string text = read_file_bytes(path);
  ObjParts parts = parse_statements(path, text);
  if (parts.vertices.empty()) throw file_error(path, "OBJ has no vertices (v lines)");
  TriangleMesh mesh;
  const std::vector<int> final_index = attach_texcoords(parts, mesh);
  std::size_t begin = 0;
  for (std::size_t f = 0; f < parts.face_end.size(); ++f) {
    const std::span<const int> corners(final_index.data() + begin, parts.face_end[f] - begin);
    append_face(corners, mesh.vertices, mesh.triangles, path, "line " + std::to_string(parts.face_line[f]));
    begin = parts.face_end[f];
  }
  validate(mesh, path.c_str());
  return mesh;
}

void write_obj(const std::string& path, const TriangleMesh& mesh) {
  validate(mesh, path.c_str());
  if (mesh.vertices.empty()) throw file_error(path, "cannot write a mesh with no vertices");
  std::ostringstream out;
  out.imbue(std::locale::classic());
  out.precision(9);  // std::numeric_limits<float>::max_digits10: every float reads back exactly
  out << "# written by weft\n";
  for (const Eigen::Vector3f& v : mesh.vertices) out << "v " << v.x() << ' ' << v.y() << ' ' << v.z() << '\n';
  for (const Eigen::Vector2f& t : mesh.uv) out << "vt " << t.x() << ' ' << t.y() << '\n';
  const bool has_uv = !mesh.uv.empty();
  for (const Eigen::Vector3i& triangle : mesh.triangles) {
    out << 'f';
    for (int k = 0; k < 3; ++k) {
      out << ' ' << triangle[k] + 1;
      if (has_uv) out << '/' << triangle[k] + 1;
    }
    out << '\n';
  }
  write_file_bytes(path, out.str());
}

}  // namespace weft::io
