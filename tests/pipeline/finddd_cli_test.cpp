// `weft finddd` end to end on the CloPeMa polo shirt (cloD01158.png): a normal map beside k-means clusters,
// the same PNG for the same seed, and clear errors for bad input.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <set>
#include <string>
#include <tuple>

#include "../scratch_path.hpp"
#include "cli_runner.hpp"
#include "weft/io/image_io.hpp"

namespace weft {
namespace {

const std::string polo = std::string(WEFT_TEST_DATA_DIR) + "/clopema/cloD01158.png";

testing_cli::CliRun run(const std::string& arguments) { return testing_cli::run_weft(arguments); }

std::string temp_png(const std::string& name) {
  return testing_scratch::scratch_path("weft_finddd_cli_test_", name + ".png");
}

std::string bytes_of(const std::string& path) {
  std::ifstream file(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(file), std::istreambuf_iterator<char>()};
}

// The distinct non-black colours of the right half (the clusters; borders are darkened copies).
std::set<std::tuple<int, int, int>> cluster_colours(const Image<std::uint8_t>& rgb) {
  std::set<std::tuple<int, int, int>> colours;
  for (int y = 0; y < rgb.height(); ++y) {
    for (int x = rgb.width() / 2; x < rgb.width(); ++x) {
      const std::tuple<int, int, int> c{rgb.at(x, y, 0), rgb.at(x, y, 1), rgb.at(x, y, 2)};
      if (c != std::tuple<int, int, int>{0, 0, 0}) colours.insert(c);
    }
  }
  return colours;
}

TEST(FindddCli, WritesTheNormalMapBesideKClustersOfThePoloShirt) {
  const std::string out = temp_png("k5");
  const testing_cli::CliRun r = run("finddd " + polo + " --png " + out + " --k 5 --bins 13 --seed 3");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("descriptors of 208 values"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("k = 5"), std::string::npos) << r.output;

  const Image<std::uint8_t> preview = io::read_color(out);
  EXPECT_EQ(preview.width(), 2 * 640);
  EXPECT_EQ(preview.height(), 480);
  const auto colours = cluster_colours(preview);
  EXPECT_GE(colours.size(), 5u);   // every cluster has pixels ...
  EXPECT_LE(colours.size(), 10u);  // ... and each shows as its colour and its darkened border
  // The normal map: a fronto-parallel table has n ≈ (0, 0, −1), i.e. blue ≈ 0 and red, green ≈ 128.
  int table_like = 0;
  for (int y = 0; y < preview.height(); ++y) {
    for (int x = 0; x < preview.width() / 2; ++x) table_like += preview.at(x, y, 2) < 40 && preview.at(x, y, 0) > 90;
  }
  EXPECT_GT(table_like, 10000);

  const std::string again = temp_png("k5-again");
  ASSERT_EQ(run("finddd " + polo + " --png " + again + " --k 5 --bins 13 --seed 3").exit_code, 0);
  EXPECT_EQ(bytes_of(out), bytes_of(again));
  std::filesystem::remove(out);
  std::filesystem::remove(again);
}

TEST(FindddCli, ShrinkWritesASmallerPreview) {
  const std::string out = temp_png("shrink");
  ASSERT_EQ(run("finddd " + polo + " --png " + out + " --k 5 --shrink 4").exit_code, 0);
  const Image<std::uint8_t> preview = io::read_color(out);
  EXPECT_EQ(preview.width(), 2 * 640 / 4);
  EXPECT_EQ(preview.height(), 480 / 4);
  std::filesystem::remove(out);
}

TEST(FindddCli, BadInputExitsWithTwo) {
  EXPECT_EQ(run("finddd /nonexistent.png").exit_code, 2);
  EXPECT_EQ(run("finddd " + polo + " --k 1").exit_code, 2);
  EXPECT_EQ(run("finddd " + polo + " --shrink 0").exit_code, 2);
  const testing_cli::CliRun bins = run("finddd " + polo + " --bins 7");
  EXPECT_EQ(bins.exit_code, 2);
  EXPECT_NE(bins.output.find("weft:"), std::string::npos) << bins.output;
  EXPECT_EQ(run("finddd " + polo + " --support 1001").exit_code, 2);  // larger than the frame
  EXPECT_EQ(run("finddd " + std::string(WEFT_TEST_DATA_DIR) + "/README.md").exit_code, 2);
}

}  // namespace
}  // namespace weft
