// Fast sweeping of closest points (Zhao 2005; Tsai 2002's closest-point form): seed, then sweep.
#include "weft/engine/registration/fast_sweeping.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <array>
#include <atomic>
#include <cmath>
#include <cstdint>
#include <limits>
#include <string>
#include <thread>
#include <utility>

#include <omp.h>

#include "weft/core/closest_point_triangle.hpp"
#include "weft/core/error.hpp"

#ifdef __linux__
#include <sys/mman.h>
#endif

namespace weft::engine {
namespace {

// A plane of n copies of `value`. Its pages are asked to be huge ones before they are first touched: the
// planes are 4 × 4 bytes per grid point (32 MB at 128³), and faulting them in 4 KB pages cost about a
// quarter of the whole field's time (perf, threads:1).
void fill_plane(std::vector<float>& plane, std::size_t n, float value) {
  plane.reserve(n);
#ifdef __linux__
  constexpr std::uintptr_t page = 4096;
  const auto begin = (reinterpret_cast<std::uintptr_t>(plane.data()) + page - 1) & ~(page - 1);
  const auto end = reinterpret_cast<std::uintptr_t>(plane.data() + n) & ~(page - 1);
  if (end > begin) madvise(reinterpret_cast<void*>(begin), end - begin, MADV_HUGEPAGE);  // a hint; may fail
#endif
  plane.assign(n, value);
}

// The working state: closest points, and squared distances kept in distance_m until the last step takes
// their roots (one plane less to allocate and fault in); NaN / +inf where nothing has arrived yet.
struct SweepState {
  explicit SweepState(const GridSpec& grid) : squared(field.distance_m) {
    const std::size_t n = grid.point_count();
    const float nan = std::numeric_limits<float>::quiet_NaN();
    field.grid = grid;
    fill_plane(field.closest_x, n, nan);
    fill_plane(field.closest_y, n, nan);
    fill_plane(field.closest_z, n, nan);
    fill_plane(squared, n, std::numeric_limits<float>::infinity());
  }
  DistanceField field;
  std::vector<float>& squared;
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

// One of the 2³ orderings of a sweep: the step (±1) along each axis.
struct SweepOrder {
  int step_x, step_y, step_z;
};

// Grid row (y, z): its planes from x = 0 and its grid points' y and z.
struct Row {
  float* sq;
  float* cx;
  float* cy;
  float* cz;
  float py, pz;
};

Row row_at(SweepState& s, int y, int z) {
  const GridSpec& g = s.field.grid;
  const std::size_t i = g.index(0, y, z);
  return {s.squared.data() + i,
          s.field.closest_x.data() + i,
          s.field.closest_y.data() + i,
          s.field.closest_z.data() + i,
          g.origin.y() + g.spacing_m * static_cast<float>(y),
          g.origin.z() + g.spacing_m * static_cast<float>(z)};
}

// Every grid point of row r takes the closest point of its neighbour `offset` grid points upwind when it
// is nearer. The neighbours are independent of one another along the row, so the compiler vectorizes it.
void offer_row(const GridSpec& g, const Row& r, std::ptrdiff_t offset) {
  const float* ox = r.cx - offset;
  const float* oy = r.cy - offset;
  const float* oz = r.cz - offset;
  for (int x = 0; x < g.nx; ++x) {
    const float px = g.origin.x() + g.spacing_m * static_cast<float>(x);
    const float ex = px - ox[x], ey = r.py - oy[x], ez = r.pz - oz[x];
    const float d2 = ex * ex + ey * ey + ez * ez;  // NaN (nothing arrived there yet) never wins
    const bool nearer = d2 < r.sq[x];
    r.sq[x] = nearer ? d2 : r.sq[x];
    r.cx[x] = nearer ? ox[x] : r.cx[x];
    r.cy[x] = nearer ? oy[x] : r.cy[x];
    r.cz[x] = nearer ? oz[x] : r.cz[x];
  }
}

// Both upwind neighbours at once (y's, then z's, as two offer_row passes would), reading and writing the
// row once.
void offer_two_rows(const GridSpec& g, const Row& r, std::ptrdiff_t first, std::ptrdiff_t second) {
  for (int x = 0; x < g.nx; ++x) {
    const float px = g.origin.x() + g.spacing_m * static_cast<float>(x);
    float sq = r.sq[x], cx = r.cx[x], cy = r.cy[x], cz = r.cz[x];
    for (const std::ptrdiff_t offset : {first, second}) {
      const float ox = r.cx[x - offset], oy = r.cy[x - offset], oz = r.cz[x - offset];
      const float ex = px - ox, ey = r.py - oy, ez = r.pz - oz;
      const float d2 = ex * ex + ey * ey + ez * ez;
      const bool nearer = d2 < sq;
      sq = nearer ? d2 : sq;
      cx = nearer ? ox : cx;
      cy = nearer ? oy : cy;
      cz = nearer ? oz : cz;
    }
    r.sq[x] = sq, r.cx[x] = cx, r.cy[x] = cy, r.cz[x] = cz;
  }
}

// The neighbours of row (y, z) upwind in y and z, which this sweep has already updated.
void offer_upwind_rows(const GridSpec& g, const Row& r, int y, int z, const SweepOrder& o) {
  const bool has_y = o.step_y > 0 ? y > 0 : y < g.ny - 1;
  const bool has_z = o.step_z > 0 ? z > 0 : z < g.nz - 1;
  const std::ptrdiff_t offset_y = static_cast<std::ptrdiff_t>(o.step_y) * g.nx;
  const std::ptrdiff_t offset_z = static_cast<std::ptrdiff_t>(o.step_z) * g.nx * g.ny;
  if (has_y && has_z) {
    offer_two_rows(g, r, offset_y, offset_z);
  } else if (has_y) {
    offer_row(g, r, offset_y);
  } else if (has_z) {
    offer_row(g, r, offset_z);
  }
}

// The neighbour upwind in x, for `lanes` rows at once: along a row this is a chain (each grid point may
// pass on what it just took), bound by the latency of a distance and a compare, so independent rows'
// chains are interleaved to fill the pipeline. The closest point carried along stays in registers; a NaN
// carry (nothing arrived yet) never wins, so the grid point's own passes on.
template <int lanes>
void carry_along_x(const GridSpec& g, const std::array<Row, lanes>& rows, int step_x) {
  const int start = step_x > 0 ? 0 : g.nx - 1, end = step_x > 0 ? g.nx : -1;
  std::array<float, lanes> carry_x, carry_y, carry_z;
  for (int l = 0; l < lanes; ++l) {
    carry_x[l] = rows[l].cx[start], carry_y[l] = rows[l].cy[start], carry_z[l] = rows[l].cz[start];
  }
  for (int x = start + step_x; x != end; x += step_x) {
    const float px = g.origin.x() + g.spacing_m * static_cast<float>(x);
    for (int l = 0; l < lanes; ++l) {
      const Row& r = rows[l];
      const float ex = px - carry_x[l], ey = r.py - carry_y[l], ez = r.pz - carry_z[l];
      const float d2 = ex * ex + ey * ey + ez * ez;
      const bool nearer = d2 < r.sq[x];
      r.sq[x] = nearer ? d2 : r.sq[x];
      carry_x[l] = nearer ? carry_x[l] : r.cx[x];
      carry_y[l] = nearer ? carry_y[l] : r.cy[x];
      carry_z[l] = nearer ? carry_z[l] : r.cz[x];
      r.cx[x] = carry_x[l], r.cy[x] = carry_y[l], r.cz[x] = carry_z[l];
    }
  }
}

// Rows of `slices_per_group` consecutive slices (in sweep order) are swept together, slice g of the group
// lagging g rows behind its first, so that each row's upwind rows in y and z are done before it.
constexpr int slices_per_group = 4;
// Spins on a neighbour's progress before yielding the core (the cores may be shared).
constexpr int spins_before_yield = 64;

// What the workers share: the state, the order, and how far each group of slices has got. Progress
// counts steps of all sweeps so far (a sweep has ny + slices_per_group − 1 steps), so it never resets.
struct Schedule {
  SweepState& state;
  std::vector<std::atomic<int>> progress;
  int groups;
  int steps;
};

void wait_for(const std::atomic<int>& progress, int needed) {
  for (int spins = 0; progress.load(std::memory_order_acquire) < needed; ++spins) {
    if (spins >= spins_before_yield) std::this_thread::yield();
  }
}

// Sweep `number` (counting from 0 over all rounds) in order o, for group j. Rows that fall outside the
// grid (before a slice's first row, after its last, or past the last slice) point at the worker's
// scratch rows: NaN closest points, +inf distances, so they change nothing.
void sweep_group(Schedule& sc, const SweepOrder& o, int number, int j, std::array<Row, slices_per_group>& scratch) {
  const GridSpec& g = sc.state.field.grid;
  const int base = number * (sc.steps + 1);
  for (int k = 0; k < sc.steps; ++k) {
    if (j > 0 && k < g.ny) wait_for(sc.progress[j - 1], base + k + slices_per_group);
    std::array<Row, slices_per_group> rows = scratch;
    for (int l = 0; l < slices_per_group; ++l) {
      const int slice = j * slices_per_group + l, row = k - l;
      if (slice >= g.nz || row < 0 || row >= g.ny) continue;
      const int z = o.step_z > 0 ? slice : g.nz - 1 - slice;
      const int y = o.step_y > 0 ? row : g.ny - 1 - row;
      rows[l] = row_at(sc.state, y, z);
      offer_upwind_rows(g, rows[l], y, z, o);
    }
    carry_along_x<slices_per_group>(g, rows, o.step_x);
    sc.progress[j].store(base + k + 1, std::memory_order_release);
  }
}

// Per-worker rows outside the grid for sweep_group's idle lanes.
struct ScratchRows {
  explicit ScratchRows(int nx)
      : squared(static_cast<std::size_t>(nx) * slices_per_group, std::numeric_limits<float>::infinity()),
        closest(3 * squared.size(), std::numeric_limits<float>::quiet_NaN()) {
    for (int l = 0; l < slices_per_group; ++l) {
      float* c = closest.data() + static_cast<std::size_t>(3 * l) * nx;
      rows[l] = {squared.data() + static_cast<std::size_t>(l) * nx, c, c + nx, c + 2 * nx, 0, 0};
    }
  }
  std::vector<float> squared, closest;
  std::array<Row, slices_per_group> rows;
};

// One worker of `workers`: its share of the seeds (a z-range), then groups j ≡ worker (mod workers) of
// every sweep, then the distances of its z-range. Each row sees exactly what it would in the sequential
// order (its upwind rows finished, nothing downwind started), so the result does not depend on `workers`.
void work(Schedule& sc, const TriangleMesh& mesh, const FastSweepingOptions& options, int worker, int workers) {
  SweepState& s = sc.state;
  const GridSpec& g = s.field.grid;
  seed_slices(s, mesh, options.seed_band_cells, g.nz * worker / workers, g.nz * (worker + 1) / workers);
#pragma omp barrier
  ScratchRows scratch(g.nx);
  int number = 0;
  for (int round = 0; round < options.sweep_rounds; ++round) {
    for (int sz : {1, -1}) {
      for (int sy : {1, -1}) {
        for (int sx : {1, -1}) {
          for (int j = worker; j < sc.groups; j += workers) sweep_group(sc, {sx, sy, sz}, number, j, scratch.rows);
          ++number;
#pragma omp barrier
        }
      }
    }
  }
  const std::size_t slice = static_cast<std::size_t>(g.nx) * g.ny;
  const std::size_t first = slice * (g.nz * worker / workers), last = slice * (g.nz * (worker + 1) / workers);
  for (std::size_t i = first; i < last; ++i) s.squared[i] = std::sqrt(s.squared[i]);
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
  const int groups = (grid.nz + slices_per_group - 1) / slices_per_group;
  const int workers = std::clamp(options.threads > 0 ? options.threads : static_cast<int>(cores), 1, groups);
  Schedule schedule{s, std::vector<std::atomic<int>>(groups), groups, grid.ny + slices_per_group - 1};
  // The team's real size decides the shares: groups wait on one another, so every share must have a thread.
#pragma omp parallel num_threads(workers)
  work(schedule, target, options, omp_get_thread_num(), omp_get_num_threads());
  return std::move(s.field);
}

}  // namespace weft::engine
