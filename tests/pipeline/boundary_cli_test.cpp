// `weft boundary` end to end: a cap-hanging frame rendered by `weft scene`, its opening found and drawn;
// bad input exits with 2.
#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "cli_runner.hpp"
#include "weft/io/image_io.hpp"

namespace weft {
namespace {

using weft::testing_cli::CliRun;

CliRun run(const std::string& arguments) { return weft::testing_cli::run_weft(arguments); }

std::string temp(const std::string& name) {
  return (std::filesystem::temp_directory_path() / ("weft_boundary_cli_test_" + name)).string();
}

TEST(BoundaryCli, FindsAndDrawsTheCapOpening) {
  const std::string dir = temp("scene");
  ASSERT_EQ(run("scene cap-hanging --seed 1 --out " + dir).exit_code, 0);
  const std::string png = temp("drawing.png");
  const CliRun r = run("boundary " + dir + "/depth.png --png " + png + " --cx 319.5 --cy 239.5");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("boundary component:"), std::string::npos) << r.output;
  const Image<std::uint8_t> drawing = io::read_color(png);
  int red = 0;  // the chosen cycle's pixels, around the rim (rows 225–275 of the frame)
  for (int y = 0; y < drawing.height(); ++y)
    for (int x = 0; x < drawing.width(); ++x)
      if (drawing.at(x, y, 0) == 255 && drawing.at(x, y, 1) == 0) {
        ++red;
        EXPECT_TRUE(y > 220 && y < 280) << x << "," << y;
      }
  EXPECT_GT(red, 150);
  std::filesystem::remove_all(dir);
  std::filesystem::remove(png);
}

TEST(BoundaryCli, BadInputExitsWithTwo) {
  EXPECT_EQ(run("boundary /nonexistent.png").exit_code, 2);
  EXPECT_EQ(run("boundary " + std::string(WEFT_TEST_DATA_DIR) + "/README.md").exit_code, 2);
  const std::string frame = std::string(WEFT_TEST_DATA_DIR) + "/clopema/cloD01158.png";
  EXPECT_EQ(run("boundary " + frame + " --roi 1,2,3").exit_code, 2);
  EXPECT_EQ(run("boundary " + frame + " --roi 10,10,10,20").exit_code, 2);  // empty
}

}  // namespace
}  // namespace weft
