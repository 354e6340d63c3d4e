// `weft pickup` end to end on the real CloPeMa frame (a wrinkled polo shirt, Kinect depth) and on a pile
// rendered by `weft scene --smooth`: ranked grasps printed and the overlay written; bad input exits with 2.
#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "../scratch_path.hpp"
#include "cli_runner.hpp"
#include "weft/io/image_io.hpp"

namespace weft {
namespace {

const std::string polo = std::string(WEFT_TEST_DATA_DIR) + "/clopema/cloD01158.png";

std::string temp_path(const std::string& name) { return testing_scratch::scratch_path("weft_pickup_test_", name); }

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

// `weft scene --smooth` renders the garments as their subdivision surface: the depth differs from the
// faceted render of the same pile only on the cloth, and `weft pickup` ranks grasps on it.
TEST(PickupCli, RanksGraspsOnASmoothRenderedPile) {
  const std::string faceted = temp_path("pile_faceted"), smooth = temp_path("pile_smooth");
  ASSERT_EQ(testing_cli::run_weft("scene pile-3 --seed 2 --exact --out " + faceted).exit_code, 0);
  const testing_cli::CliRun scene = testing_cli::run_weft("scene pile-3 --seed 2 --exact --smooth --out " + smooth);
  ASSERT_EQ(scene.exit_code, 0) << scene.output;
  const Image<std::uint16_t> a = io::read_depth(faceted + "/depth.png"), b = io::read_depth(smooth + "/depth.png");
  const Image<std::uint8_t> labels = io::read_gray(smooth + "/labels.png");
  int cloth_changed = 0, table_changed = 0;
  for (int y = 0; y < a.height(); ++y) {
    for (int x = 0; x < a.width(); ++x) {
      if (a.at(x, y) == b.at(x, y)) continue;
      (labels.at(x, y, 0) > 0 ? cloth_changed : table_changed) += 1;
    }
  }
  EXPECT_GT(cloth_changed, 1000);
  EXPECT_LT(table_changed, cloth_changed / 10);  // only where the cloth's shrunken edges uncover the table
  const testing_cli::CliRun r = testing_cli::run_weft("pickup " + smooth + "/depth.png");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("  #1 ("), std::string::npos) << r.output;
  std::filesystem::remove_all(faceted);
  std::filesystem::remove_all(smooth);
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
