// Ridge points moved to the height maximum across their fold (see the header).
#include "weft/engine/pickup/crest_refinement.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>
#include <string>

#include "weft/core/error.hpp"

namespace weft::ridge {
namespace {

constexpr float nan = std::numeric_limits<float>::quiet_NaN();

// Bilinear height at (x, y); NaN where one of the four pixels is NaN or outside the image.
float bilinear(ConstImageView<float> h, float x, float y) {
  const int x0 = static_cast<int>(std::floor(x)), y0 = static_cast<int>(std::floor(y));
  if (x0 < 0 || y0 < 0 || x0 + 1 >= h.width || y0 + 1 >= h.height) return nan;
  const float fx = x - static_cast<float>(x0), fy = y - static_cast<float>(y0);
  const float top = (1 - fx) * h.at(x0, y0) + fx * h.at(x0 + 1, y0);
  const float bottom = (1 - fx) * h.at(x0, y0 + 1) + fx * h.at(x0 + 1, y0 + 1);
  return (1 - fy) * top + fy * bottom;  // NaN in, NaN out
}

struct Line {
  float x, y, nx, ny;  // the point's position and normal
};

// Heights on the line parallel to l's normal `along` px beside it along the fold, at the profile's
// samples −half … half (step_px apart); NaN where a bilinear sample touches a NaN or leaves the image.
std::vector<float> line_heights(ConstImageView<float> h, const Line& l, float along, int half, float step_px) {
  std::vector<float> line(static_cast<std::size_t>(2 * half + 1));
  for (int i = -half; i <= half; ++i) {
    const float across = static_cast<float>(i) * step_px;
    line[static_cast<std::size_t>(i + half)] =
        bilinear(h, l.x + across * l.nx - along * l.ny, l.y + across * l.ny + along * l.nx);
  }
  return line;
}

// Holes from the first cliff on either side of the middle sample outwards: a height step larger than
// `cliff` between neighbouring finite samples (across holes, which a sensor leaves in the shadow of such an
// edge) is taken for an occluding edge (a layer's edge over what lies below), not a fold's flank.
struct Cuts {
  bool before = false, after = false;  // whether a cliff was found before / after the middle sample
};

Cuts cut_at_cliffs(std::vector<float>& line, std::size_t middle, float cliff) {
  Cuts cuts;
  if (cliff == 0) return cuts;
  std::optional<std::size_t> last;
  for (std::size_t i = middle; i < line.size(); ++i) {
    if (std::isnan(line[i])) continue;
    if (last && std::fabs(line[i] - line[*last]) > cliff) {
      std::fill(line.begin() + static_cast<long>(*last) + 1, line.end(), nan);
      cuts.after = true;
      break;
    }
    last = i;
  }
  last.reset();
  for (std::size_t i = middle + 1; i-- > 0;) {
    if (std::isnan(line[i])) continue;
    if (last && std::fabs(line[i] - line[*last]) > cliff) {
      std::fill(line.begin(), line.begin() + static_cast<long>(*last), nan);
      cuts.before = true;
      break;
    }
    last = i;
  }
  return cuts;
}

// The profile across the fold: each sample the mean of the finite heights on the lines 1 px apart along
// the fold, each line cut at its own first cliffs. Cut line by line, a layer's edge that crosses the fold
// obliquely stays one step on every line; cut after averaging, it would be smeared over several samples
// into a slope no steeper than a flank.
std::vector<float> profile_across(ConstImageView<float> height, const Line& l, int half, int along_half,
                                  const CrestRefineParams& params) {
  std::vector<double> sum(static_cast<std::size_t>(2 * half + 1), 0.0);
  std::vector<int> count(sum.size(), 0);
  for (int b = -along_half; b <= along_half; ++b) {
    std::vector<float> line = line_heights(height, l, static_cast<float>(b), half, params.step_px);
    cut_at_cliffs(line, static_cast<std::size_t>(half), params.cliff);
    for (std::size_t i = 0; i < line.size(); ++i) {
      if (std::isnan(line[i])) continue;
      sum[i] += line[i];
      ++count[i];
    }
  }
  std::vector<float> profile(sum.size(), nan);
  for (std::size_t i = 0; i < sum.size(); ++i) {
    if (count[i] > 0) profile[i] = static_cast<float>(sum[i] / count[i]);
  }
  return profile;
}

// Normalized Gaussian smoothing over the samples that are not holes (holes stay holes).
std::vector<float> smoothed(const std::vector<float>& p, float sigma_samples) {
  const int radius = static_cast<int>(std::ceil(3 * sigma_samples));
  const int n = static_cast<int>(p.size());
  std::vector<double> weights(static_cast<std::size_t>(radius) + 1);  // by |k − i|, once per profile
  for (int j = 0; j <= radius; ++j) {
    const double d = static_cast<double>(j) / sigma_samples;
    weights[static_cast<std::size_t>(j)] = std::exp(-0.5 * d * d);
  }
  std::vector<float> out(p.size(), nan);
  for (int i = 0; i < n; ++i) {
    if (std::isnan(p[static_cast<std::size_t>(i)])) continue;
    double sum = 0, weight = 0;
    for (int k = std::max(0, i - radius); k <= std::min(n - 1, i + radius); ++k) {
      const float v = p[static_cast<std::size_t>(k)];
      if (std::isnan(v)) continue;
      const double w = weights[static_cast<std::size_t>(std::abs(k - i))];
      sum += w * v;
      weight += w;
    }
    out[static_cast<std::size_t>(i)] = static_cast<float>(sum / weight);
  }
  return out;
}

// The middle of the profile's cap: the contiguous stretch around its highest sample `top` that lies within
// `depth` of it, its ends interpolated linearly where the profile crosses that level; none when the stretch
// reaches the window's end or a hole (the cap is not all inside the window).
std::optional<float> cap_middle(const std::vector<float>& p, int top, float depth) {
  const float level = p[static_cast<std::size_t>(top)] - depth;
  const auto crossing = [&](int step) -> std::optional<float> {
    for (int i = top; i + step >= 0 && i + step < static_cast<int>(p.size()); i += step) {
      const float next = p[static_cast<std::size_t>(i + step)];
      if (std::isnan(next)) return std::nullopt;
      if (next < level) {
        const float here = p[static_cast<std::size_t>(i)];
        return static_cast<float>(i) + static_cast<float>(step) * (here - level) / (here - next);
      }
    }
    return std::nullopt;
  };
  const std::optional<float> first = crossing(-1), last = crossing(1);
  if (!first || !last) return std::nullopt;
  return 0.5f * (*first + *last);
}

// The profile's crest, in samples from the first one: the middle of its top cap_depth deep (cap_middle), or
// without one the highest sample refined by the parabola through it and its neighbours; none when the
// highest sample is at an end or next to a hole (no interior maximum).
std::optional<float> profile_crest(const std::vector<float>& p, float cap_depth) {
  int best = -1;
  for (int i = 0; i < static_cast<int>(p.size()); ++i) {
    const float v = p[static_cast<std::size_t>(i)];
    if (!std::isnan(v) && (best < 0 || v > p[static_cast<std::size_t>(best)])) best = i;
  }
  if (best <= 0 || best + 1 >= static_cast<int>(p.size())) return std::nullopt;
  const float a = p[static_cast<std::size_t>(best - 1)], b = p[static_cast<std::size_t>(best)],
              c = p[static_cast<std::size_t>(best + 1)];
  if (std::isnan(a) || std::isnan(c)) return std::nullopt;
  if (cap_depth > 0) {
    const std::optional<float> middle = cap_middle(p, best, cap_depth);
    if (middle) return middle;
  }
  const float curvature = a - 2 * b + c;  // ≤ 0 at a maximum; 0 on a plateau of three
  const float shift = curvature < 0 ? 0.5f * (a - c) / curvature : 0.0f;
  return static_cast<float>(best) + shift;
}

// Whether the profile's highest sample is its first or last finite one where that is a cliff's brink
// (holes inside are bridged: a single line has the sensor's dropouts, which the mean along the fold fills).
bool peaks_at_a_brink(const std::vector<float>& p, Cuts cuts) {
  const auto finite = [](float v) { return !std::isnan(v); };
  const auto first = std::find_if(p.begin(), p.end(), finite);
  if (first == p.end()) return true;
  const auto last = std::find_if(p.rbegin(), p.rend(), finite).base() - 1;
  auto top = first;
  for (auto it = first; it != p.end(); ++it) {
    if (finite(*it) && *it > *top) top = it;
  }
  return (cuts.before && top == first) || (cuts.after && top == last);
}

// The crest's offset along the line's normal (px), when the profile there has an interior maximum. The
// line through the point itself must not peak at a cliff's brink: beside an oblique layer's edge, the
// lines along the fold that start below the edge pull the mean down inside the brink as if over a top,
// while the line through the point rises to the brink and is cut there.
std::optional<float> crest_offset(ConstImageView<float> height, const Line& line, float sigma,
                                  const CrestRefineParams& params) {
  const int half = std::max(1, static_cast<int>(std::floor(params.half_window_sigmas * sigma / params.step_px)));
  const int along_half = static_cast<int>(std::floor(params.along_half_sigmas * sigma));
  const float smoothing = params.smoothing_px / params.step_px;
  std::vector<float> through = line_heights(height, line, 0.0f, half, params.step_px);
  // Twice the cliff: a single line, unaveraged, has the Kinect's overshoots at steep flanks.
  const Cuts cuts = cut_at_cliffs(through, static_cast<std::size_t>(half), 2 * params.cliff);
  if (peaks_at_a_brink(smoothed(through, smoothing), cuts)) return std::nullopt;
  const std::vector<float> profile = profile_across(height, line, half, along_half, params);
  const std::optional<float> top = profile_crest(smoothed(profile, smoothing), params.cap_depth);
  if (!top) return std::nullopt;
  return (*top - static_cast<float>(half)) * params.step_px;
}

// The crests along the fold: their offsets across it (px) at the positions t (px) along it, every
// ≈ 1 px within ±half_length of the refined position (x, y), where the profile has an interior maximum
// (the refined position itself is the crest at t = 0).
struct Track {
  std::vector<double> t, offset;
  int missing = 0;          // positions without an interior maximum
  bool both_sides = false;  // whether a crest was found on either side of t = 0
};

Track crest_track(ConstImageView<float> height, const RidgePoint& p, float x, float y, float half_length,
                  const CrestRefineParams& params) {
  Track track{{0.0}, {0.0}};
  const int k_max = std::max(1, static_cast<int>(std::lround(half_length)));
  bool before = false, after = false;
  for (int k = -k_max; k <= k_max; ++k) {
    if (k == 0) continue;
    const float t = half_length * static_cast<float>(k) / static_cast<float>(k_max);
    const Line l{x - t * p.normal_y, y + t * p.normal_x, p.normal_x, p.normal_y};  // the fold runs along (−ny, nx)
    const std::optional<float> o = crest_offset(height, l, p.sigma, params);
    if (!o) {
      ++track.missing;
      continue;
    }
    track.t.push_back(t);
    track.offset.push_back(*o);
    (k < 0 ? before : after) = true;
  }
  track.both_sides = before && after;
  return track;
}

// The least-squares line offset = a + slope·t through the track, and the largest distance of a crest from it.
struct TrackFit {
  double slope = 0, worst_px = 0;
};

TrackFit fit_straight(const Track& track) {
  const double n = static_cast<double>(track.t.size());
  double st = 0, so = 0, stt = 0, sto = 0;
  for (std::size_t i = 0; i < track.t.size(); ++i) {
    st += track.t[i];
    so += track.offset[i];
    stt += track.t[i] * track.t[i];
    sto += track.t[i] * track.offset[i];
  }
  TrackFit fit;
  fit.slope = (n * sto - st * so) / (n * stt - st * st);
  const double a = (so - fit.slope * st) / n;
  for (std::size_t i = 0; i < track.t.size(); ++i) {
    fit.worst_px = std::max(fit.worst_px, std::fabs(track.offset[i] - a - fit.slope * track.t[i]));
  }
  return fit;
}

// The fold's direction, fitted through the crest track; the normal keeps p's sign, and p's normal when a
// side has no crest. With straight_within_px set, false (the point is dropped) where the track is broken
// or bends: a jaw gripper closes along a straight crest over its whole width (seed 002 §III-B).
bool refine_direction(ConstImageView<float> height, const RidgePoint& p, float x, float y,
                      const CrestRefineParams& params, RidgePoint& q) {
  const float half_length = params.fold_half_length_px > 0 ? params.fold_half_length_px : std::max(2.0f, p.sigma);
  const Track track = crest_track(height, p, x, y, half_length, params);
  const bool judged = params.straight_within_px > 0;
  if (judged && track.missing > 0) return false;
  if (!track.both_sides) return true;
  const TrackFit fit = fit_straight(track);
  if (judged && fit.worst_px > params.straight_within_px) return false;
  // The fold runs along (−ny, nx) + slope·(nx, ny); the normal is that turned by −90°.
  const float fold_x = static_cast<float>(-p.normal_y + fit.slope * p.normal_x);
  const float fold_y = static_cast<float>(p.normal_x + fit.slope * p.normal_y);
  const float length = std::hypot(fold_x, fold_y);
  q.normal_x = fold_y / length;
  q.normal_y = -fold_x / length;
  return true;
}

// p moved onto its crest with its normal along the crest's direction; none where it is dropped.
std::optional<RidgePoint> refined_point(ConstImageView<float> height, const RidgePoint& p,
                                        const CrestRefineParams& params) {
  const Line line{static_cast<float>(p.x) + p.offset_x, static_cast<float>(p.y) + p.offset_y, p.normal_x, p.normal_y};
  const std::optional<float> across = crest_offset(height, line, p.sigma, params);
  if (!across) return std::nullopt;
  const float x = line.x + *across * line.nx, y = line.y + *across * line.ny;
  RidgePoint q = p;
  q.x = static_cast<int>(std::lround(x));
  q.y = static_cast<int>(std::lround(y));
  q.offset_x = x - static_cast<float>(q.x);
  q.offset_y = y - static_cast<float>(q.y);
  if (!refine_direction(height, p, x, y, params, q)) return std::nullopt;
  return q;
}

}  // namespace

std::vector<RidgePoint> refine_to_crest(ConstImageView<float> height, const std::vector<RidgePoint>& points,
                                        const CrestRefineParams& params, const ExecutionContext& ctx) {
  require(!height.empty() && height.planes == 1, ErrorCode::size_mismatch,
          "crest refinement needs a one-plane height map, not " + describe_size(height));
  require(params.half_window_sigmas > 0 && params.along_half_sigmas >= 0 && params.smoothing_px > 0 &&
              params.step_px > 0 && params.cliff >= 0 && params.cap_depth >= 0 && params.fold_half_length_px >= 0 &&
              params.straight_within_px >= 0,
          ErrorCode::invalid_argument,
          "crest refinement needs a positive window, smoothing and step, and a cliff height, cap depth, fold "
          "length and straightness of 0 or more");
  for (const RidgePoint& p : points) {
    require(p.sigma > 0, ErrorCode::invalid_argument,
            "ridge point (" + std::to_string(p.x) + ", " + std::to_string(p.y) + ") has no positive scale");
  }
  // Each point refines on its own, so the threads' share of them cannot change a bit of the result.
  std::vector<std::optional<RidgePoint>> each(points.size());
  const int count = static_cast<int>(points.size());
  const int threads = std::max(1, std::min(resolved_threads(ctx), count));
#pragma omp parallel for num_threads(threads) schedule(dynamic, 4) if (threads > 1)
  for (int i = 0; i < count; ++i)
    each[static_cast<std::size_t>(i)] = refined_point(height, points[static_cast<std::size_t>(i)], params);
  std::vector<RidgePoint> refined;
  for (const std::optional<RidgePoint>& q : each) {
    if (q) refined.push_back(*q);
  }
  return refined;
}

}  // namespace weft::ridge
