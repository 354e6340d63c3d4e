// `weft profile zhang_suen`: thinning the frame's depth edges (Canny on the depth scaled to 8 bits, dilated to
// 3 px so there is something to thin), the kind of edge image the coat-check pipeline skeletonizes (seed 004).
#include <memory>
#include <opencv2/imgproc.hpp>

#include "weft/harness/profile/profile.hpp"
#include "weft/kernels/zhang_suen.hpp"

namespace weft::harness {
namespace {

Image<std::uint8_t> depth_edges(ConstImageView<std::uint16_t> depth) {
  cv::Mat mm(depth.height, depth.width, CV_16U);
  for (int v = 0; v < depth.height; ++v) {
    for (int u = 0; u < depth.width; ++u) mm.at<std::uint16_t>(v, u) = depth.at(u, v);
  }
  cv::Mat depth8, edges;
  cv::normalize(mm, depth8, 0, 255, cv::NORM_MINMAX, CV_8U);
  cv::Canny(depth8, edges, 10, 30);
  cv::dilate(edges, edges, cv::Mat::ones(3, 3, CV_8U));
  Image<std::uint8_t> binary(depth.width, depth.height);
  for (int v = 0; v < depth.height; ++v) {
    for (int u = 0; u < depth.width; ++u) binary.view().at(u, v) = edges.at<std::uint8_t>(v, u);
  }
  return binary;
}

}  // namespace

Workload zhang_suen_workload(ConstImageView<std::uint16_t> depth, const ExecutionContext& ctx) {
  auto binary = std::make_shared<Image<std::uint8_t>>(depth_edges(depth));
  auto skeleton = std::make_shared<Image<std::uint8_t>>(depth.width, depth.height);
  Workload workload;
  workload.iteration = [binary, skeleton, ctx] {
    zhang_suen::thin(ConstImageView<std::uint8_t>(binary->view()), skeleton->view(), ctx);
  };
  workload.pixels = static_cast<double>(depth.pixel_count());
  workload.bytes = 2 * workload.pixels;  // one byte in, one out (the passes between stay in cache or not: see perf)
  return workload;
}

}  // namespace weft::harness
