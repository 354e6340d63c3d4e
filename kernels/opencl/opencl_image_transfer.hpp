// Moving images between (possibly strided) views and device buffers, for every OpenCL host file.
//
// A device buffer holds an image packed: rows back to back, planes one after another. A view that is
// already laid out that way is copied straight to or from the device; only a strided one is staged
// through a packed host vector.
#pragma once

#include <algorithm>
#include <cstddef>
#include <type_traits>
#include <vector>

#include "opencl_runtime.hpp"
#include "weft/core/image.hpp"

namespace weft::opencl {

// Whether `view`'s pixels lie exactly as its packed form.
template <class T>
bool is_packed(const ImageView<T>& view) {
  return view.row_stride == view.width && (view.planes == 1 || view.plane_stride == view.row_stride * view.height);
}

// The number of values in `view`'s packed form.
template <class T>
std::size_t packed_count(const ImageView<T>& view) {
  return view.pixel_count() * static_cast<std::size_t>(view.planes);
}

// Appends `view`'s packed form to `out` (several images can share one buffer).
template <class T>
void append_packed(const ImageView<T>& view, std::vector<std::remove_const_t<T>>& out) {
  for (int p = 0; p < view.planes; ++p) {
    for (int y = 0; y < view.height; ++y) out.insert(out.end(), view.row(y, p), view.row(y, p) + view.width);
  }
}

template <class T>
std::vector<std::remove_const_t<T>> packed(const ImageView<T>& view) {
  std::vector<std::remove_const_t<T>> out;
  out.reserve(packed_count(view));
  append_packed(view, out);
  return out;
}

// Copies packed `values` into `view`.
template <class T>
void unpack(const std::vector<T>& values, ImageView<T> view) {
  auto in = values.cbegin();
  for (int p = 0; p < view.planes; ++p) {
    for (int y = 0; y < view.height; ++y, in += view.width) std::copy_n(in, view.width, view.row(y, p));
  }
}

// The byte-level steps of the templates below, for host memory that is not an image too.
// A device copy of `bytes` at `data`.
cl::Buffer upload_bytes(const void* data, std::size_t bytes, cl_mem_flags access);
// An uninitialised device buffer.
cl::Buffer device_bytes(std::size_t bytes, cl_mem_flags access);
// The host memory at `data` as the device buffer (CL_MEM_USE_HOST_PTR): on POCL's CPU device nothing is
// copied and nothing fresh is allocated.
cl::Buffer host_memory_bytes(void* data, std::size_t bytes, cl_mem_flags access);
// Blocks until the queue has written `buffer`, then copies it to `data` (maps it instead when it is the
// host memory at `data` itself).
void download_bytes(const cl::Buffer& buffer, void* data, std::size_t bytes);

// A device copy of `values` (an uninitialised byte when empty: OpenCL has no zero-sized buffers).
template <class T>
cl::Buffer upload(const std::vector<T>& values, cl_mem_flags access = CL_MEM_READ_ONLY) {
  return upload_bytes(values.data(), values.size() * sizeof(T), access);
}

// A device copy of `view`, packed.
template <class T>
cl::Buffer upload(const ImageView<T>& view, cl_mem_flags access = CL_MEM_READ_ONLY) {
  if (is_packed(view)) return upload_bytes(view.data, packed_count(view) * sizeof(T), access);
  return upload(packed(view), access);
}

// An uninitialised device buffer for `view`'s packed form.
template <class T>
cl::Buffer image_buffer(const ImageView<T>& view, cl_mem_flags access) {
  return device_bytes(packed_count(view) * sizeof(T), access);
}

// `view`'s own memory as the device buffer when it is packed (host_memory_bytes), else image_buffer(view).
template <class T>
cl::Buffer in_place_buffer(ImageView<T> view, cl_mem_flags access) {
  if (!is_packed(view)) return image_buffer(view, access);
  return host_memory_bytes(view.data, packed_count(view) * sizeof(T), access);
}

// Blocks until the queue has written `buffer`, then brings the packed image in it into `view` (nothing to
// copy when `buffer` is `view`'s own memory, from in_place_buffer).
template <class T>
void download(const cl::Buffer& buffer, ImageView<T> view) {
  if (is_packed(view)) return download_bytes(buffer, view.data, packed_count(view) * sizeof(T));
  std::vector<T> staged(packed_count(view));
  download_bytes(buffer, staged.data(), staged.size() * sizeof(T));
  unpack(staged, view);
}

}  // namespace weft::opencl
