// Whole-file reads and writes whose errors name the path, shared by every weft_io format.
#pragma once

#include <string>
#include <string_view>

#include "weft/core/error.hpp"

namespace weft::io {

// Error(bad_file, "<path>: <what>"): the one shape of every weft_io failure message.
Error file_error(const std::string& path, const std::string& what);

// Throws file_error unless `path` names an existing, readable regular file.
void require_readable_file(const std::string& path);

// The file's bytes; a missing, unreadable or non-regular file is a file_error.
std::string read_file_bytes(const std::string& path);

// Replaces the file with `bytes`; a failed open or short write is a file_error.
void write_file_bytes(const std::string& path, std::string_view bytes);

// ".ply" for "a/b.PLY"; empty when the name has no extension.
std::string lowercase_extension(const std::string& path);

}  // namespace weft::io
