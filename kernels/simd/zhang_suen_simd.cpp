// The simd Zhang-Suen schedule: pack the image into bits, run bit-parallel sub-iterations over only the
// words whose neighbourhood changed, share rows among threads, unpack.
//
// Each sub-iteration reads one packed image and writes the other, so every decision sees the state before
// the sub-iteration (the parallel update of Zhang & Suen 1984) whatever the thread count or row order.
#include "zhang_suen_simd.hpp"

#include <algorithm>
#include <array>
#include <cstring>
#include <string>
#include <vector>

#include "weft/core/error.hpp"

namespace weft::simd {
namespace {

ZhangSuenKernels kernels_for_this_cpu() {
  return kernels_for_target(sse4_2::zhang_suen_kernels, avx2::zhang_suen_kernels, avx512::zhang_suen_kernels);
}

// Rows a thread takes at a time. Work per row varies a lot (most rows are skipped once thinning is under
// way), so rows are handed out dynamically; how they are shared never changes the result.
constexpr int rows_per_task = 16;
// Fewer rows than this per thread and the barrier after every sub-iteration costs more than the thread
// saves (small images need as many sub-iterations as large ones).
constexpr int min_rows_per_thread = 64;
// A sub-iteration that may evaluate fewer words than this per thread runs on one thread: late in a
// thinning only a few rows still change, and waking threads would cost more than evaluating them.
constexpr int min_words_per_thread = 2048;

constexpr int bits_per_word = 64;

// The packed layout of zhang_suen_simd.hpp: guard words around every row and guard rows above and below.
class BitImage {
 public:
  BitImage(int words_per_row, int rows)
      : stride_(words_per_row + 2), words_(static_cast<std::size_t>(stride_) * (rows + 2), 0) {}
  // Rows -1 and `rows` are the guard rows; word -1 and words_per_row are the guard words.
  std::uint64_t* row(int y) { return words_.data() + static_cast<std::ptrdiff_t>(y + 1) * stride_ + 1; }
  const std::uint64_t* row(int y) const { return words_.data() + static_cast<std::ptrdiff_t>(y + 1) * stride_ + 1; }

 private:
  std::ptrdiff_t stride_;
  std::vector<std::uint64_t> words_;
};

// Which words one sub-iteration deleted pixels from: a flag per row, and a flag per word that is
// meaningful only in flagged rows.
struct ChangeMap {
  ChangeMap(int words, int rows, bool everything_changed)
      : words_per_row(words),
        rows_changed(everything_changed ? rows : 0),
        row_changed(rows, everything_changed ? 1 : 0),
        word_changed(static_cast<std::size_t>(words) * rows, everything_changed ? 1 : 0) {}
  std::uint8_t* words_of(int y) { return word_changed.data() + static_cast<std::size_t>(y) * words_per_row; }
  const std::uint8_t* words_of(int y) const {
    return word_changed.data() + static_cast<std::size_t>(y) * words_per_row;
  }

