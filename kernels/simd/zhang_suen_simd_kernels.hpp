// Zhang-Suen sub-iteration kernels, written once and compiled per SIMD target (see cmake/WeftSimd.cmake),
// each into its own namespace (weft::simd::sse4_2, ::avx2, ::avx512).
//
// Bit-parallel form of Zhang & Suen 1984's conditions: every neighbour P2 … P9 of 64 pixels is one word
// (the row above, the row itself or the row below, shifted by one bit with the carry from the next word),
// and each condition becomes a handful of bitwise operations on those words, evaluated for 64 pixels at a
// time per 64-bit lane and for as many lanes as the target's vectors hold.
#pragma once

#include "simd_kernels_prologue.hpp"

#include "zhang_suen_simd.hpp"

namespace weft::simd::WEFT_SIMD_NAMESPACE {
namespace {

// A bit-sliced count of eight inputs, saturating at two: per lane, whether at least one and at least two
// of them are set.
template <class Word>
struct CountToTwo {
  Word at_least_one;
  Word at_least_two;
};

template <class Word>
CountToTwo<Word> count_to_two(const Word (&x)[8]) {
  CountToTwo<Word> count{x[0], Word(0)};
  for (int i = 1; i < 8; ++i) {
    count.at_least_two = count.at_least_two | (count.at_least_one & x[i]);
    count.at_least_one = count.at_least_one | x[i];
  }
  return count;
}

// The pixels of `centre` that the sub-iteration deletes. p[0..7] are P2 … P9 (north, then clockwise).
template <class Word>
Word deletable(Word centre, const Word (&p)[8], bool second_subiteration) {
  Word background[8];
  Word rises[8];  // a 0→1 transition from P_k to P_{k+1} of the circular sequence P2 … P9, P2
  for (int k = 0; k < 8; ++k) {
    background[k] = ~p[k];
    rises[k] = background[k] & p[(k + 1) % 8];
  }
  // 2 ≤ B ≤ 6: at least two neighbours set and at least two clear.
  const Word b_in_range = count_to_two(p).at_least_two & count_to_two(background).at_least_two;
  const CountToTwo<Word> a = count_to_two(rises);
  const Word a_is_one = a.at_least_one & ~a.at_least_two;
  const Word n = p[0], e = p[2], s = p[4], w = p[6];
  // Sub-iteration 1: P2·P4·P6 = 0 and P4·P6·P8 = 0, i.e. not (P4 and P6 and (P2 or P8)).
  // Sub-iteration 2: P2·P4·P8 = 0 and P2·P6·P8 = 0, i.e. not (P2 and P8 and (P4 or P6)).
  const Word protected_pixels = second_subiteration ? (n & w & (e | s)) : (e & s & (n | w));
  return centre & b_in_range & a_is_one & ~protected_pixels;
}

// The eight neighbour words of the words at `i` (a scalar word or a vector of consecutive words). Bit b of
// a word is pixel 64·i + b, so the west neighbour is a left shift carrying the top bit of the word before.
template <class Word, class Load>
Word neighbours_and_centre(const std::uint64_t* above, const std::uint64_t* row, const std::uint64_t* below, int i,
                           Load load, Word (&p)[8]) {
  const Word a = load(above + i), a_prev = load(above + i - 1), a_next = load(above + i + 1);
  const Word c = load(row + i), c_prev = load(row + i - 1), c_next = load(row + i + 1);
  const Word b = load(below + i), b_prev = load(below + i - 1), b_next = load(below + i + 1);
  const auto west = [](Word x, Word prev) { return (x << 1) | (prev >> 63); };
  const auto east = [](Word x, Word next) { return (x >> 1) | (next << 63); };
  p[0] = a;                // P2 north
  p[1] = east(a, a_next);  // P3 north-east
  p[2] = east(c, c_next);  // P4 east
  p[3] = east(b, b_next);  // P5 south-east
  p[4] = b;                // P6 south
  p[5] = west(b, b_prev);  // P7 south-west
  p[6] = west(c, c_prev);  // P8 west
  p[7] = west(a, a_prev);  // P9 north-west
  return c;
}

bool subiteration_words(const std::uint64_t* above, const std::uint64_t* row, const std::uint64_t* below,
                        std::uint64_t* out, std::uint8_t* changed, int first, int count, bool second_subiteration) {
  using Batch = xsimd::batch<std::uint64_t, WEFT_SIMD_ARCH>;
  constexpr int lanes = static_cast<int>(Batch::size);
  const int end = first + count;
  bool any = false;
  int i = first;
  for (; i + lanes <= end; i += lanes) {
    Batch p[8];
    const Batch c = neighbours_and_centre<Batch>(
        above, row, below, i, [](const std::uint64_t* at) { return Batch::load_unaligned(at); }, p);
    const Batch deleted = deletable(c, p, second_subiteration);
    (c & ~deleted).store_unaligned(out + i);
    alignas(64) std::uint64_t lane_deleted[lanes];
    deleted.store_aligned(lane_deleted);
    for (int l = 0; l < lanes; ++l) {
      changed[i + l] = lane_deleted[l] != 0 ? 1 : 0;
      any |= lane_deleted[l] != 0;
    }
  }
  for (; i < end; ++i) {
    std::uint64_t p[8];
    const std::uint64_t c = neighbours_and_centre<std::uint64_t>(
        above, row, below, i, [](const std::uint64_t* at) { return *at; }, p);
    const std::uint64_t deleted = deletable(c, p, second_subiteration);
    out[i] = c & ~deleted;
    changed[i] = deleted != 0 ? 1 : 0;
    any |= deleted != 0;
  }
  return any;
}

}  // namespace

ZhangSuenKernels zhang_suen_kernels() { return {&subiteration_words}; }

}  // namespace weft::simd::WEFT_SIMD_NAMESPACE
