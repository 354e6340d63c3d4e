// The IR range-scan refinement (seed 003 §IV-B, eq. 14) on synthetic sweeps with known edges and folds:
// where the response's minimum and zero crossing fall, invariance to offset and tilt, holes, and bad input.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <numeric>
#include <random>

#include "weft/core/error.hpp"
#include "weft/engine/regrasp/ir_scan_refinement.hpp"

namespace weft {
namespace {

constexpr double spacing_m = 0.001;  // 1 mm per sample: the 8 cm opening is ±40 samples = ±4σ

// Cloth at 0.10 m up to `edge_m` (sweep position), background at 0.40 m beyond; `cloth_first` false flips it.
engine::IrScan edge_scan(int samples, double edge_m, bool cloth_first = true) {
  engine::IrScan scan{std::vector<float>(samples), spacing_m};
  for (int i = 0; i < samples; ++i) {
    const bool cloth = (i * spacing_m < edge_m) == cloth_first;
    scan.range_m[i] = cloth ? 0.10f : 0.40f;
  }
  return scan;
}

TEST(IrScan, KernelIsEq14AndZeroMean) {
  const double sigma = 10;
  EXPECT_DOUBLE_EQ(engine::laplacian_of_gaussian(0, sigma), -1 / (sigma * sigma));
  EXPECT_NEAR(engine::laplacian_of_gaussian(sigma, sigma), 0, 1e-15);  // zero crossings at ±σ
  const std::vector<double> kernel = engine::laplacian_of_gaussian_kernel(sigma, 40);
  ASSERT_EQ(kernel.size(), 81u);
  EXPECT_NEAR(std::accumulate(kernel.begin(), kernel.end(), 0.0), 0, 1e-15);
  for (int k = 0; k < 40; ++k) EXPECT_DOUBLE_EQ(kernel[k], kernel[80 - k]);
  EXPECT_THROW(engine::laplacian_of_gaussian_kernel(0, 40), Error);
  EXPECT_THROW(engine::laplacian_of_gaussian_kernel(sigma, 0), Error);
}

// For a step in proximity the LoG response is −g' of the step: its minimum lies σ inside the cloth and its
// zero crossing on the edge.
TEST(IrScan, FindsKnownEdgesAndGraspsInsideTheCloth) {
  for (const double edge_m : {0.0805, 0.1213, 0.1500}) {
    for (const bool cloth_first : {true, false}) {
      const engine::IrRefinement r = engine::refine_grasp_on_scan(edge_scan(301, edge_m, cloth_first));
      const double inward = cloth_first ? -10 * spacing_m : 10 * spacing_m;
      // The sampled step lies between the last sample before edge_m and the next: within half a sample.
      EXPECT_NEAR(r.edge_m, edge_m, 0.51 * spacing_m) << edge_m << " " << cloth_first;
      EXPECT_NEAR(r.grasp_m, edge_m + inward, 1.5 * spacing_m) << edge_m << " " << cloth_first;
      EXPECT_EQ(r.response.size(), 301u);
    }
  }
}

TEST(IrScan, FindsTheCentreOfAFold) {
  // A fold standing 2 cm out towards the sensor, about a gripper's width across, centred at 0.137 m.
  engine::IrScan scan{std::vector<float>(281), spacing_m};
  for (int i = 0; i < 281; ++i) {
    const double x = i * spacing_m - 0.137;
    scan.range_m[i] = static_cast<float>(0.2 - 0.02 * std::exp(-x * x / (2 * 0.014 * 0.014)));
  }
  const engine::IrRefinement r = engine::refine_grasp_on_scan(scan);
  EXPECT_NEAR(r.grasp_m, 0.137, 1.0 * spacing_m);
}

TEST(IrScan, OffsetTiltNoiseAndHolesDoNotMoveTheGrasp) {
  const double edge_m = 0.1507;
  const engine::IrRefinement clean = engine::refine_grasp_on_scan(edge_scan(301, edge_m));
  engine::IrScan scan = edge_scan(301, edge_m);
  std::mt19937 rng(20261213);
  std::normal_distribution<float> noise(0.0f, 0.001f);
  for (int i = 0; i < 301; ++i) scan.range_m[i] += 0.05f + 0.2f * static_cast<float>(i * spacing_m) + noise(rng);
  for (int i = 40; i < 46; ++i) scan.range_m[i] = std::numeric_limits<float>::quiet_NaN();  // dropouts
  scan.range_m[200] = std::numeric_limits<float>::infinity();
  scan.range_m[0] = std::numeric_limits<float>::quiet_NaN();  // and at the ends
  scan.range_m[300] = std::numeric_limits<float>::quiet_NaN();
  const engine::IrRefinement r = engine::refine_grasp_on_scan(scan);
  EXPECT_NEAR(r.grasp_m, clean.grasp_m, 2 * spacing_m);
  EXPECT_NEAR(r.edge_m, clean.edge_m, 2 * spacing_m);
  // Same input, same bits.
  EXPECT_EQ(engine::refine_grasp_on_scan(scan).response, r.response);
}

TEST(IrScan, AFlatScanHasNoEdge) {
  engine::IrScan flat{std::vector<float>(120, 0.3f), spacing_m};
  const engine::IrRefinement r = engine::refine_grasp_on_scan(flat);
  EXPECT_TRUE(std::isnan(r.edge_m));
  for (double v : r.response) EXPECT_NEAR(v, 0, 1e-12);
}

TEST(IrScan, BadInputIsAnError) {
  const engine::IrScan good = edge_scan(101, 0.05);
  EXPECT_THROW(engine::refine_grasp_on_scan({{}, spacing_m}), Error);
  EXPECT_THROW(
      engine::refine_grasp_on_scan({std::vector<float>(50, std::numeric_limits<float>::quiet_NaN()), spacing_m}),
      Error);
  EXPECT_THROW(engine::refine_grasp_on_scan({good.range_m, 0.0}), Error);
  EXPECT_THROW(engine::refine_grasp_on_scan({good.range_m, std::numeric_limits<double>::quiet_NaN()}), Error);
  EXPECT_THROW(engine::refine_grasp_on_scan(good, {0.0, 0.08}), Error);
  EXPECT_THROW(engine::refine_grasp_on_scan(good, {10.0, 0.0015}), Error);  // narrower than two samples
}

}  // namespace
}  // namespace weft