  int words_per_row;
  int rows_changed;  // how many entries of row_changed are set
  std::vector<std::uint8_t> row_changed;
  std::vector<std::uint8_t> word_changed;
};

// One bit per byte, set where the byte is non-zero: bit b of the result is byte b of `bytes` (SWAR: the
// high bit of each byte is set iff the byte is non-zero, then a multiply gathers the eight high bits).
std::uint64_t nonzero_bits_of_8(std::uint64_t bytes) {
  constexpr std::uint64_t low7 = 0x7F7F7F7F7F7F7F7FULL;
  const std::uint64_t high = (((bytes & low7) + low7) | bytes) & ~low7;
  return ((high >> 7) * 0x0102040810204080ULL) >> 56;
}

void pack_row(const std::uint8_t* pixels, int width, std::uint64_t* words) {
  for (int x0 = 0, i = 0; x0 < width; x0 += bits_per_word, ++i) {
    std::uint64_t word = 0;
    for (int byte = 0; byte < bits_per_word / 8 && x0 + 8 * byte < width; ++byte) {
      std::uint64_t chunk = 0;
      std::memcpy(&chunk, pixels + x0 + 8 * byte, static_cast<std::size_t>(std::min(8, width - x0 - 8 * byte)));
      word |= nonzero_bits_of_8(chunk) << (8 * byte);
    }
    words[i] = word;
  }
}

// Eight output pixels (0 or 255) for each value of eight packed bits.
const std::array<std::uint64_t, 256>& byte_expansions() {
  static const std::array<std::uint64_t, 256> table = [] {
    std::array<std::uint64_t, 256> t{};
    for (int bits = 0; bits < 256; ++bits) {
      for (int b = 0; b < 8; ++b) {
        if ((bits >> b) & 1) t[bits] |= std::uint64_t{0xFF} << (8 * b);
      }
    }
    return t;
  }();
  return table;
}

void unpack_row(const std::uint64_t* words, int width, std::uint8_t* pixels) {
  const std::array<std::uint64_t, 256>& expand = byte_expansions();
  for (int x = 0; x < width; x += 8) {
    const std::uint64_t eight = expand[(words[x / bits_per_word] >> (x % bits_per_word)) & 0xFF];
    std::memcpy(pixels + x, &eight, static_cast<std::size_t>(std::min(8, width - x)));
  }
}

// The words of row y a sub-iteration must evaluate: those whose 3×3 word neighbourhood changed in either
// of the two previous sub-iterations. An untouched neighbourhood was last seen by the sub-iteration of the
// same kind, two steps ago, which deleted nothing there, so evaluating it again would delete nothing either.
// Returns false when no word of the row needs evaluating.
bool words_to_evaluate(const ChangeMap& last, const ChangeMap& before_last, int y, int rows,
                       std::vector<std::uint8_t>& need) {
  const int words = last.words_per_row;
  need.assign(static_cast<std::size_t>(words), 0);
  bool any = false;
  for (int r = std::max(0, y - 1); r <= std::min(rows - 1, y + 1); ++r) {
    for (const ChangeMap* map : {&last, &before_last}) {
      if (map->row_changed[r] == 0) continue;
      any = true;
      const std::uint8_t* changed = map->words_of(r);
      for (int i = 0; i < words; ++i) {
        if (changed[i] == 0) continue;
        for (int j = std::max(0, i - 1); j <= std::min(words - 1, i + 1); ++j) need[j] = 1;
      }
    }
  }
  return any;
}

// One sub-iteration on row y: runs of words that need evaluating go to the kernel, the rest stay as they
// are (both packed images already agree on them, since they did not change in the last sub-iteration).
bool subiteration_row(const ZhangSuenKernels& k, const BitImage& state, BitImage& next, const ChangeMap& last,
                      const ChangeMap& before_last, ChangeMap& now, int y, int rows, bool second_subiteration) {
  thread_local std::vector<std::uint8_t> need;
  std::uint8_t* changed = now.words_of(y);
  if (!words_to_evaluate(last, before_last, y, rows, need)) {
    now.row_changed[y] = 0;
    return false;
  }
  const int words = now.words_per_row;
  bool any = false;
  for (int i = 0; i < words;) {
    if (need[i] == 0) {
      changed[i++] = 0;
      continue;
    }
    int end = i;
    while (end < words && need[end] != 0) ++end;
    any |= k.subiteration_words(state.row(y - 1), state.row(y), state.row(y + 1), next.row(y), changed, i, end - i,
                                second_subiteration);
    i = end;
  }
  now.row_changed[y] = any ? 1 : 0;
  return any;
}

// Returns whether any pixel was deleted. Rows that may need evaluating are those within one row of a row
// that changed in the last two sub-iterations, which bounds the work and so the threads worth waking.
bool subiteration(const ZhangSuenKernels& k, const BitImage& state, BitImage& next, const ChangeMap& last,
                  const ChangeMap& before_last, ChangeMap& now, int rows, bool second_subiteration, int threads) {
  const long long words_at_most = 3LL * (last.rows_changed + before_last.rows_changed) * now.words_per_row;
  const int used = static_cast<int>(std::clamp<long long>(words_at_most / min_words_per_thread, 1, threads));
  int changed_rows = 0;
#pragma omp parallel for num_threads(used) if (used > 1) schedule(dynamic, rows_per_task) reduction(+ : changed_rows)
  for (int y = 0; y < rows; ++y) {
    changed_rows += subiteration_row(k, state, next, last, before_last, now, y, rows, second_subiteration) ? 1 : 0;
  }
  now.rows_changed = changed_rows;
  return changed_rows > 0;
}

}  // namespace

int zhang_suen(ConstImageView<std::uint8_t> binary, ImageView<std::uint8_t> skeleton, int threads) {
  const ZhangSuenKernels k = kernels_for_this_cpu();
  const int rows = binary.height;
  const int words = (binary.width + bits_per_word - 1) / bits_per_word;
  const int used_threads = std::max(1, std::min(threads, rows / min_rows_per_thread));

  std::array<BitImage, 2> images{BitImage(words, rows), BitImage(words, rows)};
#pragma omp parallel for num_threads(used_threads) schedule(static)
  for (int y = 0; y < rows; ++y) {
    pack_row(binary.row(y), binary.width, images[0].row(y));
    std::copy_n(images[0].row(y), words, images[1].row(y));
  }

  // Change maps of sub-iterations k-2, k-1 and k, rotating; before the first two everything "changed".
  std::array<ChangeMap, 3> maps{ChangeMap(words, rows, true), ChangeMap(words, rows, true),
                                ChangeMap(words, rows, true)};
  int step = 0;  // sub-iterations done; the state is images[step % 2]
  int iterations = 0;
  while (true) {
    bool deleted = false;
    for (bool second : {false, true}) {
      const ChangeMap& before_last = maps[(step + 1) % 3];
      const ChangeMap& last = maps[(step + 2) % 3];
      deleted |= subiteration(k, images[step % 2], images[(step + 1) % 2], last, before_last, maps[step % 3], rows,
                              second, used_threads);
      ++step;
    }
    if (!deleted) break;
    ++iterations;
  }

  const BitImage& result = images[step % 2];
#pragma omp parallel for num_threads(used_threads) schedule(static)
  for (int y = 0; y < rows; ++y) unpack_row(result.row(y), binary.width, skeleton.row(y));
  return iterations;
}

}  // namespace weft::simd
