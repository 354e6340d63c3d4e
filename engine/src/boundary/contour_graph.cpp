// Contour graph construction (seed 004, §IV-A.3): find the nodes, then follow every line leaving a node
// until it reaches a node. Each edge is found twice, once from each end; the trace whose (node, first
// pixel) pair is the smaller of its two ends keeps it.
#include "weft/engine/boundary/contour_graph.hpp"

#include <array>
#include <optional>
#include <utility>

#include "weft/core/error.hpp"

namespace weft::contour {
namespace {

constexpr std::array<int, 8> dx{0, 1, 1, 1, 0, -1, -1, -1};
constexpr std::array<int, 8> dy{-1, -1, 0, 1, 1, 1, 0, -1};

class SkeletonPixels {
 public:
  explicit SkeletonPixels(ConstImageView<std::uint8_t> skeleton)
      : view_(skeleton), node_of_(skeleton.pixel_count(), -1) {}

  bool on(int x, int y) const { return x >= 0 && y >= 0 && x < view_.width && y < view_.height && view_.at(x, y) != 0; }
  int neighbour_count(int x, int y) const {
    int n = 0;
    for (int k = 0; k < 8; ++k) n += on(x + dx[k], y + dy[k]) ? 1 : 0;
    return n;
  }
  long index(Pixel p) const { return static_cast<long>(p.y) * view_.width + p.x; }
  int& node_of(Pixel p) { return node_of_[static_cast<std::size_t>(index(p))]; }
  int width() const { return view_.width; }
  int height() const { return view_.height; }

 private:
  ConstImageView<std::uint8_t> view_;
  std::vector<int> node_of_;
};

struct Trace {
  int to;
  Pixel last;  // the pixel the trace entered node `to` from (the start node's pixel for a direct edge)
  std::vector<Pixel> path;
};

// Follows the line from node pixel `start` through its neighbour `first`; nullopt at a free end. A pixel that
// is not a node has at most two neighbours, one of them the pixel it was entered from, so the way is unique.
std::optional<Trace> follow(SkeletonPixels& s, Pixel start, Pixel first) {
  Trace t{-1, start, {}};
  Pixel previous = start, current = first;
  const long limit = static_cast<long>(s.width()) * s.height();
  while (s.node_of(current) < 0 && static_cast<long>(t.path.size()) < limit) {
    t.path.push_back(current);
    std::optional<Pixel> next;
    for (int k = 0; k < 8 && !next; ++k) {
      const Pixel q{current.x + dx[k], current.y + dy[k]};
      if (s.on(q.x, q.y) && !(q == previous)) next = q;
    }
    if (!next) return std::nullopt;  // a free end
    previous = current;
    current = *next;
  }
  t.to = s.node_of(current);
  t.last = previous;
  return t;
}

}  // namespace

ContourGraph build_contour_graph(ConstImageView<std::uint8_t> skeleton) {
  require(!skeleton.empty() && skeleton.planes == 1, ErrorCode::invalid_argument,
          "contour graph of a " + describe_size(skeleton) + " image (needs one non-empty plane)");
  SkeletonPixels s(skeleton);
  ContourGraph graph;
  for (int y = 0; y < skeleton.height; ++y) {
    for (int x = 0; x < skeleton.width; ++x) {
      if (!s.on(x, y) || s.neighbour_count(x, y) < 3) continue;
      s.node_of({x, y}) = static_cast<int>(graph.nodes.size());
      graph.nodes.push_back({x, y});
    }
  }
  for (int from = 0; from < static_cast<int>(graph.nodes.size()); ++from) {
    const Pixel start = graph.nodes[from];
    for (int k = 0; k < 8; ++k) {
      const Pixel first{start.x + dx[k], start.y + dy[k]};
      if (!s.on(first.x, first.y)) continue;
      std::optional<Trace> t = follow(s, start, first);
      if (!t) continue;
      // The same edge traced from its other end starts at (t->to, t->last) and ends at (from, first).
      const std::pair<int, long> this_end{from, s.index(first)}, other_end{t->to, s.index(t->last)};
      if (!(this_end < other_end)) continue;
      graph.edges.push_back({from, t->to, std::move(t->path)});
    }
  }
  return graph;
}

}  // namespace weft::contour
