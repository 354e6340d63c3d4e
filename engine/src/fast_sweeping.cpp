// Fast sweeping of closest points (Zhao 2005; Tsai 2002's closest-point form): seed, then sweep.
#include "weft/engine/fast_sweeping.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>
#include <thread>

#include "weft/core/closest_point_triangle.hpp"
#include "weft/core/error.hpp"

namespace weft::engine {
namespace {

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
    for (int z = z0; z <= z1; ++z) {
      for (int y = y0; y <= y1; ++y) {
        for (int x = x0; x <= x1; ++x) {
          const Eigen::Vector3f p = g.position(x, y, z);
          offer(s, g.index(x, y, z), p, closest_point_on_triangle(p, a, b, c));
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

// Gauss-Seidel sweep in one of the 8 orderings (step ±1 per axis): each grid point looks at its three
// upwind neighbours, which this sweep has already updated, and takes a closest point nearer than its own.
void sweep(SweepState& s, int step_x, int step_y, int step_z) {
  const GridSpec& g = s.field.grid;
  const auto axis = [](int step, int n, int& first, int& end) {
    first = step > 0 ? 0 : n - 1;
    end = step > 0 ? n : -1;
  };
  int x_first, x_end, y_first, y_end, z_first, z_end;
  axis(step_x, g.nx, x_first, x_end);
  axis(step_y, g.ny, y_first, y_end);
  axis(step_z, g.nz, z_first, z_end);
  const std::ptrdiff_t dx = step_x, dy = static_cast<std::ptrdiff_t>(step_y) * g.nx,
                       dz = static_cast<std::ptrdiff_t>(step_z) * g.nx * g.ny;
  DistanceField& f = s.field;
  for (int z = z_first; z != z_end; z += step_z) {
    for (int y = y_first; y != y_end; y += step_y) {
      for (int x = x_first; x != x_end; x += step_x) {
        const std::size_t i = g.index(x, y, z);
        const Eigen::Vector3f p = g.position(x, y, z);
        const bool has_x = x != x_first, has_y = y != y_first, has_z = z != z_first;
        for (const auto& [has, offset] : {std::pair{has_x, dx}, std::pair{has_y, dy}, std::pair{has_z, dz}}) {
          if (!has) continue;
          const std::size_t n = static_cast<std::size_t>(static_cast<std::ptrdiff_t>(i) - offset);
          if (std::isnan(f.closest_x[n])) continue;
          offer(s, i, p, f.closest(n));
        }
      }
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
  seed(s, target, options.seed_band_cells, options.threads > 0 ? options.threads : static_cast<int>(cores));
  for (int round = 0; round < options.sweep_rounds; ++round) {
    for (int sz : {1, -1}) {
      for (int sy : {1, -1}) {
        for (int sx : {1, -1}) sweep(s, sx, sy, sz);
      }
    }
  }
  for (std::size_t i = 0; i < s.squared.size(); ++i) s.field.distance_m[i] = std::sqrt(s.squared[i]);
  return s.field;
}

}  // namespace weft::engine
