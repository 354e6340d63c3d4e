// Normal-based edge detection in OpenCL C 1.2 (seed 004 §IV-A.1), one work-item per pixel and one kernel per
// step of kernels/include/weft/kernels/normal_edges.hpp. The float operations are the reference's in the
// reference's order; contraction is off and the program is built with -cl-fp32-correctly-rounded-divide-sqrt,
// so every value, and so every edge decision, is bit-identical.
#pragma OPENCL FP_CONTRACT OFF

// NaN outside the image: a pixel there is invalid.
float at(__global const float* plane, const int x, const int y, const int width, const int height) {
  if (x < 0 || y < 0 || x >= width || y >= height) return NAN;
  return plane[(long)y * width + x];
}

__kernel void ne_temporal(__global const float* frames, const int width, const int height, const int frame_count,
                          __global float* t) {
  const int x = get_global_id(0);
  const int y = get_global_id(1);
  if (x >= width || y >= height) return;
  const long plane = (long)width * height;
  float sum = 0.0f;
  int n = 0;
  for (int i = 0; i < frame_count; ++i) {
    const float z = frames[i * plane + (long)y * width + x];
    if (!(z > 0.0f && z < INFINITY)) continue;
    sum += z;
    ++n;
  }
  t[(long)y * width + x] = n > 0 ? sum / (float)n : NAN;
}

__kernel void ne_spatial(__global const float* t, const int width, const int height, const int radius,
                         __global float* s) {
  const int x = get_global_id(0);
  const int y = get_global_id(1);
  if (x >= width || y >= height) return;
  float out = NAN;
  if (!isnan(t[(long)y * width + x])) {
    float sum = 0.0f;
    int n = 0;
    for (int dy = -radius; dy <= radius; ++dy)
      for (int dx = -radius; dx <= radius; ++dx) {
        const float v = at(t, x + dx, y + dy, width, height);
        if (isnan(v)) continue;
        sum += v;
        ++n;
      }
    out = sum / (float)n;
  }
  s[(long)y * width + x] = out;
}

float3 point_at(__global const float* s, const int u, const int v, const int width, const int height,
                const float4 camera) {
  const float z = at(s, u, v, width, height);
  const float px = (((float)u - camera.x) * z) * camera.z;
  const float py = (((float)v - camera.y) * z) * camera.w;
  return (float3)(px, py, z);
}

__kernel void ne_normals(__global const float* s, const int width, const int height, const float4 camera,
                         __global float* nx, __global float* ny, __global float* nz) {
  const int u = get_global_id(0);
  const int v = get_global_id(1);
  if (u >= width || v >= height) return;
  const float3 p = point_at(s, u, v, width, height, camera);
  const float3 r = point_at(s, u + 1, v, width, height, camera);
  const float3 d = point_at(s, u, v + 1, width, height, camera);
  const float ax = r.x - p.x, ay = r.y - p.y, az = r.z - p.z;
  const float bx = d.x - p.x, by = d.y - p.y, bz = d.z - p.z;
  const float mx = ay * bz - az * by, my = az * bx - ax * bz, mz = ax * by - ay * bx;
  const float length2 = (mx * mx + my * my) + mz * mz;
  const long i = (long)v * width + u;
  if (!(length2 > 0.0f && length2 < INFINITY)) {
    nx[i] = NAN;
    ny[i] = NAN;
    nz[i] = NAN;
    return;
  }
  const float length = sqrt(length2);
  nx[i] = mx / length;
  ny[i] = my / length;
  nz[i] = mz / length;
}

__kernel void ne_edges(__global const float* nx, __global const float* ny, __global const float* nz,
                       const int width, const int height, const float threshold, __global uchar* edges) {
  const int u = get_global_id(0);
  const int v = get_global_id(1);
  if (u >= width || v >= height) return;
  const long i = (long)v * width + u;
  const float cx = nx[i], cy = ny[i], cz = nz[i];
  uchar edge = 0;
  if (!isnan(cx)) {
    float sum = 0.0f;
    int count = 0;
    for (int dy = -1; dy <= 1; ++dy)
      for (int dx = -1; dx <= 1; ++dx) {
        if (dx == 0 && dy == 0) continue;
        const float qx = at(nx, u + dx, v + dy, width, height);
        if (isnan(qx)) continue;
        const long j = (long)(v + dy) * width + (u + dx);
        sum += (cx * qx + cy * ny[j]) + cz * nz[j];
        ++count;
      }
    edge = count > 0 && sum / (float)count < threshold ? 255 : 0;
  }
  edges[i] = edge;
}
