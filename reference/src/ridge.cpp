// Reference multiscale ridge filter: seed 002 eq. (1), evaluated plane by plane exactly as the spec
// (kernels/include/weft/kernels/ridge.hpp) states each float operation. Compiled with -ffp-contract=off.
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

void scale_into(const Plane& h, float sigma, ImageView<float> maps) {
  const std::vector<float> w = gaussian_half_kernel(sigma);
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

void ridge(ConstImageView<float> height, ImageView<float> maps, const std::vector<float>& sigmas) {
  Plane h(height.width, height.height);
  for (int y = 0; y < height.height; ++y) {
    for (int x = 0; x < height.width; ++x) {
      const float v = height.at(x, y);
      h.at(x, y) = std::isnan(v) ? 0.0f : v;
    }
  }
  for (int p = 0; p < 4; ++p) {
    for (int y = 0; y < height.height; ++y) std::fill_n(maps.row(y, p), height.width, 0.0f);
  }
  for (float sigma : sigmas) scale_into(h, sigma, maps);
  for (int y = 0; y < height.height; ++y) {
    for (int x = 0; x < height.width; ++x) {
      if (!std::isnan(height.at(x, y))) continue;
      for (int p = 0; p < 4; ++p) maps.at(x, y, p) = 0.0f;
    }
  }
}

}  // namespace weft::reference
