// `weft thin` end to end: a real PNG in, a skeleton PNG out, equal to the library's own thinning in every
// backend; bad input exits with 2.
#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <string>

#include "../scratch_path.hpp"
#include "../usable_backend_test.hpp"
#include "cli_runner.hpp"
#include "weft/io/image_io.hpp"
#include "weft/kernels/registry.hpp"
#include "weft/kernels/zhang_suen.hpp"

namespace weft {
namespace {

const std::string bw_text = std::string(WEFT_TEST_DATA_DIR) + "/skimage/bw_text.png";

using weft::testing_cli::CliRun;

CliRun run(const std::string& arguments) { return weft::testing_cli::run_weft(arguments); }

std::string temp_png(const std::string& name) {
  return testing_scratch::scratch_path("weft_thin_test_", name + ".png");
}

using ThinCli = UsableBackendTest<HotPath::zhang_suen>;

TEST_P(ThinCli, InvertedBwTextGivesTheLibrarySkeleton) {
  const std::string out = temp_png(std::string(to_string(GetParam())));
  const CliRun r = run("thin " + bw_text + " " + out + " --invert --backend " + std::string(to_string(GetParam())));
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("-> 8008 skeleton px"), std::string::npos) << r.output;  // as the peer test pins

  const Image<std::uint8_t> text = io::read_gray(bw_text);
  Image<std::uint8_t> binary(text.width(), text.height());
  for (int y = 0; y < text.height(); ++y)
    for (int x = 0; x < text.width(); ++x) binary.at(x, y) = text.at(x, y) == 0 ? 1 : 0;
  ExecutionContext ctx;
  ctx.backend = Backend::reference;
  EXPECT_EQ(io::read_gray(out), zhang_suen::thin(binary.view(), ctx));
  std::filesystem::remove(out);
}

INSTANTIATE_TEST_SUITE_P(EveryBackend, ThinCli, testing::Values(Backend::reference, Backend::simd, Backend::opencl),
                         backend_name);

TEST(ThinCliErrors, BadInputExitsWithTwo) {
  EXPECT_EQ(run("thin /nonexistent.png " + temp_png("missing")).exit_code, 2);
  EXPECT_EQ(run("thin " + bw_text + " " + temp_png("bogus") + " --backend bogus").exit_code, 2);
  EXPECT_EQ(run("thin " + bw_text).exit_code, 2);
  // A file that is not an image is refused by the reader, not thinned.
  EXPECT_EQ(run("thin " + std::string(WEFT_TEST_DATA_DIR) + "/README.md " + temp_png("notpng")).exit_code, 2);
}

}  // namespace
}  // namespace weft
