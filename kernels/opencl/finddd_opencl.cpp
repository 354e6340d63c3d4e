// Host side of OpenCL FINDDD: upload the inputs, run finddd_votes or finddd_totals + finddd_cells, download
// the outputs.
#include "finddd_opencl.hpp"

#include <algorithm>
#include <cmath>
#include <string>
#include <type_traits>
#include <vector>

#include "integral_opencl.hpp"
#include "opencl_image_transfer.hpp"
#include "opencl_runtime.hpp"
#include "weft/core/compact_descriptor.hpp"
#include "weft/core/error.hpp"

namespace weft::opencl {
namespace {

// Correctly rounded √ and ÷ make the device's floats those of the reference (OpenCL 1.2 otherwise allows
// 3 and 2.5 ulp).
const cl::Program& finddd_program() {
  return Runtime::instance().program(
      "finddd", "-cl-fp32-correctly-rounded-divide-sqrt -D VOTE_SCALE=" + std::to_string(finddd::vote_scale));
}

// Work-groups of one row segment: POCL's own choice for these ranges measured slower than a 64-wide group
// (its per-group overhead dominates tiny groups). Global sizes are rounded up; kernels skip the excess.
constexpr int group_width = 64;

}  // namespace

bool finddd_supported(std::string& why) { return integral_supported(why); }

void finddd_votes(ConstImageView<float> normals, const finddd::OrientationBins& bins, bool soft_voting,
                  ImageView<std::uint8_t> votes) {
  Runtime& rt = Runtime::instance();
  std::vector<float> centres;
  for (const auto& c : bins.centres) centres.insert(centres.end(), c.begin(), c.end());
  try {
    cl::Buffer normal_buffer = upload(normals);
    cl::Buffer centre_buffer = upload(centres);
    cl::Buffer vote_buffer = image_buffer(votes, CL_MEM_WRITE_ONLY);
    cl::Kernel kernel(finddd_program(), "finddd_votes");
    set_args(kernel, normal_buffer, normals.width, normals.height, centre_buffer, bins.spacing, bins.count(),
             soft_voting ? 1 : 0, vote_buffer);
    rt.queue().enqueueNDRangeKernel(kernel, cl::NullRange,
                                    cl::NDRange(round_up(normals.width, group_width), normals.height),
                                    cl::NDRange(group_width, 1));
    download(vote_buffer, votes);
  } catch (const cl::Error& e) {
    rethrow_as_weft_error(e, "running OpenCL kernel finddd_votes");
  }
}

namespace {

// Pass 1's numerator and invalid value, pass 2's kernel, per output type (finddd.cl).
struct FloatOutput {
  static constexpr const char* cells_kernel = "finddd_cells";
  static float numerator(const finddd::SupportGrid&) { return 1.0f; }
  static float invalid() { return NAN; }
};
struct CompactOutput {
  static constexpr const char* cells_kernel = "finddd_cells_compact";
  static float numerator(const finddd::SupportGrid& grid) { return finddd::compact_scale(grid.cells_per_side); }
  static float invalid() { return 0.0f; }
};
template <class T>
using OutputOf = std::conditional_t<std::is_same_v<T, float>, FloatOutput, CompactOutput>;

template <class T>
void describe(ConstImageView<std::int32_t> table, ConstImageView<float> normals, const finddd::SupportGrid& grid,
              int origin_x, int origin_y, ImageView<T> descriptors, ImageView<std::uint8_t> valid) {
  using Output = OutputOf<T>;
  Runtime& rt = Runtime::instance();
  std::vector<int> edges;
  for (int i = 0; i <= grid.cells_per_side; ++i) edges.push_back(grid.edge(i));
  try {
    cl::Buffer table_buffer = upload(table);
    cl::Buffer normal_buffer = upload(normals);
    cl::Buffer edge_buffer = upload(edges);
    cl::Buffer inverse_buffer(rt.context(), CL_MEM_READ_WRITE, descriptors.pixel_count() * sizeof(float));
    cl::Buffer valid_buffer = image_buffer(valid, CL_MEM_WRITE_ONLY);
    // A packed descriptor image (the usual case) is the device buffer itself: no 255 MB staging copy, and
    // no fresh 255 MB allocation to fault in on every call, which measured 2 s of a 2.3 s call on this
    // 2-core machine.
    cl::Buffer value_buffer = in_place_buffer(descriptors, CL_MEM_READ_WRITE);
    const cl::NDRange pixels(round_up(descriptors.width, group_width), descriptors.height);

    cl::Kernel totals(finddd_program(), "finddd_totals");
    set_args(totals, table_buffer, normal_buffer, normals.width, normals.height, table.planes, grid.support_side,
             origin_x, origin_y, descriptors.width, descriptors.height, Output::numerator(grid), Output::invalid(),
             inverse_buffer, valid_buffer);
    rt.queue().enqueueNDRangeKernel(totals, cl::NullRange, pixels, cl::NDRange(group_width, 1));

    // The output columns whose squares fit the region horizontally (pass 2 covers only those).
    const int first = std::clamp(grid.half() - origin_x, 0, descriptors.width);
    const int last =
        std::clamp(normals.width - grid.support_side + grid.half() - origin_x + 1, first, descriptors.width);
    cl::Kernel cells(finddd_program(), Output::cells_kernel);
    set_args(cells, table_buffer, normals.width, normals.height, table.planes, edge_buffer, grid.cells_per_side,
             origin_x, origin_y, first, last, descriptors.width, descriptors.height, inverse_buffer, value_buffer);
    rt.queue().enqueueNDRangeKernel(cells, cl::NullRange, cl::NDRange(grid.cells(), table.planes, descriptors.height));
    download(value_buffer, descriptors);
    download(valid_buffer, valid);
  } catch (const cl::Error& e) {
    rethrow_as_weft_error(e, std::string("running OpenCL kernels finddd_totals/") + Output::cells_kernel);
  }
}

}  // namespace

void finddd_describe(ConstImageView<std::int32_t> table, ConstImageView<float> normals, const finddd::SupportGrid& grid,
                     int origin_x, int origin_y, ImageView<float> descriptors, ImageView<std::uint8_t> valid) {
  describe(table, normals, grid, origin_x, origin_y, descriptors, valid);
}

void finddd_describe(ConstImageView<std::int32_t> table, ConstImageView<float> normals, const finddd::SupportGrid& grid,
                     int origin_x, int origin_y, ImageView<std::uint8_t> descriptors, ImageView<std::uint8_t> valid) {
  describe(table, normals, grid, origin_x, origin_y, descriptors, valid);
}

}  // namespace weft::opencl
