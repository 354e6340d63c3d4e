// Random binary images for the Zhang-Suen cross-check and tests (see zhang_suen_cases.hpp).
#include "weft/harness/check/zhang_suen_cases.hpp"

#include <algorithm>
#include <cmath>

namespace weft::harness {
namespace {

// Pixel-iterations the reference may spend on one case: thinning a shape of thickness t takes about t/2
// iterations over the whole image.
constexpr double work_budget = 1.5e6;

enum class Kind { noise, blobs, lines, strokes, all_background, all_foreground, holed_blobs };
constexpr int kind_count = 7;

const char* name(Kind kind) {
  switch (kind) {
    case Kind::noise: return "noise";
    case Kind::blobs: return "blobs";
    case Kind::lines: return "lines";
    case Kind::strokes: return "strokes";
    case Kind::all_background: return "all-background";
    case Kind::all_foreground: return "all-foreground";
    case Kind::holed_blobs: return "holed-blobs";
  }
  return "?";
}

struct Painter {
  CaseRandom& random;
  ImageView<std::uint8_t> image;
  bool any_nonzero_value;

  std::uint8_t value() { return any_nonzero_value ? static_cast<std::uint8_t>(random.integer(1, 255)) : 255; }
  double x() { return random.uniform(-2.0, image.width + 1.0); }
  double y() { return random.uniform(-2.0, image.height + 1.0); }

  void noise(double density) {
    for (int py = 0; py < image.height; ++py) {
      for (int px = 0; px < image.width; ++px) image.at(px, py) = random.chance(density) ? value() : 0;
    }
  }
  void blobs(double max_radius, int count) {
    for (int i = 0; i < count; ++i) {
      const double r = random.uniform(0.5, max_radius);
      if (random.chance(0.5)) {
        fill_disc(image, x(), y(), r, value());
        continue;
      }
      const int x0 = static_cast<int>(x()), y0 = static_cast<int>(y());
      const int w = static_cast<int>(random.integer(1, static_cast<std::int64_t>(2 * max_radius) + 1));
      const int h = static_cast<int>(random.integer(1, static_cast<std::int64_t>(2 * max_radius) + 1));
      for (int py = std::max(0, y0); py < std::min(image.height, y0 + h); ++py) {
        for (int px = std::max(0, x0); px < std::min(image.width, x0 + w); ++px) image.at(px, py) = value();
      }
    }
  }
  void lines(int count, double max_thickness) {
    for (int i = 0; i < count; ++i) draw_stroke(image, x(), y(), x(), y(), random.uniform(0.5, max_thickness), value());
  }
  // Polylines of short segments turning a little at each step, like handwriting.
  void strokes(int count, double max_thickness) {
    for (int i = 0; i < count; ++i) {
      double px = x(), py = y(), heading = random.uniform(0, 6.2832);
      const double thickness = random.uniform(0.5, max_thickness);
      const double step = std::max(2.0, std::min(image.width, image.height) / 12.0);
      for (int s = static_cast<int>(random.integer(2, 12)); s > 0; --s) {
        heading += random.uniform(-1.2, 1.2);
        const double nx = px + step * std::cos(heading), ny = py + step * std::sin(heading);
        draw_stroke(image, px, py, nx, ny, thickness, value());
        px = nx;
        py = ny;
      }
    }
  }
  void holes(double density) {
    for (int py = 0; py < image.height; ++py) {
      for (int px = 0; px < image.width; ++px) {
        if (random.chance(density)) image.at(px, py) = 0;
      }
    }
  }
};

void fill(ImageView<std::uint8_t> image, std::uint8_t value) {
  for (int y = 0; y < image.height; ++y) std::fill_n(image.row(y), image.width, value);
}

}  // namespace

void fill_disc(ImageView<std::uint8_t> image, double cx, double cy, double radius, std::uint8_t value) {
  const int y0 = std::max(0, static_cast<int>(std::floor(cy - radius)));
  const int y1 = std::min(image.height - 1, static_cast<int>(std::ceil(cy + radius)));
  const int x0 = std::max(0, static_cast<int>(std::floor(cx - radius)));
  const int x1 = std::min(image.width - 1, static_cast<int>(std::ceil(cx + radius)));
  for (int y = y0; y <= y1; ++y) {
    for (int x = x0; x <= x1; ++x) {
      if ((x - cx) * (x - cx) + (y - cy) * (y - cy) <= radius * radius) image.at(x, y) = value;
    }
  }
}

void draw_stroke(ImageView<std::uint8_t> image, double x0, double y0, double x1, double y1, double thickness,
                 std::uint8_t value) {
  const double length = std::hypot(x1 - x0, y1 - y0);
  const int steps = std::max(1, static_cast<int>(std::ceil(length * 2)));
  for (int s = 0; s <= steps; ++s) {
    const double t = static_cast<double>(s) / steps;
    fill_disc(image, x0 + t * (x1 - x0), y0 + t * (y1 - y0), thickness / 2, value);
  }
}

BinaryCase random_binary_case(CaseRandom& random, CaseSize size) {
  const double pixels = static_cast<double>(size.width) * size.height;
  const double thickest = std::max(1.0, work_budget / pixels);  // the thickest shape the budget allows
  auto kind = static_cast<Kind>(random.integer(0, kind_count - 1));
  if (kind == Kind::all_foreground && std::min(size.width, size.height) > 2 * thickest) kind = Kind::blobs;

  const int pad = random.chance(0.2) ? static_cast<int>(random.integer(1, 9)) : 0;
  BinaryCase c;
  c.storage = Image<std::uint8_t>(size.width + pad, size.height);
  for (int y = 0; y < size.height; ++y) {
    for (int x = size.width; x < size.width + pad; ++x) c.storage.at(x, y) = static_cast<std::uint8_t>(random.bits());
  }
  ImageView<std::uint8_t> view = c.storage.view();
  view.width = size.width;  // a window that skips the padding columns
  Painter paint{random, view, random.chance(0.3)};
  const int count = static_cast<int>(random.integer(1, 12));
  const double max_radius = std::min(thickest / 2, std::max(1.0, std::max(size.width, size.height) / 4.0));
  switch (kind) {
    case Kind::noise: paint.noise(random.uniform(0.05, 0.6)); break;
    case Kind::blobs: paint.blobs(max_radius, count); break;
    case Kind::lines: paint.lines(count, std::min(6.0, thickest)); break;
    case Kind::strokes: paint.strokes(count, std::min(6.0, thickest)); break;
    case Kind::all_background: fill(view, 0); break;
    case Kind::all_foreground: fill(view, paint.value()); break;
    case Kind::holed_blobs:
      paint.blobs(max_radius, count);
      paint.holes(random.uniform(0.001, 0.05));
      break;
  }
  c.view = view;
  c.description = describe_size(c.view) + " " + name(kind) + (paint.any_nonzero_value ? " values 1-255" : "") +
                  (pad ? " stride+" + std::to_string(pad) : "");
  return c;
}

}  // namespace weft::harness
