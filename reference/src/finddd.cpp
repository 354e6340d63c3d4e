// Scalar FINDDD: one pixel at a time, the function exactly as weft/kernels/finddd.hpp states it.
#include "weft/reference/finddd.hpp"

#include <cmath>
#include <limits>
#include <vector>

#include "weft/core/compact_descriptor.hpp"

namespace weft::reference {
namespace {

std::int32_t box(ConstImageView<std::int32_t> table, int x0, int y0, int x1, int y1, int plane) {
  return table.at(x1, y1, plane) - table.at(x0, y1, plane) - table.at(x1, y0, plane) + table.at(x0, y0, plane);
}

bool finite_normal(ConstImageView<float> normals, int x, int y) {
  return std::isfinite(normals.at(x, y, 0)) && std::isfinite(normals.at(x, y, 1)) && std::isfinite(normals.at(x, y, 2));
}

// The float value of a sum h: h · (1/T), the descriptor's single L1 normalization (§5 step 4).
struct FloatValue {
  float inverse_total;
  float operator()(std::int32_t h) const { return static_cast<float>(h) * inverse_total; }
  static float invalid() { return std::numeric_limits<float>::quiet_NaN(); }
};

// The compact value: h · (S/T) rounded half up and saturated (finddd::compact_value).
struct CompactValue {
  float scale_over_total;
  std::uint8_t operator()(std::int32_t h) const {
    return finddd::compact_value(static_cast<float>(h) * scale_over_total);
  }
  static std::uint8_t invalid() { return 0; }
};

// Sub-region sums H[c][b] (eq. 9), each turned into its output value.
template <class T, class Value>
void describe_pixel(ConstImageView<std::int32_t> table, const finddd::SupportGrid& grid, int left, int top, Value value,
                    ImageView<T> descriptors, int i, int j) {
  const int bins = table.planes;
  const int g = grid.cells_per_side;
  for (int cy = 0; cy < g; ++cy) {
    for (int cx = 0; cx < g; ++cx) {
      const int x0 = left + grid.edge(cx), x1 = left + grid.edge(cx + 1);
      const int y0 = top + grid.edge(cy), y1 = top + grid.edge(cy + 1);
      for (int b = 0; b < bins; ++b) {
        descriptors.at(i, j, (cy * g + cx) * bins + b) = value(box(table, x0, y0, x1, y1, b));
      }
    }
  }
}

// Every output pixel: support total T, validity, then its values; `make_value(T)` gives the pixel's map.
template <class T, class MakeValue>
void describe_all(ConstImageView<std::int32_t> table, ConstImageView<float> normals, const finddd::SupportGrid& grid,
                  int origin_x, int origin_y, ImageView<T> descriptors, ImageView<std::uint8_t> valid,
                  MakeValue make_value) {
  const int s = grid.support_side;
  for (int j = 0; j < descriptors.height; ++j) {
    for (int i = 0; i < descriptors.width; ++i) {
      const int x = origin_x + i, y = origin_y + j;
      const int left = x - grid.half(), top = y - grid.half();
      const bool fits = left >= 0 && top >= 0 && left + s <= normals.width && top + s <= normals.height;
      std::int32_t total = 0;
      for (int b = 0; fits && b < table.planes; ++b) total += box(table, left, top, left + s, top + s, b);
      const bool ok = fits && finite_normal(normals, x, y) && total > 0;
      valid.at(i, j) = ok ? 1 : 0;
      if (ok) {
        describe_pixel(table, grid, left, top, make_value(total), descriptors, i, j);
      } else {
        for (int p = 0; p < descriptors.planes; ++p) descriptors.at(i, j, p) = decltype(make_value(total))::invalid();
      }
    }
  }
}

}  // namespace

void finddd_votes(ConstImageView<float> normals, const finddd::OrientationBins& bins, bool soft_voting,
                  ImageView<std::uint8_t> votes) {
  std::vector<std::uint8_t> pixel_votes(bins.count());
  for (int y = 0; y < normals.height; ++y) {
    for (int x = 0; x < normals.width; ++x) {
      finddd::normal_votes(bins, soft_voting, normals.at(x, y, 0), normals.at(x, y, 1), normals.at(x, y, 2),
                           pixel_votes.data());
      for (int b = 0; b < bins.count(); ++b) votes.at(x, y, b) = pixel_votes[b];
    }
  }
}

void finddd_describe(ConstImageView<std::int32_t> table, ConstImageView<float> normals, const finddd::SupportGrid& grid,
                     int origin_x, int origin_y, ImageView<float> descriptors, ImageView<std::uint8_t> valid) {
  describe_all(table, normals, grid, origin_x, origin_y, descriptors, valid,
               [](std::int32_t total) { return FloatValue{1.0f / static_cast<float>(total)}; });
}

void finddd_describe(ConstImageView<std::int32_t> table, ConstImageView<float> normals, const finddd::SupportGrid& grid,
                     int origin_x, int origin_y, ImageView<std::uint8_t> descriptors, ImageView<std::uint8_t> valid) {
  const float scale = finddd::compact_scale(grid.cells_per_side);
  describe_all(table, normals, grid, origin_x, origin_y, descriptors, valid,
               [scale](std::int32_t total) { return CompactValue{scale / static_cast<float>(total)}; });
}

}  // namespace weft::reference
