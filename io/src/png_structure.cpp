// PNG container check (PNG spec §5.3: length, type, data, CRC per chunk; IHDR first, IEND last).
#include "png_structure.hpp"

#include <cstdint>

#include "file_bytes.hpp"

namespace weft::io {
namespace {

constexpr std::string_view png_signature("\x89PNG\r\n\x1a\n", 8);

std::uint32_t big_endian_u32(std::string_view bytes, std::size_t at) {
  std::uint32_t value = 0;
  for (std::size_t i = 0; i < 4; ++i) value = (value << 8) | static_cast<unsigned char>(bytes[at + i]);
  return value;
}

}  // namespace

bool has_png_signature(std::string_view bytes) { return bytes.substr(0, png_signature.size()) == png_signature; }

void check_png_structure(std::string_view bytes, const std::string& path) {
  if (!has_png_signature(bytes)) throw file_error(path, "not a PNG file (no PNG signature)");
  std::size_t at = png_signature.size();
  bool first = true;
  while (true) {
    if (bytes.size() - at < 12) {
      throw file_error(path, "truncated PNG: ends at byte " + std::to_string(bytes.size()) + " before IEND");
    }
    const std::uint64_t length = big_endian_u32(bytes, at);
    const std::string_view type = bytes.substr(at + 4, 4);
    if (first && type != "IHDR") throw file_error(path, "corrupt PNG: first chunk is not IHDR");
    first = false;
    if (length + 12 > bytes.size() - at) {
      throw file_error(path, "truncated PNG: chunk " + std::string(type) + " at byte " + std::to_string(at) +
                                 " needs " + std::to_string(length + 12) + " bytes, " +
                                 std::to_string(bytes.size() - at) + " remain");
    }
    at += static_cast<std::size_t>(length) + 12;
    if (type == "IEND") return;
  }
}

}  // namespace weft::io
