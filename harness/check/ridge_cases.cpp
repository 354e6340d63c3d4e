// Random height maps for the ridge cross-check and synthetic folds for tests (see ridge_cases.hpp).
#include "weft/harness/check/ridge_cases.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

namespace weft::harness {
namespace {
// Pixels a case may have: the reference filters about a hundred thousand pixels a second per scale.
constexpr double max_case_pixels = 60000;

enum class Kind { folds, steps, noise, constant, huge, tiny };
constexpr int kind_count = 6;

const char* name(Kind kind) {
  switch (kind) {
    case Kind::folds: return "folds";
    case Kind::steps: return "steps";
    case Kind::noise: return "noise";
    case Kind::constant: return "constant";
    case Kind::huge: return "huge-folds";
    case Kind::tiny: return "tiny-folds";
  }
  return "?";
}

CaseSize bounded(CaseSize size) {
  const double pixels = static_cast<double>(size.width) * size.height;
  if (pixels <= max_case_pixels) return size;
  const double shrink = std::sqrt(max_case_pixels / pixels);
  return {std::max(1, static_cast<int>(size.width * shrink)), std::max(1, static_cast<int>(size.height * shrink))};
}

void random_folds(CaseRandom& random, ImageView<float> h, double scale) {
  const int count = static_cast<int>(random.integer(1, 6));
  for (int i = 0; i < count; ++i) {
    Fold f;
    f.crest_x = random.uniform(-5, h.width + 5);
    f.crest_y = random.uniform(-5, h.height + 5);
    f.direction_deg = random.uniform(0, 180);
    f.half_width_px = random.uniform(0.7, 12);
    f.amplitude = scale * random.uniform(-0.3, 1.0);
    add_fold(h, f);
  }
}

void random_steps(CaseRandom& random, ImageView<float> h) {
  const int count = static_cast<int>(random.integer(1, 8));
  for (int i = 0; i < count; ++i) {
    const int x0 = static_cast<int>(random.integer(0, h.width - 1)),
              y0 = static_cast<int>(random.integer(0, h.height - 1));
    const int x1 = static_cast<int>(random.integer(x0, h.width - 1)),
              y1 = static_cast<int>(random.integer(y0, h.height - 1));
    const float v = static_cast<float>(random.uniform(-0.1, 0.3));
    for (int y = y0; y <= y1; ++y) {
      for (int x = x0; x <= x1; ++x) h.at(x, y) += v;
    }
  }
}

void punch_holes(CaseRandom& random, ImageView<float> h) {
  const float nan = std::numeric_limits<float>::quiet_NaN();
  const double density = random.uniform(0.0, 0.2);
  for (int y = 0; y < h.height; ++y) {
    for (int x = 0; x < h.width; ++x) {
      if (random.chance(density * 0.2)) h.at(x, y) = nan;
    }
  }
  const int blobs = static_cast<int>(random.integer(0, 3));
  for (int i = 0; i < blobs; ++i) {
    const double cx = random.uniform(0, h.width), cy = random.uniform(0, h.height), r = random.uniform(1, 10);
    for (int y = 0; y < h.height; ++y) {
      for (int x = 0; x < h.width; ++x) {
        if ((x - cx) * (x - cx) + (y - cy) * (y - cy) <= r * r) h.at(x, y) = nan;
      }
    }
  }
}

std::vector<float> random_sigmas(CaseRandom& random) {
  if (random.chance(0.3)) return {2.0f, 3.0f, 4.0f, 6.0f};
  std::vector<float> sigmas(static_cast<std::size_t>(random.integer(1, 4)));
  for (float& s : sigmas) s = static_cast<float>(random.chance(0.05) ? 32.0 : random.uniform(0.5, 9.0));
  return sigmas;
}

void fill(CaseRandom& random, Kind kind, ImageView<float> h) {
  const float base = static_cast<float>(random.uniform(-0.5, 1.5));
  for (int y = 0; y < h.height; ++y) std::fill_n(h.row(y), h.width, base);
  switch (kind) {
    case Kind::folds: random_folds(random, h, 0.05); break;
    case Kind::steps: random_steps(random, h); break;
    case Kind::noise: add_noise(h, random.uniform(0.001, 0.1), random.bits()); break;
    case Kind::constant: break;
    case Kind::huge: random_folds(random, h, 1e7); break;
    case Kind::tiny: random_folds(random, h, 1e-4); break;
  }
  if (kind == Kind::folds || kind == Kind::steps) add_noise(h, random.uniform(0, 0.002), random.bits());
}

}  // namespace

double crest_distance(const Fold& fold, double x, double y) {
  const double a = fold.direction_deg * std::numbers::pi / 180.0;
  return -(x - fold.crest_x) * std::sin(a) + (y - fold.crest_y) * std::cos(a);
}

void add_fold(ImageView<float> height, const Fold& fold) {
  for (int y = 0; y < height.height; ++y) {
    for (int x = 0; x < height.width; ++x) {
      const double d = crest_distance(fold, x, y);
      height.at(x, y) +=
          static_cast<float>(fold.amplitude * std::exp(-d * d / (2 * fold.half_width_px * fold.half_width_px)));
    }
  }
}

void add_noise(ImageView<float> height, double noise, std::uint64_t seed) {
  CaseRandom random(seed);
  for (int y = 0; y < height.height; ++y) {
    for (int x = 0; x < height.width; ++x) height.at(x, y) += static_cast<float>(random.uniform(-noise, noise));
  }
}

HeightCase random_height_case(CaseRandom& random, CaseSize size) {
  size = bounded(size);
  const Kind kind = static_cast<Kind>(random.integer(0, kind_count - 1));
  const int padding = random.chance(0.5) ? static_cast<int>(random.integer(1, 9)) : 0;
  HeightCase c;
  c.storage = Image<float>(size.width + padding, size.height, 1, -7.5f);
  c.view = {c.storage.data(), size.width, size.height, 1, size.width + padding, 0};
  const ImageView<float> h{c.storage.data(), size.width, size.height, 1, size.width + padding, 0};
  fill(random, kind, h);
  const bool holes = random.chance(0.4);
  if (holes) punch_holes(random, h);
  const bool infinite = random.chance(0.03);
  if (infinite)
    h.at(static_cast<int>(random.integer(0, size.width - 1)), static_cast<int>(random.integer(0, size.height - 1))) =
        std::numeric_limits<float>::infinity();
  c.sigmas = random_sigmas(random);
  c.pyramid_levels = static_cast<int>(random.integer(0, 2));  // ridge::max_pyramid_levels
  c.description = std::to_string(size.width) + "x" + std::to_string(size.height) + " " + name(kind) +
                  (holes ? " holes" : "") + (infinite ? " inf" : "") + " levels " + std::to_string(c.pyramid_levels) +
                  " sigmas";
  // Appended, not " " + std::string: GCC 12 warns a false -Wrestrict inside that operator+.
  for (float s : c.sigmas) c.description.append(" ").append(std::to_string(s));
  return c;
}

}  // namespace weft::harness
