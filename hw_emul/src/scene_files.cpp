// Scene outputs, written through weft_io so every file reads back with weft's own loaders.
#include "weft/hw_emul/scene_files.hpp"

#include <fstream>
#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "weft/core/error.hpp"
#include "weft/io/image_io.hpp"
#include "weft/io/mesh_io.hpp"
#include "weft/io/opencv_convert.hpp"
#include "weft/io/pcd_io.hpp"

namespace weft::hw_emul {
namespace {

TriangleMesh merged_mesh(const Scene& scene) {
  TriangleMesh all;
  for (const SceneObject& o : scene.objects) {
    const int offset = static_cast<int>(all.vertices.size());
    all.vertices.insert(all.vertices.end(), o.mesh.vertices.begin(), o.mesh.vertices.end());
    for (const Eigen::Vector3i& t : o.mesh.triangles) all.triangles.push_back(t + Eigen::Vector3i::Constant(offset));
  }
  return all;
}

nlohmann::json truth(const Scene& scene, std::uint64_t seed) {
  const CameraIntrinsics& c = scene.camera;
  nlohmann::json j;
  j["scene"] = scene.name;
  j["seed"] = seed;
  j["camera"] = {{"fx", c.fx}, {"fy", c.fy}, {"cx", c.cx}, {"cy", c.cy}, {"width", c.width}, {"height", c.height}};
  const Eigen::Matrix4f pose = scene.camera_to_world.matrix();
  for (int r = 0; r < 4; ++r) j["camera_to_world"].push_back({pose(r, 0), pose(r, 1), pose(r, 2), pose(r, 3)});
  for (std::size_t i = 0; i < scene.garment_types.size(); ++i) {
    j["garments"].push_back({{"id", i + 1}, {"type", to_string(scene.garment_types[i])}});
  }
  const Eigen::Isometry3f world_to_camera = scene.camera_to_world.inverse();
  for (const auto& [name, world] : scene.landmarks) {
    const Eigen::Vector3f p = world_to_camera * world;
    j["landmarks"][name] = {{"camera_m", {p.x(), p.y(), p.z()}},
                            {"pixel", {c.fx * p.x() / p.z() + c.cx, c.fy * p.y() / p.z() + c.cy}}};
  }
  return j;
}

cv::Mat coloured(const cv::Mat& gray8, int colormap) {
  cv::Mat out;
  cv::applyColorMap(gray8, out, colormap);
  return out;
}

void write_preview(const RenderedFrame& frame, const std::string& path) {
  const cv::Mat depth = io::to_cv_mat(frame.depth_mm.view());
  cv::Mat depth8;
  depth.convertTo(depth8, CV_8U, -255.0 / 3000.0, 255.0);  // near = bright, 0..3 m
  depth8.setTo(0, depth == 0);
  cv::Mat rgb;
  cv::merge(std::vector<cv::Mat>{io::to_cv_mat(frame.rgb.view(), 2), io::to_cv_mat(frame.rgb.view(), 1),
                                 io::to_cv_mat(frame.rgb.view(), 0)},
            rgb);  // OpenCV writes BGR
  const cv::Mat labels = io::to_cv_mat(frame.labels.view(), 1) * 50;
  cv::Mat row;
  cv::hconcat(std::vector<cv::Mat>{coloured(depth8, cv::COLORMAP_TURBO), rgb, coloured(labels, cv::COLORMAP_JET)}, row);
  cv::Mat small;
  cv::resize(row, small, {}, 0.5, 0.5, cv::INTER_AREA);
  require(cv::imwrite(path, small), ErrorCode::bad_file, path + ": cannot write preview");
}

}  // namespace

void write_scene_files(const Scene& scene, const RenderedFrame& frame, std::uint64_t seed, const std::string& dir) {
  io::write_depth_png(dir + "/depth.png", frame.depth_mm.view());
  io::write_color_png(dir + "/rgb.png", frame.rgb.view());
  Image<std::uint8_t> garment_ids(frame.labels.width(), frame.labels.height());
  for (int y = 0; y < garment_ids.height(); ++y)
    for (int x = 0; x < garment_ids.width(); ++x) garment_ids.at(x, y) = frame.labels.at(x, y, 0);
  io::write_gray_png(dir + "/labels.png", garment_ids.view());
  io::write_pcd(dir + "/cloud.pcd", backproject(frame.depth_mm.view(), scene.camera, 0.001),
                io::PcdEncoding::binary_compressed);
  io::write_ply(dir + "/mesh.ply", merged_mesh(scene));
  std::ofstream json(dir + "/truth.json");
  require(json.good(), ErrorCode::bad_file, dir + "/truth.json: cannot write");
  json << truth(scene, seed).dump(2) << "\n";
  write_preview(frame, dir + "/preview.png");
}

}  // namespace weft::hw_emul
