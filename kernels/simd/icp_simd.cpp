// The simd correspondence schedule: pick this CPU's kernels, share the vertices among threads in fixed
// chunks (each vertex's result depends only on that vertex, so sharing cannot change a bit).
#include "icp_simd.hpp"

#include <algorithm>
#include <string>

#include "weft/core/error.hpp"

namespace weft::simd {
namespace {

IcpKernels kernels_for_this_cpu() {
  return kernels_for_target(sse4_2::icp_kernels, avx2::icp_kernels, avx512::icp_kernels);
}

// Vertices a thread takes at a time, and fewer than this per thread is not worth waking it for: one
// vertex costs about 30 ns (eight corners of three gathers each), a thread wake-up a few microseconds.
constexpr int vertices_per_task = 1024;

}  // namespace

void icp_correspond(const DistanceField& field, const std::vector<Eigen::Vector3f>& source,
                    const RigidTransform& transform, std::int32_t* grid_point, Eigen::Vector3f* closest,
                    float* distance_m, int threads) {
  const IcpKernels k = kernels_for_this_cpu();
  const GridSpec& g = field.grid;
  const IcpFieldView view{{g.origin.x(), g.origin.y(), g.origin.z()},
                          g.spacing_m,
                          g.inverse_spacing,
                          g.min_normal_squared(),
                          g.nx,
                          g.ny,
                          g.nz,
                          field.closest_x.data(),
                          field.closest_y.data(),
                          field.closest_z.data()};
  float r[9];
  for (int row = 0; row < 3; ++row) {
    for (int col = 0; col < 3; ++col) r[3 * row + col] = transform.rotation(row, col);
  }
  const float t[3] = {transform.translation.x(), transform.translation.y(), transform.translation.z()};
  // Eigen::Vector3f is three packed floats, so the vertex list is x, y, z interleaved.
  static_assert(sizeof(Eigen::Vector3f) == 3 * sizeof(float));
  const float* xyz = source.empty() ? nullptr : source.front().data();
  float* out = closest->data();
  const int n = static_cast<int>(source.size());
  const int tasks = (n + vertices_per_task - 1) / vertices_per_task;
  const int used = std::max(1, std::min(threads, tasks));
#pragma omp parallel for num_threads(used) if (used > 1) schedule(static)
  for (int task = 0; task < tasks; ++task) {
    const int first = task * vertices_per_task;
    k.correspond(view, xyz, r, t, first, std::min(vertices_per_task, n - first), grid_point, out, distance_m);
  }
}

}  // namespace weft::simd
