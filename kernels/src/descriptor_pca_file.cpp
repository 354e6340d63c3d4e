// The FINDDD PCA file: versioned, checksummed, refused with a named reason when anything is off.
#include <cmath>
#include <cstring>
#include <fstream>
#include <iterator>
#include <string>

#include "weft/core/error.hpp"
#include "weft/kernels/descriptor_pca.hpp"

namespace weft::finddd {
namespace {

constexpr char magic[8] = {'W', 'E', 'F', 'T', 'P', 'C', 'A', '\0'};

std::uint64_t fnv1a(const std::string& bytes) {
  std::uint64_t hash = 0xcbf29ce484222325ull;
  for (const char c : bytes) hash = (hash ^ static_cast<unsigned char>(c)) * 0x100000001b3ull;
  return hash;
}

template <class T>
void put(std::string& out, const T& value) {
  out.append(reinterpret_cast<const char*>(&value), sizeof value);
}

// Reads the file's values in order; every read checks that the bytes are there.
struct Reader {
  const std::string& bytes;
  const std::string& path;
  std::size_t at = 0;

  template <class T>
  T get(const char* what) {
    require(at + sizeof(T) <= bytes.size(), ErrorCode::bad_file, path + ": truncated PCA file (in " + what + ")");
    T value;
    std::memcpy(&value, bytes.data() + at, sizeof value);
    at += sizeof value;
    return value;
  }
};

std::string read_all(const std::string& path) {
  std::ifstream file(path, std::ios::binary);
  require(file.good(), ErrorCode::bad_file, path + ": cannot open PCA file");
  return {std::istreambuf_iterator<char>(file), std::istreambuf_iterator<char>()};
}

void check_header(Reader& in, const std::string& path) {
  require(in.bytes.size() >= sizeof magic && std::memcmp(in.bytes.data(), magic, sizeof magic) == 0,
          ErrorCode::bad_file, path + ": not a weft PCA file (bad magic)");
  in.at = sizeof magic;
  const auto version = in.get<std::uint32_t>("version");
  require(version == pca_file_version, ErrorCode::bad_file,
          path + ": PCA file version " + std::to_string(version) + ", this weft reads version " +
              std::to_string(pca_file_version));
}

Pca read_body(Reader& in, const std::string& path) {
  Pca pca;
  pca.descriptor_params.orientation_bins = in.get<std::int32_t>("orientation bins");
  pca.descriptor_params.support_side = in.get<std::int32_t>("support side");
  pca.descriptor_params.cells_per_side = in.get<std::int32_t>("cells per side");
  pca.descriptor_params.soft_voting = in.get<std::int32_t>("soft voting") != 0;
  pca.dimensions = in.get<std::int32_t>("dimensions");
  const int length = pca.input_length();
  require(length > 0 && length <= max_cells_per_side * max_cells_per_side * 64 && pca.dimensions >= 1 &&
              pca.dimensions <= length,
          ErrorCode::bad_file,
          path + ": PCA file sizes out of range (length " + std::to_string(length) + ", dimensions " +
              std::to_string(pca.dimensions) + ")");
  for (int j = 0; j < length; ++j) pca.mean.push_back(in.get<float>("mean"));
  for (int i = 0; i < pca.dimensions * length; ++i) pca.components.push_back(in.get<float>("components"));
  for (int k = 0; k < pca.dimensions; ++k) pca.variances.push_back(in.get<double>("variances"));
  return pca;
}

bool all_finite(const Pca& pca) {
  for (const float v : pca.mean)
    if (!std::isfinite(v)) return false;
  for (const float v : pca.components)
    if (!std::isfinite(v)) return false;
  for (const double v : pca.variances)
    if (!std::isfinite(v)) return false;
  return true;
}

}  // namespace

void save_pca(const Pca& pca, const std::string& path) {
  require(pca.dimensions >= 1 && pca.mean.size() == static_cast<std::size_t>(pca.input_length()) &&
              pca.components.size() == static_cast<std::size_t>(pca.dimensions) * pca.mean.size() &&
              pca.variances.size() == static_cast<std::size_t>(pca.dimensions),
          ErrorCode::size_mismatch, "PCA to save has inconsistent sizes");
  std::string bytes(magic, sizeof magic);
  put(bytes, static_cast<std::uint32_t>(pca_file_version));
  const Params& p = pca.descriptor_params;
  for (const int v : {p.orientation_bins, p.support_side, p.cells_per_side, p.soft_voting ? 1 : 0, pca.dimensions}) {
    put(bytes, static_cast<std::int32_t>(v));
  }
  for (const float v : pca.mean) put(bytes, v);
  for (const float v : pca.components) put(bytes, v);
  for (const double v : pca.variances) put(bytes, v);
  put(bytes, fnv1a(bytes));
  std::ofstream file(path, std::ios::binary);
  file.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
  require(file.good(), ErrorCode::bad_file, path + ": cannot write PCA file");
}

Pca load_pca(const std::string& path) {
  const std::string bytes = read_all(path);
  Reader in{bytes, path};
  check_header(in, path);
  Pca pca = read_body(in, path);
  const std::size_t body_end = in.at;
  const auto checksum = in.get<std::uint64_t>("checksum");
  require(in.at == bytes.size(), ErrorCode::bad_file, path + ": trailing bytes after the PCA file's checksum");
  require(checksum == fnv1a(bytes.substr(0, body_end)), ErrorCode::bad_file,
          path + ": PCA file checksum mismatch (corrupt)");
  require(all_finite(pca), ErrorCode::bad_file, path + ": PCA file holds non-finite values");
  return pca;
}

}  // namespace weft::finddd
