// PCD v0.7 header parsing (pointclouds.org "The PCD (Point Cloud Data) file format"): keyword lines up to and
// including DATA, each checked as strictly as PCL writes them.
#include "pcd_header.hpp"

#include <algorithm>
#include <charconv>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "file_bytes.hpp"

namespace weft::io {
namespace {

// No real header comes near this; a file without a DATA line in it is not a PCD.
constexpr std::size_t max_header_bytes = 64 * 1024;

std::vector<std::string> split_words(const std::string& line) {
  std::istringstream in(line);
  std::vector<std::string> words;
  for (std::string word; in >> word;) words.push_back(word);
  return words;
}

std::int64_t parse_count(const std::string& path, const std::string& keyword, const std::string& word) {
  std::int64_t value = -1;
  const auto [end, ec] = std::from_chars(word.data(), word.data() + word.size(), value);
  if (ec != std::errc() || end != word.data() + word.size() || value < 0) {
    throw file_error(path, "corrupt PCD header: " + keyword + " '" + word + "' is not a non-negative integer");
  }
  return value;
}

std::int64_t parse_single_count(const std::string& path, const std::vector<std::string>& words) {
  if (words.size() != 2) throw file_error(path, "corrupt PCD header: " + words[0] + " needs exactly one value");
  return parse_count(path, words[0], words[1]);
}

PcdEncoding parse_encoding(const std::string& path, const std::vector<std::string>& words) {
  if (words.size() == 2 && words[1] == "ascii") return PcdEncoding::ascii;
  if (words.size() == 2 && words[1] == "binary") return PcdEncoding::binary;
  if (words.size() == 2 && words[1] == "binary_compressed") return PcdEncoding::binary_compressed;
  throw file_error(path, "corrupt PCD header: DATA must be ascii, binary or binary_compressed");
}

// The per-field lists (SIZE, TYPE, COUNT) are collected as words and checked once FIELDS is known.
struct RawHeader {
  std::vector<std::string> names, sizes, types, counts;
  bool has_width = false, has_height = false, has_points = false, has_data = false;
};

void parse_line(const std::string& path, const std::vector<std::string>& words, RawHeader& raw, PcdHeader& header) {
  const std::string& key = words[0];
  const std::vector<std::string> values(words.begin() + 1, words.end());
  if (key == "VERSION" || key == "VIEWPOINT") return;
  if (key == "FIELDS" || key == "COLUMNS") {
    raw.names = values;
  } else if (key == "SIZE") {
    raw.sizes = values;
  } else if (key == "TYPE") {
    raw.types = values;
  } else if (key == "COUNT") {
    raw.counts = values;
  } else if (key == "WIDTH") {
    header.width = parse_single_count(path, words);
    raw.has_width = true;
  } else if (key == "HEIGHT") {
    header.height = parse_single_count(path, words);
    raw.has_height = true;
  } else if (key == "POINTS") {
    header.points = parse_single_count(path, words);
    raw.has_points = true;
  } else if (key == "DATA") {
    header.encoding = parse_encoding(path, words);
    raw.has_data = true;
  } else {
    throw file_error(path, "corrupt PCD header: unknown line starting with '" + key.substr(0, 32) + "'");
  }
}

PcdField make_field(const std::string& path, const RawHeader& raw, std::size_t i) {
  PcdField field;
  field.name = raw.names[i];
  const std::int64_t size = parse_count(path, "SIZE", raw.sizes[i]);
  const std::int64_t count = raw.counts.empty() ? 1 : parse_count(path, "COUNT", raw.counts[i]);
  field.size = static_cast<int>(std::min<std::int64_t>(size, 1 << 20));
  field.count = static_cast<int>(std::min<std::int64_t>(count, 1 << 20));
  const std::string& type = raw.types[i];
  field.type = type.size() == 1 ? type[0] : '?';
  const bool size_ok = field.size == 1 || field.size == 2 || field.size == 4 || field.size == 8;
  const bool type_ok = field.type == 'I' || field.type == 'U' || (field.type == 'F' && field.size >= 4);
  if (!size_ok || !type_ok || field.count < 1 || count >= (1 << 20)) {
    throw file_error(path, "corrupt PCD header: field " + field.name + " has TYPE " + type + ", SIZE " + raw.sizes[i] +
                               ", COUNT " + std::to_string(field.count));
  }
  return field;
}

void check_fields(const std::string& path, const RawHeader& raw, PcdHeader& header) {
  if (raw.names.empty()) throw file_error(path, "corrupt PCD header: no FIELDS line");
  const std::size_t n = raw.names.size();
  if (raw.sizes.size() != n || raw.types.size() != n || (!raw.counts.empty() && raw.counts.size() != n)) {
    throw file_error(path, "corrupt PCD header: FIELDS, SIZE, TYPE and COUNT list different numbers of fields");
  }
  for (std::size_t i = 0; i < n; ++i) {
    header.fields.push_back(make_field(path, raw, i));
    header.point_size += static_cast<std::size_t>(header.fields.back().size) * header.fields.back().count;
  }
  for (const char* axis : {"x", "y", "z"}) {
    const PcdField* field = header.find(axis);
    if (field == nullptr) throw file_error(path, std::string("PCD has no ") + axis + " field");
    if (field->type != 'F' || field->count != 1) {
      throw file_error(path, std::string("PCD field ") + axis + " must be one F4 or F8 value per point");
    }
  }
}

void check_organization(const std::string& path, const RawHeader& raw, PcdHeader& header) {
  if (!raw.has_data) throw file_error(path, "corrupt PCD header: no DATA line");
  if (!raw.has_width) throw file_error(path, "corrupt PCD header: no WIDTH line");
  if (!raw.has_height || header.height <= 1) {
    throw file_error(path, "unorganized cloud (HEIGHT " + std::to_string(header.height) + ", WIDTH " +
                               std::to_string(header.width) + "); weft needs an organized cloud");
  }
  // Bounded so width·height cannot overflow and an Image of it can be indexed with int.
  constexpr std::int64_t max_side = 1 << 20;
  if (header.width <= 0 || header.width > max_side || header.height > max_side) {
    throw file_error(path, "corrupt PCD header: WIDTH " + std::to_string(header.width) + ", HEIGHT " +
                               std::to_string(header.height));
  }
  if (!raw.has_points) header.points = header.width * header.height;
  if (header.points != header.width * header.height) {
    throw file_error(path, "corrupt PCD header: POINTS " + std::to_string(header.points) + " is not WIDTH " +
                               std::to_string(header.width) + " x HEIGHT " + std::to_string(header.height));
  }
}

// binary: the points follow the header; binary_compressed: two uint32 sizes, then the LZF stream.
void check_data_size(const std::string& path, const PcdHeader& header) {
  const std::uintmax_t file_size = std::filesystem::file_size(path);
  const std::uintmax_t available = file_size - header.data_offset;
  const std::uintmax_t expected = static_cast<std::uintmax_t>(header.points) * header.point_size;
  if (header.encoding == PcdEncoding::binary && available < expected) {
    throw file_error(path, "truncated PCD: " + std::to_string(available) + " bytes of binary data, the header needs " +
                               std::to_string(expected));
  }
  if (header.encoding != PcdEncoding::binary_compressed) return;
  if (available < 8) throw file_error(path, "truncated PCD: binary_compressed data has no size fields");
  std::ifstream in(path, std::ios::binary);
  in.seekg(static_cast<std::streamoff>(header.data_offset));
  std::uint32_t sizes[2] = {0, 0};  // compressed, uncompressed; little endian as PCL writes them
  in.read(reinterpret_cast<char*>(sizes), sizeof(sizes));
  if (!in) throw file_error(path, "cannot read the binary_compressed size fields");
  if (sizes[1] != expected) {
    throw file_error(path, "corrupt PCD: binary_compressed data unpacks to " + std::to_string(sizes[1]) +
                               " bytes, the header needs " + std::to_string(expected));
  }
  if (sizes[0] == 0 || sizes[0] > available - 8) {
    throw file_error(path, "truncated PCD: " + std::to_string(available - 8) + " bytes of compressed data, the " +
                               "size field says " + std::to_string(sizes[0]));
  }
}

}  // namespace

const PcdField* PcdHeader::find(const std::string& name) const {
  const auto it = std::find_if(fields.begin(), fields.end(), [&](const PcdField& f) { return f.name == name; });
  return it == fields.end() ? nullptr : &*it;
}

PcdHeader read_pcd_header(const std::string& path) {
  require_readable_file(path);
  std::ifstream in(path, std::ios::binary);
  if (!in) throw file_error(path, "cannot be opened for reading");
  std::string head(max_header_bytes, '\0');
  in.read(head.data(), static_cast<std::streamsize>(head.size()));
  head.resize(static_cast<std::size_t>(in.gcount()));
  if (head.empty()) throw file_error(path, "is empty");

  PcdHeader header;
  RawHeader raw;
  std::size_t at = 0;
  while (!raw.has_data) {
    const std::size_t end = head.find('\n', at);
    if (end == std::string::npos) throw file_error(path, "not a PCD file (no DATA line in its header)");
    std::string line = head.substr(at, end - at);
    at = end + 1;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    const std::vector<std::string> words = split_words(line);
    if (words.empty() || words[0][0] == '#') continue;
    parse_line(path, words, raw, header);
  }
  header.data_offset = at;
  check_fields(path, raw, header);
  check_organization(path, raw, header);
  check_data_size(path, header);
  return header;
}

}  // namespace weft::io
