// `weft regrasp` end to end: hw_emul's sweater (draped, as a hanging one is curved) as the reference, a
// moved copy as the reconstruction; the next regrasp lands on the moved right elbow, a grasp at both elbows
// has converged, an IR sweep's edge is found, and a bad spec exits with 2.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "../scratch_path.hpp"
#include "cli_runner.hpp"
#include "weft/engine/regrasp/regrasp_objective.hpp"
#include "weft/hw_emul/garment.hpp"
#include "weft/io/mesh_io.hpp"

namespace weft {
namespace {

using weft::testing_cli::CliRun;

std::string temp(const std::string& name) { return testing_scratch::scratch_path("weft_regrasp_test_", name); }

struct Files {
  std::string reference = temp("reference.obj"), reconstruction = temp("reconstruction.ply");
  hw_emul::Garment garment = hw_emul::make_garment(hw_emul::GarmentType::sweater, 7);
  std::vector<std::string> names;  // the anchors, in spec order
  TriangleMesh moved;
  Files() {
    for (Eigen::Vector3f& v : garment.mesh.vertices) v.z() += 0.5f * v.x() * v.x() + 0.2f * v.y() * v.y();
    for (const auto& [name, vertex] : garment.landmarks) names.push_back(name);
    moved = garment.mesh;
    const Eigen::Matrix3f rotation =
        Eigen::AngleAxisf(0.15f, Eigen::Vector3f(0.2f, 0.3f, 1).normalized()).toRotationMatrix();
    for (Eigen::Vector3f& v : moved.vertices) v = rotation * v + Eigen::Vector3f(0.05f, -0.03f, 0.02f);
    io::write_obj(reference, garment.mesh);
    io::write_ply(reconstruction, moved);
  }
  ~Files() {
    std::filesystem::remove(reference);
    std::filesystem::remove(reconstruction);
  }
  int index(const std::string& name) const {
    return static_cast<int>(std::find(names.begin(), names.end(), name) - names.begin());
  }
  // A spec whose recognition says the hands hold `left` and `right` for certain; ξ is half the peak of f.
  std::string spec(const std::string& left, const std::string& right, const std::string& file) const {
    std::vector<int> anchors;
    for (const std::string& n : names) anchors.push_back(garment.landmarks.at(n));
    std::vector<std::vector<double>> p(names.size(), std::vector<double>(names.size(), 0.0));
    p[index(left)][index(right)] = 1;
    engine::RegraspGoal goal;
    goal.sigma_left = goal.sigma_right = 0.05;
    const nlohmann::json j{{"anchors", anchors},
                           {"left_target", index("left_elbow")},
                           {"right_target", index("right_elbow")},
                           {"sigma_left", 0.05},
                           {"sigma_right", 0.05},
                           {"probabilities", p},
                           {"xi", 0.5 * engine::peak_regrasp_objective(goal)}};
    const std::string path = temp(file);
    std::ofstream(path) << j.dump();
    return path;
  }
};

TEST(RegraspCli, FindsTheNextRegraspOnTheReconstruction) {
  const Files files;
  const std::string spec = files.spec("left_elbow", "chest", "spec.json"), json = temp("report.json");
  const CliRun r = weft::testing_cli::run_weft("regrasp " + files.reference + " " + files.reconstruction + " --spec " +
                                               spec + " --resolution 64 --json " + json);
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("converged    no"), std::string::npos) << r.output;
  std::ifstream file(json);
  const nlohmann::json report = nlohmann::json::parse(file);
  EXPECT_EQ(report["regrasp"]["hand"], "right");
  EXPECT_EQ(report["regrasp"]["anchor"].get<int>(), files.index("right_elbow"));
  EXPECT_EQ(report["regrasp"]["reconstruction_vertex"].get<int>(), files.garment.landmarks.at("right_elbow"));
  std::filesystem::remove(spec);
  std::filesystem::remove(json);
}

TEST(RegraspCli, StopsWhenConvergedAndRefinesAScan) {
  const Files files;
  const std::string spec = files.spec("left_elbow", "right_elbow", "done.json"), json = temp("done_report.json");
  const std::string scan = temp("scan.txt");
  {
    std::ofstream out(scan);
    for (int i = 0; i < 201; ++i) out << (i < 120 ? 0.1 : 0.4) << "\n";  // cloth up to 0.12 m, then background
  }
  const CliRun r = weft::testing_cli::run_weft("regrasp " + files.reference + " " + files.reconstruction + " --spec " +
                                               spec + " --scan " + scan + " --json " + json);
  ASSERT_EQ(r.exit_code, 0) << r.output;
  std::ifstream file(json);
  const nlohmann::json report = nlohmann::json::parse(file);
  EXPECT_TRUE(report["converged"].get<bool>());
  EXPECT_FALSE(report.contains("regrasp"));
  EXPECT_NEAR(report["ir_scan"]["edge_m"].get<double>(), 0.1195, 0.0005);
  EXPECT_NEAR(report["ir_scan"]["grasp_m"].get<double>(), 0.1095, 0.0015);  // σ = 10 samples inside the cloth
  std::filesystem::remove(spec);
  std::filesystem::remove(json);
  std::filesystem::remove(scan);
}

TEST(RegraspCli, BadSpecExitsWithTwo) {
  const Files files;
  const std::string spec = temp("bad.json");
  std::ofstream(spec) << R"({"anchors": [0, 1], "left_target": 0, "right_target": 5})";
  const CliRun r =
      weft::testing_cli::run_weft("regrasp " + files.reference + " " + files.reconstruction + " --spec " + spec);
  EXPECT_EQ(r.exit_code, 2) << r.output;
  std::filesystem::remove(spec);
}

}  // namespace
}  // namespace weft
