// `weft pickup` end to end on the real CloPeMa frame (a wrinkled polo shirt, Kinect depth): ranked grasps
// printed and the overlay written; bad input exits with 2.
#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "cli_runner.hpp"
#include "weft/io/image_io.hpp"

namespace weft {
namespace {

const std::string polo = std::string(WEFT_TEST_DATA_DIR) + "/clopema/cloD01158.png";

std::string temp_path(const std::string& name) {
  return (std::filesystem::temp_directory_path() / ("weft_pickup_test_" + name)).string();
}

TEST(PickupCli, RanksGraspsOnThePoloAndDrawsThem) {
  if (!std::filesystem::exists(polo)) GTEST_SKIP() << polo << " is absent";
  const std::string out = temp_path("polo.png");
  const testing_cli::CliRun r = testing_cli::run_weft("pickup " + polo + " --png " + out);
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("table plane: n = "), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("  #1 ("), std::string::npos) << r.output;  // at least one ranked grasp
  const Image<std::uint8_t> overlay = io::read_color(out);
  EXPECT_EQ(overlay.width(), 640);
  EXPECT_EQ(overlay.height(), 480);
  std::filesystem::remove(out);
}

TEST(PickupCli, BadInputExitsWithTwo) {
  EXPECT_EQ(testing_cli::run_weft("pickup /nonexistent.png").exit_code, 2);
  const std::string empty_frame = temp_path("empty.png");
  io::write_depth_png(empty_frame, Image<std::uint16_t>(64, 48).view());  // no reading at all
  const testing_cli::CliRun r = testing_cli::run_weft("pickup " + empty_frame);
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("valid points"), std::string::npos) << r.output;
  std::filesystem::remove(empty_frame);
}

}  // namespace
}  // namespace weft
