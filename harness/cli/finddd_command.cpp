// `weft finddd FRAME [--png OUT.png [--shrink N]] [--k K] [--bins O] [--support S] [--seed S]`: dense FINDDD on a
// 16-bit depth frame and a look at it, as seed 000's Figure 7: the normal map beside a k-means clustering of the
// descriptors (one random-looking colour per cluster, black where there is no descriptor, cluster borders darkened).
#include <chrono>
#include <cmath>
#include <cstdio>
#include <memory>
#include <string>

#include "commands.hpp"
#include "weft/engine/recognition/descriptor_clusters.hpp"
#include "weft/harness/common/finddd_frame.hpp"
#include "weft/io/image_io.hpp"
#include "weft/kernels/finddd.hpp"

namespace weft::cli {
namespace {

struct FindddArgs {
  std::string frame;
  std::string png;
  std::string backend = "best";
  int threads = 0;
  int shrink = 1;
  finddd::Params params;
  engine::ClusterParams clusters;
};

// Normal n ↦ RGB (n + 1)/2 (the usual normal-map colouring); no normal: black.
void paint_normals(const Image<float>& normals, ImageView<std::uint8_t> rgb, int x0) {
  for (int y = 0; y < normals.height(); ++y) {
    for (int x = 0; x < normals.width(); ++x) {
      for (int c = 0; c < 3; ++c) {
        const float n = normals.at(x, y, c);
        rgb.at(x0 + x, y, c) = std::isfinite(n) ? static_cast<std::uint8_t>(std::lround(127.5f * (n + 1.0f))) : 0;
      }
    }
  }
}

// Cluster c's colour: hues spaced by the golden angle, so neighbouring labels never look alike.
void label_colour(int label, std::uint8_t* rgb) {
  const double hue = std::fmod(label * 0.618033988749895, 1.0) * 6.0;
  const double f = hue - std::floor(hue);
  const double rgb_of_sector[6][3] = {{1, f, 0}, {1 - f, 1, 0}, {0, 1, f}, {0, 1 - f, 1}, {f, 0, 1}, {1, 0, 1 - f}};
  for (int c = 0; c < 3; ++c) {
    rgb[c] = static_cast<std::uint8_t>(std::lround(40 + 215 * rgb_of_sector[static_cast<int>(hue) % 6][c]));
  }
}

void paint_clusters(const Image<std::int32_t>& labels, ImageView<std::uint8_t> rgb, int x0) {
  for (int y = 0; y < labels.height(); ++y) {
    for (int x = 0; x < labels.width(); ++x) {
      const std::int32_t label = labels.at(x, y);
      std::uint8_t colour[3] = {0, 0, 0};
      if (label >= 0) label_colour(label, colour);
      const bool border = (x + 1 < labels.width() && labels.at(x + 1, y) != label) ||
                          (y + 1 < labels.height() && labels.at(x, y + 1) != label);
      for (int c = 0; c < 3; ++c) rgb.at(x0 + x, y, c) = border && label >= 0 ? colour[c] / 3 : colour[c];
    }
  }
}

// Averages shrink×shrink blocks (a smaller preview, e.g. for docs/); a partial last block is dropped.
Image<std::uint8_t> shrunk(const Image<std::uint8_t>& rgb, int shrink) {
  if (shrink == 1) return rgb;
  Image<std::uint8_t> out(rgb.width() / shrink, rgb.height() / shrink, rgb.planes());
  for (int c = 0; c < rgb.planes(); ++c) {
    for (int y = 0; y < out.height(); ++y) {
      for (int x = 0; x < out.width(); ++x) {
        int sum = 0;
        for (int dy = 0; dy < shrink; ++dy)
          for (int dx = 0; dx < shrink; ++dx) sum += rgb.at(x * shrink + dx, y * shrink + dy, c);
        out.at(x, y, c) = static_cast<std::uint8_t>((sum + shrink * shrink / 2) / (shrink * shrink));
      }
    }
  }
  return out;
}

double ms_since(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
}

int run_finddd(const FindddArgs& args) {
  ExecutionContext ctx = ExecutionContext::from_environment();
  if (args.backend != "best" || !ctx.backend) ctx.backend = parse_backend(args.backend);
  if (args.threads > 0) ctx.threads = args.threads;
  std::string description;
  const engine::DepthFrame depth = harness::load_depth_frame(args.frame, 0, 0, &description);

  auto start = std::chrono::steady_clock::now();
  const harness::NormalFrame frame = harness::normal_frame(depth, ctx);
  const double normals_ms = ms_since(start);
  start = std::chrono::steady_clock::now();
  const finddd::DescriptorImage descriptors = finddd::compute_dense(frame.normals.view(), args.params, ctx);
  const double descriptors_ms = ms_since(start);
  start = std::chrono::steady_clock::now();
  const engine::DescriptorClusters clusters = engine::cluster_descriptors(descriptors, args.clusters);
  const double clusters_ms = ms_since(start);

  std::int64_t valid = 0;
  for (const std::int64_t n : clusters.sizes) valid += n;
  std::printf("%s: %dx%d, %d normals (%.1f ms), %lld descriptors of %d values (o = %d, s = %d; %.1f ms)\n",
              description.c_str(), depth.depth.width(), depth.depth.height(), frame.points_with_normal, normals_ms,
              static_cast<long long>(valid), args.params.descriptor_length(), args.params.orientation_bins,
              args.params.support_side, descriptors_ms);
  std::printf("k-means, k = %d, seed %llu (%.0f ms), pixels per cluster:", args.clusters.clusters,
              static_cast<unsigned long long>(args.clusters.seed), clusters_ms);
  for (const std::int64_t n : clusters.sizes) std::printf(" %lld", static_cast<long long>(n));
  std::printf("\n");
  if (!args.png.empty()) {
    Image<std::uint8_t> preview(2 * depth.depth.width(), depth.depth.height(), 3);
    paint_normals(frame.normals, preview.view(), 0);
    paint_clusters(clusters.labels, preview.view(), depth.depth.width());
    io::write_color_png(args.png, shrunk(preview, args.shrink).view());
    std::printf("%s: normal map | clusters\n", args.png.c_str());
  }
  return exit_ok;
}

}  // namespace

Command add_finddd_command(CLI::App& weft) {
  auto args = std::make_shared<FindddArgs>();
  CLI::App* app = weft.add_subcommand("finddd", "Dense FINDDD on a depth frame: normal map and k-means clusters");
  app->add_option("FRAME", args->frame, "16-bit depth PNG in millimetres (e.g. ../shared/data/clopema/cloD01158.png)")
      ->required()
      ->check(CLI::ExistingFile);
  app->add_option("--png", args->png, "write the normal map beside the clusters here");
  app->add_option("--shrink", args->shrink, "write the PNG this many times smaller")
      ->check(CLI::Range(1, 16))
      ->capture_default_str();
  app->add_option("--k", args->clusters.clusters, "clusters (the paper's Figure 7: 5, 10, 20, 25)")
      ->check(CLI::Range(2, engine::max_clusters))
      ->capture_default_str();
  app->add_option("--bins", args->params.orientation_bins, "orientation bins o (13 or 41, ...)")->capture_default_str();
  app->add_option("--support", args->params.support_side, "support square side s in pixels")->capture_default_str();
  app->add_option("--seed", args->clusters.seed, "k-means seed")->capture_default_str();
  app->add_option("--backend", args->backend, "reference|simd|opencl|best")->capture_default_str();
  app->add_option("--threads", args->threads, "threads for the simd backend (0: every core)")
      ->check(CLI::NonNegativeNumber);
  return {app, [args] { return run_finddd(*args); }};
}

}  // namespace weft::cli
