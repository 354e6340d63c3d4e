// Reference multiscale ridge filter: seed 002 eq. (1) on an octave pyramid, evaluated plane by plane exactly
// as the spec (kernels/include/weft/kernels/ridge.hpp) states each float operation. Compiled with
// -ffp-contract=off.
#include "weft/reference/ridge.hpp"

#include <algorithm>
#include <cmath>

#include "weft/core/gaussian_kernel.hpp"

namespace weft::reference {
namespace {

// The spec's comparisons, written out so that every backend can repeat them exactly (std::max and SIMD max
// instructions disagree on which operand wins a tie or a NaN).
float pos(float v) { return v > 0.0f ? v : 0.0f; }
float smaller(float a, float b) { return b < a ? b : a; }

// A dense float plane whose reads clamp coordinates to the image (the replicate border of the spec).
struct Plane {
  int width = 0;
  int height = 0;
  std::vector<float> values;

  Plane(int w, int h) : width(w), height(h), values(static_cast<std::size_t>(w) * h, 0.0f) {}
  float& at(int x, int y) { return values[static_cast<std::size_t>(y) * width + x]; }
  float clamped(int x, int y) const {
    x = std::clamp(x, 0, width - 1);
    y = std::clamp(y, 0, height - 1);
    return values[static_cast<std::size_t>(y) * width + x];
  }
};

// Step 1: rows, then columns, each term one multiply then one add, k ascending.
Plane smooth(const Plane& in, const std::vector<float>& w) {
  const int r = static_cast<int>(w.size()) - 1;
  Plane rows(in.width, in.height);
  for (int y = 0; y < in.height; ++y) {
    for (int x = 0; x < in.width; ++x) {
      float sum = w[0] * in.clamped(x, y);
      for (int k = 1; k <= r; ++k) sum = sum + w[k] * (in.clamped(x - k, y) + in.clamped(x + k, y));
      rows.at(x, y) = sum;
    }
  }
  Plane out(in.width, in.height);
  for (int y = 0; y < in.height; ++y) {
    for (int x = 0; x < in.width; ++x) {
      float sum = w[0] * rows.clamped(x, y);
      for (int k = 1; k <= r; ++k) sum = sum + w[k] * (rows.clamped(x, y - k) + rows.clamped(x, y + k));
      out.at(x, y) = sum;
    }
  }
  return out;
}

struct Gradients {
  Plane gx, gy;
};

// Step 2: Sobel responses divided by 8 (the weights' sum), i.e. a slope per pixel.
Gradients sobel(const Plane& s) {
  Gradients g{Plane(s.width, s.height), Plane(s.width, s.height)};
  for (int y = 0; y < s.height; ++y) {
    for (int x = 0; x < s.width; ++x) {
      const float ax = s.clamped(x + 1, y - 1) - s.clamped(x - 1, y - 1);
      const float bx = s.clamped(x + 1, y) - s.clamped(x - 1, y);
      const float cx = s.clamped(x + 1, y + 1) - s.clamped(x - 1, y + 1);
      g.gx.at(x, y) = ((ax + 2.0f * bx) + cx) * 0.125f;
      const float ay = s.clamped(x - 1, y + 1) - s.clamped(x - 1, y - 1);
      const float by = s.clamped(x, y + 1) - s.clamped(x, y - 1);
      const float cy = s.clamped(x + 1, y + 1) - s.clamped(x + 1, y - 1);
      g.gy.at(x, y) = ((ay + 2.0f * by) + cy) * 0.125f;
    }
  }
  return g;
}

// Step 4: the dominant eigenvector of [[jxx, jxy], [jxy, jyy]] by the half-angle formulas.
void dominant_direction(float jxx, float jxy, float jyy, float& nx, float& ny) {
  const float d = jxx - jyy;
  const float e = 2.0f * jxy;
  const float q = std::sqrt(d * d + e * e);
  const float c2 = q > 0.0f ? d / q : 1.0f;
  nx = std::sqrt(pos((1.0f + c2) * 0.5f));
  const float m = std::sqrt(pos((1.0f - c2) * 0.5f));
  ny = e < 0.0f ? -m : m;
}

// Step 5's bilinear sample at (px, py), the position clamped into the image first.
float bilinear(const Plane& p, float px, float py) {
  px = smaller(pos(px), static_cast<float>(p.width - 1));
  py = smaller(pos(py), static_cast<float>(p.height - 1));
  const float fx = std::floor(px), fy = std::floor(py);
  const int x0 = static_cast<int>(fx), y0 = static_cast<int>(fy);
  const int x1 = std::min(x0 + 1, p.width - 1), y1 = std::min(y0 + 1, p.height - 1);
  const float tx = px - fx, ty = py - fy;
  const float v00 = p.clamped(x0, y0), v10 = p.clamped(x1, y0), v01 = p.clamped(x0, y1), v11 = p.clamped(x1, y1);
  const float a = v00 + tx * (v10 - v00);
  const float b = v01 + tx * (v11 - v01);
  return a + ty * (b - a);
}

// Step 5, eq. (1): the smaller of the rising flank σ before u and the falling flank σ after it, times σ.
float line_response(const Gradients& g, int x, int y, float sigma, float nx, float ny) {
  const float ox = sigma * nx, oy = sigma * ny;
  const float xl = static_cast<float>(x) - ox, yl = static_cast<float>(y) - oy;
  const float xr = static_cast<float>(x) + ox, yr = static_cast<float>(y) + oy;
  const float sl = bilinear(g.gx, xl, yl) * nx + bilinear(g.gy, xl, yl) * ny;
  const float sr = bilinear(g.gx, xr, yr) * nx + bilinear(g.gy, xr, yr) * ny;
  return sigma * smaller(pos(sl), pos(-sr));
}

// Steps 1–6 of one scale at one level: smoothing with `w`, eq. (1)'s flanks `sigma` pixels of this level away.
void scale_into(const Plane& h, const std::vector<float>& w, float sigma, ImageView<float> maps) {
  const Gradients g = sobel(smooth(h, w));
  Plane products[3] = {Plane(h.width, h.height), Plane(h.width, h.height), Plane(h.width, h.height)};
  for (std::size_t i = 0; i < h.values.size(); ++i) {
    products[0].values[i] = g.gx.values[i] * g.gx.values[i];
    products[1].values[i] = g.gx.values[i] * g.gy.values[i];
    products[2].values[i] = g.gy.values[i] * g.gy.values[i];
  }
  const Plane jxx = smooth(products[0], w), jxy = smooth(products[1], w), jyy = smooth(products[2], w);
  for (int y = 0; y < h.height; ++y) {
    for (int x = 0; x < h.width; ++x) {
      const std::size_t i = static_cast<std::size_t>(y) * h.width + x;
      float nx = 0, ny = 0;
      dominant_direction(jxx.values[i], jxy.values[i], jyy.values[i], nx, ny);
      const float r = line_response(g, x, y, sigma, nx, ny);
      if (!(r > maps.at(x, y, 0))) continue;  // step 6: strictly better only, so the first best σ stays
      maps.at(x, y, 0) = r;
      maps.at(x, y, 1) = nx;
      maps.at(x, y, 2) = ny;
      maps.at(x, y, 3) = sigma;
    }
  }
}

// Step P: the level below smoothed with the binomial pre-blur, every other pixel of every other row kept.
Plane reduce(const Plane& in) {
  const Plane blurred = smooth(in, ridge_pyramid_weights);
  Plane out(ridge_level_size(in.width, 1), ridge_level_size(in.height, 1));
  for (int y = 0; y < out.height; ++y) {
    for (int x = 0; x < out.width; ++x) out.at(x, y) = blurred.clamped(2 * x, 2 * y);
  }
  return out;
}

// Step M's interpolation halfway between b and c: the Catmull–Rom cubic through a, b, c, d at t = 1/2,
// (9(b + c) − (a + d)) / 16. Unlike the linear mean it can rise above b and c, so that a maximum between
// two coarse pixels stays between them instead of snapping onto one of them.
float halfway(float a, float b, float c, float d) { return 0.5625f * (b + c) - 0.0625f * (a + d); }

// Step M: the maps of a level merged into those of the level below it. Coarse pixel (i, j) sits on fine
// pixel (2i, 2j); the response is interpolated halfway between coarse pixels, the direction and scale are
// the covering coarse pixel's (interpolating n would average n with −n).
void merge(ConstImageView<float> coarse, ImageView<float> fine) {
  const auto r = [&](int i, int j) {
    return coarse.at(std::clamp(i, 0, coarse.width - 1), std::clamp(j, 0, coarse.height - 1), 0);
  };
  // Down the columns first, then along the row.
  const auto column = [&](int i, int y) {
    const int j = y / 2;
    return y % 2 == 0 ? r(i, j) : halfway(r(i, j - 1), r(i, j), r(i, j + 1), r(i, j + 2));
  };
  for (int y = 0; y < fine.height; ++y) {
    const int j = y / 2;
    for (int x = 0; x < fine.width; ++x) {
      const int i = x / 2;
      const float up =
          x % 2 == 0 ? column(i, y) : halfway(column(i - 1, y), column(i, y), column(i + 1, y), column(i + 2, y));
      const float candidate = coarse.at(i, j, 0) > 0.0f ? up : 0.0f;
      if (!(candidate > fine.at(x, y, 0))) continue;  // step 6 across levels: the finer one wins ties
      fine.at(x, y, 0) = candidate;
      fine.at(x, y, 1) = coarse.at(i, j, 1);
      fine.at(x, y, 2) = coarse.at(i, j, 2);
      fine.at(x, y, 3) = 2.0f * coarse.at(i, j, 3);
    }
  }
}

Plane plane_of(ConstImageView<float> in) {
  Plane p(in.width, in.height);
  for (int y = 0; y < in.height; ++y) std::copy_n(in.row(y), in.width, &p.at(0, y));
  return p;
}

Image<float> image_of(const Plane& p) {
  Image<float> image(p.width, p.height);
  std::copy(p.values.begin(), p.values.end(), image.data());
  return image;
}

}  // namespace

Image<float> ridge_gaussian(ConstImageView<float> in, float sigma) {
  return image_of(smooth(plane_of(in), gaussian_half_kernel(sigma)));
}

void ridge_sobel(ConstImageView<float> smoothed, Image<float>& gx, Image<float>& gy) {
  const Gradients g = sobel(plane_of(smoothed));
  gx = image_of(g.gx);
  gy = image_of(g.gy);
}

Image<float> ridge_reduce(ConstImageView<float> in) { return image_of(reduce(plane_of(in))); }

int ridge_level_size(int size, int level) {
  for (int l = 0; l < level; ++l) size = (size + 1) / 2;
  return size;
}

int ridge_level(float sigma, int width, int height, int pyramid_levels) {
  // A level must stay as large as the smallest input (ridge::min_side), and σ at least
  // ridge_min_level_sigma of its pixels, so that its Gaussian still smooths over what the decimation folds
  // (see ridge.hpp, step P).
  constexpr int min_level_side = 5;
  for (int level = pyramid_levels; level > 0; --level) {
    const bool large =
        ridge_level_size(width, level) >= min_level_side && ridge_level_size(height, level) >= min_level_side;
    if (large && sigma >= ridge_min_level_sigma * static_cast<float>(1 << level)) return level;
  }
  return 0;
}

float ridge_smoothing_sigma(float sigma, int level) {
  if (level == 0) return sigma;
  // Each reduction's binomial adds variance 1 in its input's pixels, 4^l in full-resolution ones: after
  // `level` of them (4^level − 1) / 3.
  const float preblur_variance = static_cast<float>(((1 << (2 * level)) - 1) / 3);
  return std::sqrt(sigma * sigma - preblur_variance) / static_cast<float>(1 << level);
}

void ridge(ConstImageView<float> height, ImageView<float> maps, const std::vector<float>& sigmas, int pyramid_levels) {
  std::vector<Plane> levels{Plane(height.width, height.height)};
  for (int y = 0; y < height.height; ++y) {
    for (int x = 0; x < height.width; ++x) {
      const float v = height.at(x, y);
      levels[0].at(x, y) = std::isnan(v) ? 0.0f : v;
    }
  }
  int top = 0;
  for (float sigma : sigmas) top = std::max(top, ridge_level(sigma, height.width, height.height, pyramid_levels));
  while (static_cast<int>(levels.size()) <= top) levels.push_back(reduce(levels.back()));
  for (int p = 0; p < 4; ++p) {
    for (int y = 0; y < height.height; ++y) std::fill_n(maps.row(y, p), height.width, 0.0f);
  }
  // Coarsest first, so that each level's maps are merged into the next finer one once complete.
  Image<float> coarser;
  for (int level = top; level >= 0; --level) {
    const Plane& h = levels[static_cast<std::size_t>(level)];
    Image<float> level_maps = level > 0 ? Image<float>(h.width, h.height, 4, 0.0f) : Image<float>();
    const ImageView<float> out = level > 0 ? level_maps.view() : maps;
    for (float sigma : sigmas) {
      if (ridge_level(sigma, height.width, height.height, pyramid_levels) != level) continue;
      const std::vector<float> w = gaussian_half_kernel(ridge_smoothing_sigma(sigma, level));
      scale_into(h, w, sigma / static_cast<float>(1 << level), out);
    }
    if (level < top) merge(coarser.view(), out);
    coarser = std::move(level_maps);
  }
  for (int y = 0; y < height.height; ++y) {
    for (int x = 0; x < height.width; ++x) {
      if (!std::isnan(height.at(x, y))) continue;
      for (int p = 0; p < 4; ++p) maps.at(x, y, p) = 0.0f;
    }
  }
}

}  // namespace weft::reference
