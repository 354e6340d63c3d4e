// Host side of OpenCL Active Random Forest traversal: upload the flat forest and the views, run arf_dense
// (a work-item per pixel, a launch per tree) or arf_views (a work-item per tree), read the node indices back.
#include "arf_opencl.hpp"

#include <algorithm>
#include <vector>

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

void append_planes(ConstImageView<float> view, std::vector<float>& out) {
  for (int c = 0; c < arf::channel_count; ++c) {
    for (int y = 0; y < view.height; ++y) out.insert(out.end(), view.row(y, c), view.row(y, c) + view.width);
  }
}

template <class T>
cl::Buffer read_only(const std::vector<T>& host) {
  // An empty vector still needs a valid buffer: OpenCL forbids zero-sized ones.
  const std::size_t bytes = std::max<std::size_t>(1, host.size()) * sizeof(T);
  cl::Buffer buffer(Runtime::instance().context(), CL_MEM_READ_ONLY, bytes);
  if (!host.empty()) Runtime::instance().queue().enqueueWriteBuffer(buffer, CL_FALSE, 0, host.size() * sizeof(T), host.data());
  return buffer;
}

cl::Buffer upload_nodes(const arf::Forest& forest) {
  Runtime& rt = Runtime::instance();
  const std::size_t bytes = forest.nodes.size() * sizeof(arf::Node);
  cl::Buffer nodes(rt.context(), CL_MEM_READ_ONLY, bytes);
  rt.queue().enqueueWriteBuffer(nodes, CL_FALSE, 0, bytes, forest.nodes.data());
  return nodes;
}

}  // namespace

bool arf_supported(std::string& why) { return Runtime::usable(why); }

void arf_traverse_dense(const arf::Forest& forest, ConstImageView<float> view, ImageView<std::int32_t> leaves) {
  Runtime& rt = Runtime::instance();
  const int trees = forest.trees();
  std::vector<float> pixels;
  append_planes(view, pixels);
  std::vector<std::int32_t> out(view.pixel_count() * static_cast<std::size_t>(trees));
  try {
    const cl::Buffer nodes = upload_nodes(forest);
    const cl::Buffer image = read_only(pixels);
    const cl::Buffer result(rt.context(), CL_MEM_WRITE_ONLY, out.size() * sizeof(std::int32_t));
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
    rt.queue().enqueueReadBuffer(result, CL_TRUE, 0, out.size() * sizeof(std::int32_t), out.data());
  } catch (const cl::Error& e) {
    rethrow_as_weft_error(e, "running OpenCL ARF dense traversal");
  }
  auto it = out.cbegin();
  for (int t = 0; t < trees; ++t) {
    for (int y = 0; y < view.height; ++y, it += view.width) std::copy_n(it, view.width, leaves.row(y, t));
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
    if (!v.image.empty()) append_planes(v.image, pixels);
  }
  try {
    const cl::Buffer nodes = upload_nodes(forest), roots = read_only(forest.tree_first);
    const cl::Buffer images = read_only(pixels), offsets = read_only(offset), sizes = read_only(size),
                     boxes = read_only(box);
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
