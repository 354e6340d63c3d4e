// Order-preserving DP matching of two IDSC-described contours over every cyclic shift (contour_matching.hpp).
#include "weft/engine/spreading/contour_matching.hpp"

#include <algorithm>
#include <limits>

#include "weft/core/error.hpp"

namespace weft::engine {
namespace {

enum Move : std::uint8_t { both = 0, garment_only = 1, template_only = 2 };

struct Grid {
  int rows, cols;
  std::vector<double> cost;  // rows × cols: χ² between garment point i and template point j
  double at(int i, int j) const { return cost[static_cast<std::size_t>(i) * cols + j]; }
};

Grid chi_square_grid(const IdscDescriptors& g, const IdscDescriptors& t) {
  Grid grid{g.points, t.points, std::vector<double>(static_cast<std::size_t>(g.points) * t.points)};
  for (int i = 0; i < g.points; ++i) {
    for (int j = 0; j < t.points; ++j)
      grid.cost[static_cast<std::size_t>(i) * t.points + j] = chi_square(g.at(i), t.at(j), g.bins);
  }
  return grid;
}

// The DP for one shift; `moves` (when given) records each cell's best predecessor for the backtrack.
double path_cost(const Grid& c, int shift, double warp, std::vector<std::uint8_t>* moves) {
  const int n = c.rows, m = c.cols;
  std::vector<double> previous(static_cast<std::size_t>(m)), current(static_cast<std::size_t>(m));
  if (moves != nullptr) moves->assign(static_cast<std::size_t>(n) * m, both);
  const auto cost = [&](int i, int j) { return c.at(i, (j + shift) % m); };
  for (int i = 0; i < n; ++i) {
    for (int j = 0; j < m; ++j) {
      double best = i == 0 && j == 0 ? 0.0 : std::numeric_limits<double>::infinity();
      std::uint8_t move = both;
      if (i > 0 && j > 0 && previous[static_cast<std::size_t>(j - 1)] < best)
        best = previous[static_cast<std::size_t>(j - 1)];
      if (i > 0 && previous[static_cast<std::size_t>(j)] + warp < best)
        best = previous[static_cast<std::size_t>(j)] + warp, move = garment_only;
      if (j > 0 && current[static_cast<std::size_t>(j - 1)] + warp < best)
        best = current[static_cast<std::size_t>(j - 1)] + warp, move = template_only;
      current[static_cast<std::size_t>(j)] = best + cost(i, j);
      if (moves != nullptr) (*moves)[static_cast<std::size_t>(i) * m + j] = move;
    }
    std::swap(previous, current);
  }
  return previous[static_cast<std::size_t>(m - 1)];
}

// Walks the recorded moves back from the last cell; each garment point gets the middle of its run.
std::vector<int> partners(const std::vector<std::uint8_t>& moves, int n, int m, int shift) {
  std::vector<int> first(static_cast<std::size_t>(n), m), last(static_cast<std::size_t>(n), -1);
  int i = n - 1, j = m - 1;
  while (true) {
    first[static_cast<std::size_t>(i)] = std::min(first[static_cast<std::size_t>(i)], j);
    last[static_cast<std::size_t>(i)] = std::max(last[static_cast<std::size_t>(i)], j);
    if (i == 0 && j == 0) break;
    const std::uint8_t move = moves[static_cast<std::size_t>(i) * m + j];
    if (move != template_only) --i;
    if (move != garment_only) --j;
  }
  std::vector<int> out(static_cast<std::size_t>(n));
  for (int k = 0; k < n; ++k)
    out[static_cast<std::size_t>(k)] =
        ((first[static_cast<std::size_t>(k)] + last[static_cast<std::size_t>(k)]) / 2 + shift) % m;
  return out;
}

}  // namespace

ContourMatch match_contours(const IdscDescriptors& garment, const IdscDescriptors& templ,
                            const ContourMatchParams& params) {
  require(garment.points >= 3 && templ.points >= 3 && garment.bins == templ.bins && garment.bins > 0,
          ErrorCode::invalid_argument,
          "contour matching: needs two IDSC descriptor sets of ≥ 3 points with the same bins");
  require(params.warp_cost >= 0, ErrorCode::invalid_argument, "contour matching: the warp cost must be ≥ 0");
  const Grid grid = chi_square_grid(garment, templ);
  ContourMatch match;
  match.cost = std::numeric_limits<double>::infinity();
  // Shifts in parallel, the cheapest (then the lowest shift) kept: the same match at any thread count.
  std::vector<double> costs(static_cast<std::size_t>(templ.points));
#pragma omp parallel for schedule(dynamic, 4)
  for (int shift = 0; shift < templ.points; ++shift)
    costs[static_cast<std::size_t>(shift)] = path_cost(grid, shift, params.warp_cost, nullptr);
  for (int shift = 0; shift < templ.points; ++shift) {
    if (costs[static_cast<std::size_t>(shift)] < match.cost)
      match.cost = costs[static_cast<std::size_t>(shift)], match.shift = shift;
  }
  std::vector<std::uint8_t> moves;
  path_cost(grid, match.shift, params.warp_cost, &moves);
  match.partner = partners(moves, garment.points, templ.points, match.shift);
  return match;
}

}  // namespace weft::engine
