// Uses the installed weft: a depth frame becomes a cloud, and an integral image sums it.
#include <cstdio>

#include "weft/engine/perception/depth_frame.hpp"
#include "weft/kernels/integral.hpp"

int main() {
  weft::engine::DepthFrame frame;
  frame.camera = {525, 525, 2, 1.5, 4, 3};
  frame.depth = weft::Image<std::uint16_t>(4, 3, 1, 1000);
  const weft::OrganizedCloud cloud = weft::engine::to_cloud(frame);
  const auto table = weft::integral::compute<double>(weft::ConstImageView<float>(cloud.z.view()));
  const double total = table.at(4, 3);
  std::printf("sum of z = %.3f m\n", total);
  return total == 12.0 ? 0 : 1;
}
