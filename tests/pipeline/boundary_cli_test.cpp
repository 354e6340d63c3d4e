// `weft boundary` end to end: a cap-hanging frame rendered by `weft scene`, its opening found and drawn,
// with the camera pose of truth.json its boundary grasp; bad input exits with 2.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <string>

#include "../scratch_path.hpp"
#include "cli_runner.hpp"
#include "weft/io/image_io.hpp"

namespace weft {
namespace {

using weft::testing_cli::CliRun;

CliRun run(const std::string& arguments) { return weft::testing_cli::run_weft(arguments); }

std::string temp(const std::string& name) { return testing_scratch::scratch_path("weft_boundary_cli_test_", name); }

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

TEST(BoundaryCli, PrintsAndDrawsTheBoundaryGraspWithACameraPose) {
  const std::string dir = temp("grasp_scene");
  ASSERT_EQ(run("scene cap-hanging --seed 3 --out " + dir).exit_code, 0);
  const std::string png = temp("grasp.png");
  const CliRun r = run("boundary " + dir + "/depth.png --png " + png + " --camera-pose " + dir + "/truth.json");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  for (const char* line : {"boundary grasp (world frame", "grasped point", "position", "approach", "orientation"})
    EXPECT_NE(r.output.find(line), std::string::npos) << line << "\n" << r.output;
  // The grasped point is on the rim, about 1 m above the floor (the cap hangs with its rim at z ≈ 1 m).
  const std::size_t at = r.output.find("grasped point");
  double gx = 0, gy = 0, gz = 0;
  ASSERT_EQ(std::sscanf(r.output.c_str() + at, "grasped point %lf %lf %lf", &gx, &gy, &gz), 3);
  EXPECT_NEAR(gz, 1.0, 0.03);
  EXPECT_LT(std::hypot(gx, gy), 0.12);
  const Image<std::uint8_t> drawing = io::read_color(png);
  int segment = 0, approach = 0;  // blue and cyan pixels, drawn around the rim's rows
  for (int y = 0; y < drawing.height(); ++y)
    for (int x = 0; x < drawing.width(); ++x) {
      segment += drawing.at(x, y, 0) == 0 && drawing.at(x, y, 1) == 80 && drawing.at(x, y, 2) == 255;
      approach += drawing.at(x, y, 0) == 0 && drawing.at(x, y, 1) == 255 && drawing.at(x, y, 2) == 255;
    }
  EXPECT_GT(segment, 9);
  EXPECT_GT(approach, 9);
  std::filesystem::remove_all(dir);
  std::filesystem::remove(png);
}

TEST(BoundaryCli, BadInputExitsWithTwo) {
  EXPECT_EQ(run("boundary /nonexistent.png").exit_code, 2);
  EXPECT_EQ(run("boundary " + std::string(WEFT_TEST_DATA_DIR) + "/README.md").exit_code, 2);
  const std::string frame = std::string(WEFT_TEST_DATA_DIR) + "/clopema/cloD01158.png";
  EXPECT_EQ(run("boundary " + frame + " --roi 1,2,3").exit_code, 2);
  EXPECT_EQ(run("boundary " + frame + " --roi 10,10,10,20").exit_code, 2);  // empty
  EXPECT_EQ(run("boundary " + frame + " --camera-pose " + std::string(WEFT_TEST_DATA_DIR) + "/README.md").exit_code, 2);
}

}  // namespace
}  // namespace weft
