// A PNG chunk walk that catches truncation independently of the decoder's own (version-dependent) checks.
#pragma once

#include <string>
#include <string_view>

namespace weft::io {

// True when `bytes` start with the 8-byte PNG signature.
bool has_png_signature(std::string_view bytes);

// Walks the chunks from IHDR to IEND and throws file_error(path, ...) when a chunk runs past the end of the
// file, IHDR is not first or IEND never comes. CRCs are left to libpng, which rejects bad critical chunks.
void check_png_structure(std::string_view bytes, const std::string& path);

}  // namespace weft::io
