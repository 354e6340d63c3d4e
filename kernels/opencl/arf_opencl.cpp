// Host side of OpenCL Active Random Forest traversal: upload the flat forest and the views, run arf_dense
// (a work-item per pixel, a launch per tree) or arf_views (a work-item per tree), read the node indices back.
#include "arf_opencl.hpp"

#include <vector>

#include "opencl_image_transfer.hpp"
#include "opencl_runtime.hpp"
#include "weft/core/error.hpp"

namespace weft::opencl {
namespace {

// Correctly rounded division makes the device's 1 / depth the reference's (OpenCL 1.2 otherwise allows
// 2.5 ulp, enough to move a probe across a pixel boundary).
const cl::Program& arf_program() {
  return Runtime::instance().program("arf", "-cl-fp32-correctly-rounded-divide-sqrt");
}

// POCL compiles a kernel once per work-group size; fixed sizes keep that to one build per process.
constexpr int group_width = 16;
constexpr int group_height = 4;
constexpr int trees_per_group = 8;

}  // namespace

bool arf_supported(std::string& why) { return Runtime::usable(why); }

void arf_traverse_dense(const arf::Forest& forest, ConstImageView<float> view, ImageView<std::int32_t> leaves) {
  Runtime& rt = Runtime::instance();
  const int trees = forest.trees();
  try {
    const cl::Buffer nodes = upload(forest.nodes);
    const cl::Buffer image = upload(view);
    const cl::Buffer result = image_buffer(leaves, CL_MEM_WRITE_ONLY);
    cl::Kernel kernel(arf_program(), "arf_dense");
    kernel.setArg(0, nodes);
    kernel.setArg(3, image);
    kernel.setArg(4, view.width);
    kernel.setArg(5, view.height);
    kernel.setArg(6, result);
    // One launch per tree (tree-major, arf.cl); each writes its own plane, so their order cannot matter.
    for (int t = 0; t < trees; ++t) {
      kernel.setArg(1, forest.tree_first[t]);
      kernel.setArg(2, t);
      rt.queue().enqueueNDRangeKernel(
          kernel, cl::NullRange, cl::NDRange(round_up(view.width, group_width), round_up(view.height, group_height)),
          cl::NDRange(group_width, group_height));
    }
    download(result, leaves);
  } catch (const cl::Error& e) {
    rethrow_as_weft_error(e, "running OpenCL ARF dense traversal");
  }
}

void arf_traverse_views(const arf::Forest& forest, std::span<const reference::ArfView> views,
                        std::span<std::int32_t> reached) {
  Runtime& rt = Runtime::instance();
  const int trees = forest.trees();
  std::vector<float> pixels;
  std::vector<std::int32_t> offset, size, box;
  for (const reference::ArfView& v : views) {
    offset.push_back(v.image.empty() ? -1 : static_cast<std::int32_t>(pixels.size()));
    size.insert(size.end(), {v.image.width, v.image.height});
    box.insert(box.end(), {v.garment.x, v.garment.y, v.garment.width, v.garment.height});
    if (!v.image.empty()) append_packed(v.image, pixels);
  }
  try {
    const cl::Buffer nodes = upload(forest.nodes), roots = upload(forest.tree_first);
    const cl::Buffer images = upload(pixels), offsets = upload(offset), sizes = upload(size), boxes = upload(box);
    const cl::Buffer result(rt.context(), CL_MEM_WRITE_ONLY, static_cast<std::size_t>(trees) * sizeof(std::int32_t));
    cl::Kernel kernel(arf_program(), "arf_views");
    set_args(kernel, nodes, roots, trees, images, offsets, sizes, boxes, result);
    rt.queue().enqueueNDRangeKernel(kernel, cl::NullRange, cl::NDRange(round_up(trees, trees_per_group)),
                                    cl::NDRange(trees_per_group));
    rt.queue().enqueueReadBuffer(result, CL_TRUE, 0, static_cast<std::size_t>(trees) * sizeof(std::int32_t),
                                 reached.data());
  } catch (const cl::Error& e) {
    rethrow_as_weft_error(e, "running OpenCL ARF view traversal");
  }
}

}  // namespace weft::opencl
