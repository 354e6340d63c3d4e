// FINDDD orientation bins: the subdivided-octahedron half sphere and the eq. (12) vote (see the header).
#include "weft/core/orientation_bins.hpp"

#include <cmath>
#include <cstdlib>
#include <string>

#include "weft/core/error.hpp"

namespace weft::finddd {
namespace {

constexpr int max_frequency = 6;

struct LatticePoint {
  int a, b, c;  // |a| + |b| + |c| = k, c ≤ 0
};

// Ring j of the lattice: the 4j points with |a| + |b| = j, walked once around the pole.
void append_ring(int k, int j, std::vector<LatticePoint>& points) {
  if (j == 0) {
    points.push_back({0, 0, -k});
    return;
  }
  const int c = -(k - j);
  for (int i = 0; i < j; ++i) points.push_back({j - i, i, c});
  for (int i = 0; i < j; ++i) points.push_back({-i, j - i, c});
  for (int i = 0; i < j; ++i) points.push_back({-(j - i), -i, c});
  for (int i = 0; i < j; ++i) points.push_back({i, -(j - i), c});
}

std::array<double, 3> on_sphere(const LatticePoint& p) {
  const double norm = std::sqrt(double(p.a) * p.a + double(p.b) * p.b + double(p.c) * p.c);
  return {p.a / norm, p.b / norm, p.c / norm};
}

// Tessellation edges: one unit step on a common face (no coordinate changes sign between the two points).
bool are_neighbours(const LatticePoint& p, const LatticePoint& q) {
  const int l1 = std::abs(p.a - q.a) + std::abs(p.b - q.b) + std::abs(p.c - q.c);
  return l1 == 2 && p.a * q.a >= 0 && p.b * q.b >= 0 && p.c * q.c >= 0;
}

double mean_edge_chord(const std::vector<LatticePoint>& points) {
  double total = 0;
  int edges = 0;
  for (std::size_t i = 0; i < points.size(); ++i) {
    for (std::size_t j = i + 1; j < points.size(); ++j) {
      if (!are_neighbours(points[i], points[j])) continue;
      const auto u = on_sphere(points[i]);
      const auto v = on_sphere(points[j]);
      total += std::sqrt((u[0] - v[0]) * (u[0] - v[0]) + (u[1] - v[1]) * (u[1] - v[1]) + (u[2] - v[2]) * (u[2] - v[2]));
      ++edges;
    }
  }
  return total / edges;
}

int frequency_for(int count) {
  for (int k = 1; k <= max_frequency; ++k) {
    if (2 * k * (k + 1) + 1 == count) return k;
  }
  std::string supported;
  for (int c : supported_bin_counts()) supported += (supported.empty() ? "" : ", ") + std::to_string(c);
  throw Error(ErrorCode::invalid_argument, "FINDDD has no tessellation with " + std::to_string(count) +
                                               " orientation bins; supported counts: " + supported);
}

}  // namespace

std::vector<int> supported_bin_counts() {
  std::vector<int> counts;
  for (int k = 1; k <= max_frequency; ++k) counts.push_back(2 * k * (k + 1) + 1);
  return counts;
}

OrientationBins orientation_bins(int count) {
  const int k = frequency_for(count);
  std::vector<LatticePoint> points;
  for (int j = 0; j <= k; ++j) append_ring(k, j, points);
  OrientationBins bins;
  for (const LatticePoint& p : points) {
    const auto u = on_sphere(p);
    bins.centres.push_back({static_cast<float>(u[0]), static_cast<float>(u[1]), static_cast<float>(u[2])});
  }
  bins.spacing = static_cast<float>(mean_edge_chord(points));
  return bins;
}

float soft_vote(const std::array<float, 3>& centre, float spacing, float nx, float ny, float nz) {
  const float dx = centre[0] - nx;
  const float dy = centre[1] - ny;
  const float dz = centre[2] - nz;
  const float dx2 = dx * dx;
  const float dy2 = dy * dy;
  const float dz2 = dz * dz;
  const float d2 = (dx2 + dy2) + dz2;
  const float u = 1.0f - std::sqrt(d2) / spacing;
  return u > 0.0f ? u : 0.0f;
}

std::uint8_t quantize_vote(float u) {
  if (!(u > 0.0f)) return 0;
  const float scaled = u * static_cast<float>(vote_scale);
  return static_cast<std::uint8_t>(static_cast<int>(scaled + 0.5f));
}

void normal_votes(const OrientationBins& bins, bool soft_voting, float nx, float ny, float nz, std::uint8_t* votes) {
  const int o = bins.count();
  if (soft_voting) {
    for (int b = 0; b < o; ++b) votes[b] = quantize_vote(soft_vote(bins.centres[b], bins.spacing, nx, ny, nz));
    return;
  }
  int nearest = 0;
  float nearest_u = soft_vote(bins.centres[0], bins.spacing, nx, ny, nz);
  for (int b = 1; b < o; ++b) {
    const float u = soft_vote(bins.centres[b], bins.spacing, nx, ny, nz);
    if (u > nearest_u) {
      nearest = b;
      nearest_u = u;
    }
  }
  for (int b = 0; b < o; ++b) votes[b] = (b == nearest && nearest_u > 0.0f) ? vote_scale : 0;
}

}  // namespace weft::finddd
