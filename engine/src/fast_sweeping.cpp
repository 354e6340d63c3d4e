// Fast sweeping of closest points (Zhao 2005; Tsai 2002's closest-point form): seed, then sweep.
#include "weft/engine/fast_sweeping.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <limits>
#include <string>
#include <thread>
#include <utility>

#include "weft/core/closest_point_triangle.hpp"
#include "weft/core/error.hpp"

namespace weft::engine {
namespace {

// Rows of a sweep's wavefront below which a second thread costs more (a fork and a barrier) than it saves.
constexpr int min_rows_per_thread = 16;

// The working state: closest points and squared distances, NaN / +inf where nothing has arrived yet.
struct SweepState {
  explicit SweepState(const GridSpec& grid)
      : field(grid), squared(grid.point_count(), std::numeric_limits<float>::infinity()) {
    const float nan = std::numeric_limits<float>::quiet_NaN();
    std::fill(field.closest_x.begin(), field.closest_x.end(), nan);
    std::fill(field.closest_y.begin(), field.closest_y.end(), nan);
    std::fill(field.closest_z.begin(), field.closest_z.end(), nan);
  }
  DistanceField field;
  std::vector<float> squared;
};

void offer(SweepState& s, std::size_t i, const Eigen::Vector3f& grid_point, const Eigen::Vector3f& q) {
  const float d2 = (grid_point - q).squaredNorm();
  if (!(d2 < s.squared[i])) return;
  s.squared[i] = d2;
  s.field.closest_x[i] = q.x();
  s.field.closest_y[i] = q.y();
  s.field.closest_z[i] = q.z();
}

// Grid indices [low, high] along an axis covering [from, to] grown by `band` cells, clipped to the grid.
void index_range(float from, float to, float origin, float inverse_spacing, int band, int n, int& low, int& high) {
  low = std::max(0, static_cast<int>(std::floor((from - origin) * inverse_spacing)) - band);
  high = std::min(n - 1, static_cast<int>(std::ceil((to - origin) * inverse_spacing)) + band);
}

// Exact closest points on every triangle whose grown bounding box holds the grid point, for the z-slices
// [z_begin, z_end). Triangles are visited in index order and a strict < keeps the first of equals, so
// splitting the slices among threads cannot change a bit.
void seed_slices(SweepState& s, const TriangleMesh& mesh, int band, int z_begin, int z_end) {
  const GridSpec& g = s.field.grid;
  for (const Eigen::Vector3i& t : mesh.triangles) {
    const Eigen::Vector3f& a = mesh.vertices[t[0]];
    const Eigen::Vector3f& b = mesh.vertices[t[1]];
    const Eigen::Vector3f& c = mesh.vertices[t[2]];
    const Eigen::Vector3f low = a.cwiseMin(b).cwiseMin(c), high = a.cwiseMax(b).cwiseMax(c);
    int x0, x1, y0, y1, z0, z1;
    index_range(low.z(), high.z(), g.origin.z(), g.inverse_spacing, band, g.nz, z0, z1);
    z0 = std::max(z0, z_begin);
    z1 = std::min(z1, z_end - 1);
    if (z0 > z1) continue;
    index_range(low.x(), high.x(), g.origin.x(), g.inverse_spacing, band, g.nx, x0, x1);
    index_range(low.y(), high.y(), g.origin.y(), g.inverse_spacing, band, g.ny, y0, y1);
    // The distance to the triangle's plane bounds the distance to the triangle from below: a grid point
    // already nearer to another triangle than to this plane need not compute its closest point.
    const Eigen::Vector3f normal = (b - a).cross(c - a).normalized();
    const bool flat = normal.allFinite();
    for (int z = z0; z <= z1; ++z) {
      for (int y = y0; y <= y1; ++y) {
        for (int x = x0; x <= x1; ++x) {
          const Eigen::Vector3f p = g.position(x, y, z);
          const std::size_t i = g.index(x, y, z);
          if (flat) {
            const float plane = normal.dot(p - a);
            if (plane * plane > s.squared[i]) continue;
          }
          offer(s, i, p, closest_point_on_triangle(p, a, b, c));
        }
      }
    }
  }
}

void seed(SweepState& s, const TriangleMesh& mesh, int band, int threads) {
  const int nz = s.field.grid.nz;
  const int used = std::clamp(threads, 1, nz);
  std::vector<std::thread> workers;
  for (int w = 1; w < used; ++w) {
    workers.emplace_back(seed_slices, std::ref(s), std::cref(mesh), band, nz * w / used, nz * (w + 1) / used);
  }
  seed_slices(s, mesh, band, 0, nz / used);
  for (std::thread& worker : workers) worker.join();
}

// One row (y, z) of a Gauss-Seidel sweep in one of the 8 orderings (step ±1 per axis): each grid point
// looks at its three upwind neighbours, which this sweep has already updated, and takes a closest point
// nearer than its own. The neighbours in the rows upwind in y and z are offered first (independent of one
// another along the row, so the compiler vectorizes them), then the one upwind in x, which is sequential.
void sweep_row(SweepState& s, int y, int z, int step_x, int step_y, int step_z) {
  const GridSpec& g = s.field.grid;
  DistanceField& f = s.field;
  const std::size_t row = g.index(0, y, z);
  const float py = g.origin.y() + g.spacing_m * static_cast<float>(y);
  const float pz = g.origin.z() + g.spacing_m * static_cast<float>(z);
  float* const sq = s.squared.data() + row;
  float* const cx = f.closest_x.data() + row;
  float* const cy = f.closest_y.data() + row;
  float* const cz = f.closest_z.data() + row;
  const auto offer_row = [&](std::ptrdiff_t offset) {
    const float* ox = cx - offset;
    const float* oy = cy - offset;
    const float* oz = cz - offset;
    for (int x = 0; x < g.nx; ++x) {
      const float px = g.origin.x() + g.spacing_m * static_cast<float>(x);
      const float ex = px - ox[x], ey = py - oy[x], ez = pz - oz[x];
      const float d2 = ex * ex + ey * ey + ez * ez;  // NaN (nothing arrived there yet) never wins
      const bool nearer = d2 < sq[x];
      sq[x] = nearer ? d2 : sq[x];
      cx[x] = nearer ? ox[x] : cx[x];
      cy[x] = nearer ? oy[x] : cy[x];
      cz[x] = nearer ? oz[x] : cz[x];
    }
  };
  const bool has_y = step_y > 0 ? y > 0 : y < g.ny - 1;
  const bool has_z = step_z > 0 ? z > 0 : z < g.nz - 1;
  if (has_y) offer_row(static_cast<std::ptrdiff_t>(step_y) * g.nx);
  if (has_z) offer_row(static_cast<std::ptrdiff_t>(step_z) * g.nx * g.ny);
  const int first = step_x > 0 ? 1 : g.nx - 2, end = step_x > 0 ? g.nx : -1;
  for (int x = first; x != end; x += step_x) {
    const int from = x - step_x;
    if (std::isnan(cx[from])) continue;
    const float px = g.origin.x() + g.spacing_m * static_cast<float>(x);
    const float ex = px - cx[from], ey = py - cy[from], ez = pz - cz[from];
    const float d2 = ex * ex + ey * ey + ez * ez;
    if (!(d2 < sq[x])) continue;
    sq[x] = d2;
    cx[x] = cx[from], cy[x] = cy[from], cz[x] = cz[from];
  }
}

// A sweep as wavefronts: row (y, z) needs only rows (y − step_y, z) and (y, z − step_z), so the rows of
// one anti-diagonal (a fixed count of steps from the first row) are independent and shared among
// threads, and every row sees exactly what it would in the sequential order.
void sweep(SweepState& s, int step_x, int step_y, int step_z, int threads) {
  const GridSpec& g = s.field.grid;
  for (int wave = 0; wave < g.ny + g.nz - 1; ++wave) {
    const int z_low = std::max(0, wave - (g.ny - 1)), z_high = std::min(g.nz - 1, wave);
    const int rows = z_high - z_low + 1;
    const int used = std::clamp(rows / min_rows_per_thread, 1, threads);
#pragma omp parallel for num_threads(used) if (used > 1) schedule(static)
    for (int k = 0; k < rows; ++k) {
      const int steps_z = z_low + k, steps_y = wave - steps_z;
      const int z = step_z > 0 ? steps_z : g.nz - 1 - steps_z;
      const int y = step_y > 0 ? steps_y : g.ny - 1 - steps_y;
      sweep_row(s, y, z, step_x, step_y, step_z);
    }
  }
}

}  // namespace

DistanceField fast_sweeping_field(const TriangleMesh& target, const GridSpec& grid,
                                  const FastSweepingOptions& options) {
  validate(target, "distance-field target");
  require(!target.triangles.empty(), ErrorCode::invalid_argument, "a distance field of a mesh without triangles");
  require(options.seed_band_cells >= 0 && options.sweep_rounds >= 1, ErrorCode::invalid_argument,
          "fast sweeping needs seed_band_cells >= 0 and sweep_rounds >= 1");
  SweepState s(grid);
  validate(s.field, "fast-sweeping grid");
  const unsigned cores = std::max(1u, std::thread::hardware_concurrency());
  const int threads = options.threads > 0 ? options.threads : static_cast<int>(cores);
  seed(s, target, options.seed_band_cells, threads);
  for (int round = 0; round < options.sweep_rounds; ++round) {
    for (int sz : {1, -1}) {
      for (int sy : {1, -1}) {
        for (int sx : {1, -1}) sweep(s, sx, sy, sz, threads);
      }
    }
  }
  for (std::size_t i = 0; i < s.squared.size(); ++i) s.field.distance_m[i] = std::sqrt(s.squared[i]);
  return std::move(s.field);
}

}  // namespace weft::engine
