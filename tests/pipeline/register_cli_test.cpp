// `weft register` end to end: PLY meshes in, the scale and motion out (text, JSON and the registered mesh),
// the known answer recovered; --nonrigid lowers E_fit; bad input exits with 2.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <numbers>
#include <string>

#include "../scratch_path.hpp"
#include "cli_runner.hpp"
#include "weft/engine/registration/mesh_scaling.hpp"
#include "weft/harness/check/icp_cases.hpp"
#include "weft/io/mesh_io.hpp"

namespace weft {
namespace {

using weft::testing_cli::CliRun;

std::string temp(const std::string& name) { return testing_scratch::scratch_path("weft_register_test_", name); }

// The source is the target's surface, re-tessellated, shrunk to 80 % and moved by 15° and 5 cm.
struct Files {
  std::string source = temp("source.ply"), target = temp("target.ply");
  TriangleMesh truth;  // the source where it belongs
  explicit Files(int source_rings = 40) {
    const TriangleMesh target_mesh = harness::bumpy_blob(50, 60, 21);
    truth = harness::bumpy_blob(source_rings, source_rings + 4, 21);
    TriangleMesh moved = engine::scaled_about_centre(truth, engine::mesh_size(truth), 0.8);
    harness::CaseRandom random(9);
    const RigidTransform motion = harness::random_motion(random, 15 * std::numbers::pi / 180, 0.05);
    for (Eigen::Vector3f& v : moved.vertices) v = motion.rotation * v + motion.translation;
    io::write_ply(source, moved);
    io::write_ply(target, target_mesh);
  }
  ~Files() {
    std::filesystem::remove(source);
    std::filesystem::remove(target);
  }
};

TEST(RegisterCli, RecoversScaleAndMotion) {
  const Files files;
  const std::string json = temp("report.json"), out = temp("registered.ply");
  const CliRun r = weft::testing_cli::run_weft("register " + files.source + " " + files.target +
                                               " --resolution 96 --iterations 300 --json " + json + " --out " + out);
  ASSERT_EQ(r.exit_code, 0) << r.output;
  for (const char* line : {"scale", "rotation", "translation", "iterations", "rms", "time"}) {
    EXPECT_NE(r.output.find(line), std::string::npos) << line << " missing from\n" << r.output;
  }
  std::ifstream file(json);
  const nlohmann::json report = nlohmann::json::parse(file);
  EXPECT_NEAR(report["scale"].get<double>(), 1.25, 0.01);
  EXPECT_LT(report["rms_m"].get<double>(), 0.003);
  const TriangleMesh registered = io::read_mesh(out);
  ASSERT_EQ(registered.vertices.size(), files.truth.vertices.size());
  double sum = 0;
  for (std::size_t i = 0; i < registered.vertices.size(); ++i)
    sum += (registered.vertices[i] - files.truth.vertices[i]).norm();
  EXPECT_LT(sum / static_cast<double>(registered.vertices.size()), 0.003);  // mean vertex error under 3 mm
  std::filesystem::remove(json);
  std::filesystem::remove(out);
}

TEST(RegisterCli, NonrigidLowersTheFit) {
  const Files files(16);
  const std::string json = temp("nonrigid.json");
  const CliRun r = weft::testing_cli::run_weft("register " + files.source + " " + files.target +
                                               " --resolution 64 --nonrigid --json " + json);
  ASSERT_EQ(r.exit_code, 0) << r.output;
  std::ifstream file(json);
  const nlohmann::json report = nlohmann::json::parse(file);
  ASSERT_TRUE(report.contains("nonrigid")) << report.dump();
  EXPECT_LT(report["nonrigid"]["fit_after"].get<double>(), report["nonrigid"]["fit_before"].get<double>());
  std::filesystem::remove(json);
}

TEST(RegisterCli, BadInputExitsWithTwo) {
  const Files files;
  EXPECT_EQ(weft::testing_cli::run_weft("register /nonexistent.ply " + files.target).exit_code, 2);
  EXPECT_EQ(weft::testing_cli::run_weft("register " + files.source + " " + files.target + " --resolution 1").exit_code,
            2);
  EXPECT_EQ(
      weft::testing_cli::run_weft("register " + files.source + " " + std::string(WEFT_TEST_DATA_DIR) + "/README.md")
          .exit_code,
      2);
}

}  // namespace
}  // namespace weft
