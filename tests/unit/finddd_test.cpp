// FINDDD unit tests: the orientation bins (§5.1), the soft vote (eq. 12) and the descriptor's properties
// (§5: L1 norm, sub-region layout, a plane's single bin, NaN handling, errors). Reference backend only;
// the fast backends are held to it by tests/crosscheck/finddd_crosscheck_test.cpp.
#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <limits>
#include <numbers>

#include "weft/core/error.hpp"
#include "weft/harness/check/finddd_cases.hpp"
#include "weft/kernels/finddd.hpp"

namespace weft {
namespace {

using finddd::OrientationBins;

double distance(const std::array<float, 3>& a, const std::array<float, 3>& b) {
  const double dx = a[0] - b[0], dy = a[1] - b[1], dz = a[2] - b[2];
  return std::sqrt(dx * dx + dy * dy + dz * dz);
}

double nearest_other(const OrientationBins& bins, int i) {
  double best = 1e9;
  for (int j = 0; j < bins.count(); ++j) {
    if (j != i) best = std::min(best, distance(bins.centres[i], bins.centres[j]));
  }
  return best;
}

ExecutionContext reference_ctx() {
  ExecutionContext ctx;
  ctx.backend = Backend::reference;
  return ctx;
}

TEST(FindddBins, CountsAreThePapersAndTheTessellations) {
  EXPECT_EQ(finddd::orientation_bins(13).count(), 13);
  EXPECT_EQ(finddd::orientation_bins(41).count(), 41);
  for (int k = 1; k <= 6; ++k) EXPECT_EQ(finddd::orientation_bins(2 * k * (k + 1) + 1).count(), 2 * k * (k + 1) + 1);
}

TEST(FindddBins, UnsupportedCountIsAnError) {
  for (int count : {0, 1, 12, 14, 40, 100, -13}) {
    try {
      (void)finddd::orientation_bins(count);
      ADD_FAILURE() << count << " bins accepted";
    } catch (const Error& e) {
      EXPECT_EQ(e.code(), ErrorCode::invalid_argument);
      EXPECT_NE(std::string(e.what()).find("13, 25, 41"), std::string::npos) << e.what();
    }
  }
}

TEST(FindddBins, CentresAreDistinctUnitVectorsFacingTheCamera) {
  for (int count : finddd::supported_bin_counts()) {
    const OrientationBins bins = finddd::orientation_bins(count);
    EXPECT_FLOAT_EQ(bins.centres[0][2], -1.0f) << "the pole comes first";
    for (int i = 0; i < count; ++i) {
      const auto& c = bins.centres[i];
      EXPECT_NEAR(std::sqrt(c[0] * c[0] + c[1] * c[1] + c[2] * c[2]), 1.0, 1e-6) << count << " bin " << i;
      EXPECT_LE(c[2], 1e-7f) << count << " bin " << i;
      EXPECT_GT(nearest_other(bins, i), 0.3 * bins.spacing) << count << " bin " << i;
    }
  }
}

// λ is the mean tessellation edge: every centre's nearest neighbour lies close to it (quasi-regular).
TEST(FindddBins, SpacingIsTheNeighbourDistance) {
  for (int count : {13, 41}) {
    const OrientationBins bins = finddd::orientation_bins(count);
    double smallest = 1e9, largest = 0;
    for (int i = 0; i < count; ++i) {
      smallest = std::min(smallest, nearest_other(bins, i));
      largest = std::max(largest, nearest_other(bins, i));
    }
    EXPECT_LE(smallest, bins.spacing) << count;
    EXPECT_GE(largest * 1.35, bins.spacing) << count;
    EXPECT_LT(largest / smallest, 1.5) << count << ": not quasi-regular";
  }
  // k = 2: the pole's four neighbours are 45° away, the rings' 60°: λ lies between the two chords.
  const float spacing = finddd::orientation_bins(13).spacing;
  EXPECT_GT(spacing, 2 * std::sin(std::numbers::pi / 8));
  EXPECT_LT(spacing, 1.0f);
}

TEST(FindddSoftVote, MatchesEquation12) {
  const OrientationBins bins = finddd::orientation_bins(41);
  harness::CaseRandom random(5);
  for (int trial = 0; trial < 500; ++trial) {
    const double z = -random.uniform(0.0, 1.0), phi = random.uniform(0, 2 * std::numbers::pi);
    const double r = std::sqrt(1 - z * z);
    const std::array<float, 3> n{static_cast<float>(r * std::cos(phi)), static_cast<float>(r * std::sin(phi)),
                                 static_cast<float>(z)};
    double sum = 0;
    for (int b = 0; b < bins.count(); ++b) {
      const float u = finddd::soft_vote(bins.centres[b], bins.spacing, n[0], n[1], n[2]);
      EXPECT_NEAR(u, std::max(1.0 - distance(bins.centres[b], n) / bins.spacing, 0.0), 1e-6);
      sum += u;
    }
    EXPECT_GT(sum, 0.2) << "a facing normal must vote (within λ of some centre)";
    EXPECT_LT(sum, 4.0);
  }
}

TEST(FindddSoftVote, ANormalAtACentreGivesItAFullVote) {
  const OrientationBins bins = finddd::orientation_bins(13);
  for (int b = 0; b < bins.count(); ++b) {
    const auto& c = bins.centres[b];
    EXPECT_NEAR(finddd::soft_vote(c, bins.spacing, c[0], c[1], c[2]), 1.0f, 1e-6f);
    std::array<std::uint8_t, 13> hard{};
    finddd::normal_votes(bins, false, c[0], c[1], c[2], hard.data());
    for (int i = 0; i < 13; ++i) EXPECT_EQ(hard[i], i == b ? 255 : 0) << "bin " << b;
  }
}

TEST(FindddSoftVote, NanAndAwayFacingNormalsCastNoVote) {
  const OrientationBins bins = finddd::orientation_bins(13);
  const float nan = std::numeric_limits<float>::quiet_NaN();
  std::array<std::uint8_t, 13> votes{};
  for (bool soft : {true, false}) {
    finddd::normal_votes(bins, soft, nan, 0.0f, -1.0f, votes.data());
    for (auto v : votes) EXPECT_EQ(v, 0);
    finddd::normal_votes(bins, soft, 0.0f, 0.0f, 1.0f, votes.data());
    for (auto v : votes) EXPECT_EQ(v, 0);
  }
}

TEST(FindddSoftVote, QuantizationRoundsToNearest) {
  EXPECT_EQ(finddd::quantize_vote(1.0f), 255);
  EXPECT_EQ(finddd::quantize_vote(0.5f), 128);
  EXPECT_EQ(finddd::quantize_vote(1.0f / 255), 1);
  EXPECT_EQ(finddd::quantize_vote(0.4f / 255), 0);
  EXPECT_EQ(finddd::quantize_vote(0.0f), 0);
  EXPECT_EQ(finddd::quantize_vote(-0.5f), 0);
  EXPECT_EQ(finddd::quantize_vote(std::numeric_limits<float>::quiet_NaN()), 0);
}

finddd::Params params(int bins, int side, bool soft) {
  finddd::Params p;
  p.orientation_bins = bins;
  p.support_side = side;
  p.soft_voting = soft;
  return p;
}

TEST(FindddDescriptor, ValidDescriptorsHaveUnitL1Norm) {
  const Image<float> normals = harness::wrinkled_normals(60, 50, 3.0, 13.0, 0.4);
  const auto d = finddd::compute_dense(normals.view(), params(13, 21, true), reference_ctx());
  int valid = 0;
  for (int y = 0; y < 50; ++y) {
    for (int x = 0; x < 60; ++x) {
      const bool fits = x >= 10 && y >= 10 && x + 11 <= 60 && y + 11 <= 50;
      ASSERT_EQ(d.valid.at(x, y), fits ? 1 : 0) << x << "," << y;
      if (!fits) {
        EXPECT_TRUE(std::isnan(d.descriptors.at(x, y, 0)));
        continue;
      }
      double l1 = 0;
      for (int p = 0; p < d.descriptors.planes(); ++p) l1 += d.descriptors.at(x, y, p);
      EXPECT_NEAR(l1, 1.0, 1e-5);
      ++valid;
    }
  }
  EXPECT_EQ(valid, 40 * 30);
}

// A plane whose normal is bin b's centre votes only into b (hard) or mostly into b (soft), in every cell;
// rotating the normal onto another centre moves the vote there.
TEST(FindddDescriptor, APlaneFillsOneBinAndRotationMovesIt) {
  const OrientationBins bins = finddd::orientation_bins(13);
  for (int b : {0, 3, 9}) {
    const auto& c = bins.centres[b];
    const Image<float> normals = harness::constant_normals(30, 30, c[0], c[1], c[2]);
    const auto hard = finddd::compute_dense(normals.view(), params(13, 21, false), reference_ctx());
    const auto soft = finddd::compute_dense(normals.view(), params(13, 21, true), reference_ctx());
    for (int cell = 0; cell < 16; ++cell) {
      int dominant = 0;
      for (int i = 0; i < 13; ++i) {
        if (soft.descriptors.at(15, 15, cell * 13 + i) > soft.descriptors.at(15, 15, cell * 13 + dominant))
          dominant = i;
        if (i != b) {
          EXPECT_EQ(hard.descriptors.at(15, 15, cell * 13 + i), 0.0f);
        }
      }
      EXPECT_GT(hard.descriptors.at(15, 15, cell * 13 + b), 0.0f);
      EXPECT_EQ(dominant, b) << "cell " << cell;
    }
  }
}

// Cells are row by row from the top-left: a frame whose left half faces one bin and right half another puts
// the first bin in columns cx = 0, 1 of the centred descriptor and the second in cx = 2, 3.
TEST(FindddDescriptor, CellLayoutIsRowByRow) {
  const OrientationBins bins = finddd::orientation_bins(13);
  Image<float> normals = harness::constant_normals(40, 40, bins.centres[1][0], bins.centres[1][1], bins.centres[1][2]);
  for (int y = 0; y < 40; ++y) {
    for (int x = 20; x < 40; ++x) {
      for (int p = 0; p < 3; ++p) normals.at(x, y, p) = bins.centres[5][p];
    }
  }
  const auto d = finddd::compute_dense(normals.view(), params(13, 20, false), reference_ctx());
  ASSERT_EQ(d.valid.at(20, 20), 1);
  for (int cy = 0; cy < 4; ++cy) {
    for (int cx = 0; cx < 4; ++cx) {
      const int cell = cy * 4 + cx;
      EXPECT_NEAR(d.descriptors.at(20, 20, cell * 13 + (cx < 2 ? 1 : 5)), 1.0 / 16, 1e-7) << "cell " << cell;
    }
  }
}

TEST(FindddDescriptor, NanCentreIsInvalidAndNanNeighboursDoNotVote) {
  Image<float> normals = harness::constant_normals(31, 31, 0, 0, -1);
  const float nan = std::numeric_limits<float>::quiet_NaN();
  for (int p = 0; p < 3; ++p) normals.at(15, 15, p) = nan;
  for (int p = 0; p < 3; ++p) normals.at(16, 15, p) = nan;
  const auto d = finddd::compute_dense(normals.view(), params(13, 21, true), reference_ctx());
  EXPECT_EQ(d.valid.at(15, 15), 0);
  EXPECT_TRUE(std::isnan(d.descriptors.at(15, 15, 0)));
  ASSERT_EQ(d.valid.at(14, 15), 1);
  double l1 = 0;
  for (int p = 0; p < d.descriptors.planes(); ++p) l1 += d.descriptors.at(14, 15, p);
  EXPECT_NEAR(l1, 1.0, 1e-5);
}

TEST(FindddDescriptor, BoxAndPointsEqualTheDenseImage) {
  harness::CaseRandom random(3);
  Image<float> normals = harness::sphere_normals(70, 55, 30, 25, 22);
  harness::punch_nan_holes(normals, random, 4, 6);
  const finddd::Params p = params(41, 21, true);
  const auto dense = finddd::compute_dense(normals.view(), p, reference_ctx());
  const finddd::PixelBox box{5, 9, 48, 40};
  const auto inside = finddd::compute_in_box(normals.view(), box, p, reference_ctx());
  for (int y = box.y0; y < box.y1; ++y) {
    for (int x = box.x0; x < box.x1; ++x) {
      ASSERT_EQ(inside.valid.at(x - box.x0, y - box.y0), dense.valid.at(x, y));
      for (int q = 0; q < p.descriptor_length(); q += 7) {
        const float a = inside.descriptors.at(x - box.x0, y - box.y0, q), e = dense.descriptors.at(x, y, q);
        EXPECT_TRUE(a == e || (std::isnan(a) && std::isnan(e)));
      }
    }
  }
  const std::vector<finddd::PixelPoint> points{{30, 25}, {0, 0}, {69, 54}, {12, 40}};
  const auto at = finddd::compute_at_points(normals.view(), points, p, reference_ctx());
  ASSERT_EQ(at.valid.size(), points.size());
  for (std::size_t k = 0; k < points.size(); ++k) {
    EXPECT_EQ(at.valid[k], dense.valid.at(points[k].x, points[k].y));
    for (int q = 0; q < p.descriptor_length(); ++q) {
      const float a = at.values[k * p.descriptor_length() + q], e = dense.descriptors.at(points[k].x, points[k].y, q);
      EXPECT_TRUE(a == e || (std::isnan(a) && std::isnan(e)));
    }
  }
}

// The compact output against the float one (weft/kernels/finddd.hpp, "Compact output"): the same mask, 0 at
// invalid pixels, |u/S − v| ≤ 0.5/S below saturation, v ≥ 254.5/S where u = 255, for several grids, bin
// counts, both votings and NaN holes.
TEST(FindddCompact, IsWithinItsBoundOfTheFloatDescriptor) {
  struct Setting {
    int bins, side, cells;
    bool soft;
  };
  harness::CaseRandom random(11);
  for (const Setting& setting : {Setting{13, 21, 4, true}, Setting{41, 43, 4, true}, Setting{13, 15, 1, false},
                                 Setting{13, 17, 3, true}, Setting{41, 21, 2, false}}) {
    Image<float> normals = harness::wrinkled_normals(71, 53, 3.0, 11.0, 0.3);
    harness::punch_nan_holes(normals, random, 5, 7);
    finddd::Params p = params(setting.bins, setting.side, setting.soft);
    p.cells_per_side = setting.cells;
    const auto exact = finddd::compute_dense(normals.view(), p, reference_ctx());
    const auto compact = finddd::compute_dense_compact(normals.view(), p, reference_ctx());
    ASSERT_TRUE(compact.valid == exact.valid);
    const double scale = finddd::compact_scale(setting.cells);
    double worst = 0;
    std::size_t nonzero = 0;
    for (int y = 0; y < normals.height(); ++y) {
      for (int x = 0; x < normals.width(); ++x) {
        for (int q = 0; q < p.descriptor_length(); ++q) {
          const int u = compact.descriptors.at(x, y, q);
          if (!exact.valid.at(x, y)) {
            ASSERT_EQ(u, 0);
            continue;
          }
          const double v = exact.descriptors.at(x, y, q);
          nonzero += u > 0;
          if (u == 255) {
            EXPECT_GE(v, 254.5 / scale - 1e-6);
          } else {
            worst = std::max(worst, std::abs(u / scale - v));
          }
        }
      }
    }
    EXPECT_LE(worst, 0.5 / scale + 1e-6) << "o " << setting.bins << " g " << setting.cells;
    EXPECT_GT(worst, 0.0);  // the bound is met by rounding, not by the values being exact
    EXPECT_GT(nonzero, 0u);
  }
}

// A descriptor whose whole mass sits in one cell (the rest of its square NaN) saturates at 255; a uniform
// plane stays below (one bin per cell at about 1/g² is u ≈ S/g², far from 255).
TEST(FindddCompact, SaturatesOnlyWhereOneCellHoldsTheMass) {
  const OrientationBins bins = finddd::orientation_bins(13);
  const auto& c = bins.centres[4];
  Image<float> normals = harness::constant_normals(43, 43, c[0], c[1], c[2]);
  const finddd::Params p = params(13, 43, false);
  const auto plane = finddd::compute_dense_compact(normals.view(), p, reference_ctx());
  ASSERT_EQ(plane.valid.at(21, 21), 1);
  for (int q = 0; q < p.descriptor_length(); ++q) EXPECT_LT(plane.descriptors.at(21, 21, q), 255);
  const float nan = std::numeric_limits<float>::quiet_NaN();
  for (int y = 0; y < 43; ++y) {
    for (int x = 0; x < 43; ++x) {
      const bool centre_cell = x >= 21 && x < 32 && y >= 21 && y < 32;  // cell (2, 2): edges 21 … 32
      for (int k = 0; !centre_cell && k < 3; ++k) normals.at(x, y, k) = nan;
    }
  }
  const auto lone = finddd::compute_dense_compact(normals.view(), p, reference_ctx());
  ASSERT_EQ(lone.valid.at(21, 21), 1);
  EXPECT_EQ(lone.descriptors.at(21, 21, (2 * 4 + 2) * 13 + 4), 255);
  EXPECT_EQ(lone.descriptors.at(21, 21, (2 * 4 + 2) * 13 + 5), 0);
}

ErrorCode error_of(const std::function<void()>& call) {
  try {
    call();
  } catch (const Error& e) {
    return e.code();
  }
  ADD_FAILURE() << "no weft::Error";
  return ErrorCode::device_failure;
}

TEST(FindddDescriptor, BadInputIsAClearError) {
  const Image<float> normals = harness::constant_normals(30, 30, 0, 0, -1);
  const Image<float> all_nan(30, 30, 3, std::numeric_limits<float>::quiet_NaN());
  const Image<float> two_planes(30, 30, 2);
  const auto ctx = reference_ctx();
  EXPECT_EQ(error_of([&] { (void)finddd::compute_dense(all_nan.view(), params(13, 21, true), ctx); }),
            ErrorCode::invalid_argument);
  EXPECT_EQ(error_of([&] { (void)finddd::compute_dense(normals.view(), params(13, 31, true), ctx); }),
            ErrorCode::invalid_argument);
  EXPECT_EQ(error_of([&] { (void)finddd::compute_dense(normals.view(), params(12, 21, true), ctx); }),
            ErrorCode::invalid_argument);
  EXPECT_EQ(error_of([&] { (void)finddd::compute_dense(two_planes.view(), params(13, 21, true), ctx); }),
            ErrorCode::size_mismatch);
  EXPECT_EQ(error_of([&] {
              (void)finddd::compute_in_box(normals.view(), {10, 10, 31, 20}, params(13, 21, true), ctx);
            }),
            ErrorCode::invalid_argument);
  EXPECT_EQ(error_of([&] {
              (void)finddd::compute_at_points(normals.view(), {{30, 2}}, params(13, 21, true), ctx);
            }),
            ErrorCode::invalid_argument);
  Image<std::uint8_t> wrong_compact(10, 10, 208), compact_valid(10, 10);
  EXPECT_EQ(error_of([&] {
              finddd::compute_in_box(normals.view(), {0, 0, 10, 10}, params(41, 21, true), wrong_compact.view(),
                                     compact_valid.view(), ctx);
            }),
            ErrorCode::size_mismatch);
  EXPECT_EQ(error_of([&] { (void)finddd::compute_dense_compact(all_nan.view(), params(13, 21, true), ctx); }),
            ErrorCode::invalid_argument);
  finddd::Params tiny_support = params(13, 3, true);
  EXPECT_EQ(error_of([&] { (void)finddd::compute_dense(normals.view(), tiny_support, ctx); }),
            ErrorCode::invalid_argument);
}

}  // namespace
}  // namespace weft
