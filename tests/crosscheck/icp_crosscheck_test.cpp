// ICP correspondences in every backend: the same as the reference on a real fast-swept field at several
// thread counts, and properties of the function itself (icp.hpp): NaN vertices have no correspondence,
// vertices outside the grid use its boundary cells, and the returned distance never exceeds the distance to
// any of the eight corners' stored closest points (the tangent plane only brings the point nearer).
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <string>

#include "../usable_backend_test.hpp"
#include "weft/engine/registration/fast_sweeping.hpp"
#include "weft/harness/check/icp_cases.hpp"
#include "weft/kernels/icp.hpp"
#include "weft/kernels/registry.hpp"

namespace weft {
namespace {

struct Scene {
  TriangleMesh target = harness::bumpy_blob(30, 34, 13);
  DistanceField field = engine::fast_sweeping_field(target, grid_around(target, 37, 0.05f));
  std::vector<Eigen::Vector3f> source;
  RigidTransform motion;
  Scene() {
    harness::CaseRandom random(77);
    motion = harness::random_motion(random, 0.3, 0.04);
    for (const Eigen::Vector3f& v : harness::bumpy_blob(21, 23, 13).vertices) source.push_back(v);
    source.emplace_back(std::numeric_limits<float>::quiet_NaN(), 0.0f, 0.0f);
    source.emplace_back(5.0f, -5.0f, 5.0f);  // far outside the grid
  }
};

const Scene& scene() {
  static const Scene s;
  return s;
}

icp::Correspondences run(Backend backend, int threads) {
  ExecutionContext ctx;
  ctx.backend = backend;
  ctx.threads = threads;
  icp::Correspondences c;
  icp::correspond(scene().field, scene().source, scene().motion, c, ctx);
  return c;
}

using IcpBackends = UsableBackendTest<HotPath::icp>;

TEST_P(IcpBackends, SameAsReferenceAtEveryThreadCount) {
  const icp::Correspondences expected = run(Backend::reference, 1);
  for (int threads : {1, 2, 7}) {
    const icp::Correspondences c = run(GetParam(), threads);
    EXPECT_EQ(c.grid_point, expected.grid_point) << threads << " threads";
    for (std::size_t j = 0; j < c.closest.size(); ++j) {
      for (int k = 0; k < 3; ++k) {
        const float a = c.closest[j][k], e = expected.closest[j][k];
        ASSERT_TRUE((std::isnan(a) && std::isnan(e)) || a == e) << "vertex " << j << ", " << threads << " threads";
      }
      const float a = c.distance_m[j], e = expected.distance_m[j];
      ASSERT_TRUE((std::isnan(a) && std::isnan(e)) || a == e) << "vertex " << j;
    }
  }
}

TEST_P(IcpBackends, PropertiesOfTheFunction) {
  const icp::Correspondences c = run(GetParam(), 2);
  const DistanceField& f = scene().field;
  const GridSpec& g = f.grid;
  const std::size_t n = scene().source.size();
  EXPECT_EQ(c.grid_point[n - 2], -1);  // the NaN vertex
  EXPECT_TRUE(std::isnan(c.distance_m[n - 2]) && c.closest[n - 2].hasNaN());
  // The far vertex (5, −5, 5) m, moved by less than a rotation of 0.3 rad and 4 cm, lies beyond the grid's
  // high x, low y and high z faces (or near them): its corner is on the grid's boundary in at least one axis.
  const int far = c.grid_point[n - 1];
  const int x = far % g.nx, y = (far / g.nx) % g.ny, z = far / (g.nx * g.ny);
  EXPECT_TRUE(x == 0 || x == g.nx - 1 || y == 0 || y == g.ny - 1 || z == 0 || z == g.nz - 1);
  for (std::size_t j = 0; j + 2 < n; ++j) {
    const Eigen::Vector3f p = scene().motion.rotation * scene().source[j] + scene().motion.translation;
    ASSERT_GE(c.grid_point[j], 0);
    const float stored = (p - f.closest(static_cast<std::size_t>(c.grid_point[j]))).norm();
    EXPECT_LE(c.distance_m[j], stored * (1 + 1e-5f) + 1e-7f) << "vertex " << j;
    EXPECT_NEAR((p - c.closest[j]).norm(), c.distance_m[j], 1e-6f) << "vertex " << j;
  }
}

INSTANTIATE_TEST_SUITE_P(EveryBackend, IcpBackends, testing::Values(Backend::reference, Backend::simd, Backend::opencl),
                         backend_name);

}  // namespace
}  // namespace weft
