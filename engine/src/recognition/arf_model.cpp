// ARF model checks and its versioned, checksummed file format.
#include "weft/engine/recognition/arf_model.hpp"

#include <array>
#include <bit>
#include <cstring>
#include <fstream>
#include <iterator>

#include "weft/core/error.hpp"

namespace weft::engine {
namespace {

static_assert(std::endian::native == std::endian::little, "the file format is little-endian, as x86 and ARM are");

constexpr char magic[8] = {'W', 'E', 'F', 'T', 'A', 'R', 'F', '\0'};

std::uint64_t fnv1a(const std::string& bytes) {
  std::uint64_t h = 0xcbf29ce484222325ULL;
  for (unsigned char b : bytes) h = (h ^ b) * 0x100000001b3ULL;
  return h;
}

template <class T>
void put(std::string& out, const T& value) {
  out.append(reinterpret_cast<const char*>(&value), sizeof(T));
}
template <class T>
void put_all(std::string& out, const std::vector<T>& values) {
  out.append(reinterpret_cast<const char*>(values.data()), values.size() * sizeof(T));
}

// Reads the payload front to back; running past its end is a truncated file.
class Reader {
 public:
  Reader(const std::string& bytes, std::string path) : bytes_(bytes), path_(std::move(path)) {}
  template <class T>
  T get() {
    T value;
    take(&value, sizeof(T));
    return value;
  }
  template <class T>
  void get_all(std::vector<T>& values, std::size_t count) {
    require(count <= (bytes_.size() - at_) / sizeof(T), ErrorCode::bad_file, path_ + ": truncated ARF model");
    values.resize(count);
    take(values.data(), count * sizeof(T));
  }

  bool at_end() const { return at_ == bytes_.size(); }

 private:
  void take(void* to, std::size_t n) {
    require(n <= bytes_.size() - at_, ErrorCode::bad_file, path_ + ": truncated ARF model");
    std::memcpy(to, bytes_.data() + at_, n);
    at_ += n;
  }
  const std::string& bytes_;
  std::string path_;
  std::size_t at_ = 0;
};

}  // namespace

void validate(const ArfModel& model) {
  arf::validate(model.forest);
  require(model.classes >= 1, ErrorCode::invalid_argument, "ARF model without classes");
  const std::size_t cells = model.forest.nodes.size() * static_cast<std::size_t>(model.classes);
  require(model.class_probability.size() == cells && model.grasp_modes.size() == cells * arf_modes_per_class &&
              model.pose_modes.size() == cells * arf_modes_per_class,
          ErrorCode::invalid_argument, "ARF model leaf tables do not match its forest");
}

void save(const ArfModel& model, const std::string& path) {
  validate(model);
  std::string out(magic, sizeof(magic));
  put(out, arf_file_version);
  put(out, static_cast<std::int32_t>(model.classes));
  put(out, static_cast<std::int32_t>(model.forest.viewpoints));
  put(out, static_cast<std::int32_t>(model.forest.trees()));
  put(out, static_cast<std::int64_t>(model.forest.nodes.size()));
  put_all(out, model.forest.tree_first);
  put_all(out, model.forest.nodes);
  put_all(out, model.class_probability);
  put_all(out, model.grasp_modes);
  put_all(out, model.pose_modes);
  put(out, fnv1a(out));
  std::ofstream file(path, std::ios::binary);
  file.write(out.data(), static_cast<std::streamsize>(out.size()));
  require(static_cast<bool>(file), ErrorCode::bad_file, path + ": cannot write the ARF model");
}

ArfModel load_arf_model(const std::string& path) {
  std::ifstream file(path, std::ios::binary);
  require(static_cast<bool>(file), ErrorCode::bad_file, path + ": cannot open the ARF model");
  const std::string bytes((std::istreambuf_iterator<char>(file)), std::istreambuf_iterator<char>());
  require(bytes.size() >= sizeof(magic) + sizeof(std::uint64_t) &&
              bytes.compare(0, sizeof(magic), magic, sizeof(magic)) == 0,
          ErrorCode::bad_file, path + ": not a weft ARF model");
  std::uint64_t stored = 0;
  std::memcpy(&stored, bytes.data() + bytes.size() - sizeof(stored), sizeof(stored));
  const std::string payload = bytes.substr(0, bytes.size() - sizeof(stored));
  Reader in(payload, path);
  in.get<std::array<char, sizeof(magic)>>();
  const auto version = in.get<std::uint32_t>();
  require(version == arf_file_version, ErrorCode::bad_file,
          path + ": ARF model version " + std::to_string(version) + ", this weft reads " +
              std::to_string(arf_file_version));
  require(fnv1a(payload) == stored, ErrorCode::bad_file,
          path + ": ARF model checksum mismatch (truncated or tampered)");
  ArfModel model;
  model.classes = in.get<std::int32_t>();
  model.forest.viewpoints = in.get<std::int32_t>();
  const auto trees = in.get<std::int32_t>();
  const auto nodes = in.get<std::int64_t>();
  require(model.classes >= 1 && model.classes <= 1024 && trees >= 1 && nodes >= trees, ErrorCode::bad_file,
          path + ": ARF model header out of range");
  const auto n = static_cast<std::size_t>(nodes);
  const auto cells = n * static_cast<std::size_t>(model.classes);
  in.get_all(model.forest.tree_first, static_cast<std::size_t>(trees) + 1);
  in.get_all(model.forest.nodes, n);
  in.get_all(model.class_probability, cells);
  in.get_all(model.grasp_modes, cells * arf_modes_per_class);
  in.get_all(model.pose_modes, cells * arf_modes_per_class);
  require(in.at_end(), ErrorCode::bad_file, path + ": ARF model has bytes after its tables");
  try {
    validate(model);
  } catch (const Error& e) {
    throw Error(ErrorCode::bad_file, path + ": inconsistent ARF model: " + e.what());
  }
  return model;
}

}  // namespace weft::engine
