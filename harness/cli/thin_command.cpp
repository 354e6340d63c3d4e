// `weft thin IN.png OUT.png [--backend B] [--invert] [--threads N]`: Zhang-Suen skeleton of a binary PNG.
// Foreground is every non-zero pixel, or with --invert every zero pixel (dark strokes on white paper, as in
// scikit-image's bw_text.png). OUT is a grey PNG, 255 on the skeleton and 0 elsewhere.
#include <cstdio>
#include <memory>
#include <string>

#include "commands.hpp"
#include "trace_option.hpp"
#include "weft/io/image_io.hpp"
#include "weft/kernels/zhang_suen.hpp"

namespace weft::cli {
namespace {

struct ThinArgs {
  std::string input;
  std::string output;
  std::string backend = "best";
  bool invert = false;
  int threads = 0;
};

Image<std::uint8_t> foreground_of(const Image<std::uint8_t>& gray, bool invert) {
  Image<std::uint8_t> binary(gray.width(), gray.height());
  for (int y = 0; y < gray.height(); ++y)
    for (int x = 0; x < gray.width(); ++x) binary.at(x, y) = (gray.at(x, y) != 0) != invert ? 255 : 0;
  return binary;
}

int count_foreground(const Image<std::uint8_t>& image) {
  int n = 0;
  for (int y = 0; y < image.height(); ++y)
    for (int x = 0; x < image.width(); ++x) n += image.at(x, y) != 0;
  return n;
}

int run_thin(const ThinArgs& args) {
  const Image<std::uint8_t> binary = foreground_of(io::read_gray(args.input), args.invert);
  ExecutionContext ctx = ExecutionContext::from_environment();
  if (args.backend != "best" || !ctx.backend) ctx.backend = parse_backend(args.backend);
  if (args.threads > 0) ctx.threads = args.threads;
  Image<std::uint8_t> skeleton(binary.width(), binary.height());
  const int iterations = zhang_suen::thin(binary.view(), skeleton.view(), ctx);
  io::write_gray_png(args.output, skeleton.view());
  std::printf("%s: %dx%d, %d foreground px -> %d skeleton px in %d iterations\n", args.output.c_str(), binary.width(),
              binary.height(), count_foreground(binary), count_foreground(skeleton), iterations);
  return exit_ok;
}

}  // namespace

Command add_thin_command(CLI::App& weft) {
  auto args = std::make_shared<ThinArgs>();
  CLI::App* app = weft.add_subcommand("thin", "Zhang-Suen skeleton of a binary PNG (foreground = non-zero)");
  app->add_option("IN", args->input, "binary or grey PNG")->required()->check(CLI::ExistingFile);
  app->add_option("OUT", args->output, "skeleton PNG to write (0/255)")->required();
  app->add_option("--backend", args->backend, "reference|simd|opencl|best")->capture_default_str();
  app->add_flag("--invert", args->invert, "foreground = pixels equal to 0");
  app->add_option("--threads", args->threads, "threads for the simd backend (0: every core)")
      ->check(CLI::NonNegativeNumber);
  return with_trace_option({app, [args] { return run_thin(*args); }});
}

}  // namespace weft::cli
