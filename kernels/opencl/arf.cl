// Active Random Forest traversal in OpenCL C 1.2 (seed 002 §IV). The operations are those of
// weft::reference::arf_traverse_* in the same order; the program is built with
// -cl-fp32-correctly-rounded-divide-sqrt and contraction is off, so every lane reaches the same leaf.
#pragma OPENCL FP_CONTRACT OFF

#define NODE_FIELDS 9
#define BACKGROUND_DEPTH 10.0f
#define BACKGROUND_CURVATURE 0.0f

// A view: planes of width × height floats, plane c at data + c · width · height.
float probe(__global const float* data, const int width, const int height, const int channel, const float qx,
            const float qy) {
  const float background = channel == 0 ? BACKGROUND_DEPTH : BACKGROUND_CURVATURE;
  if (!(qx >= 0.0f && qx < (float)width && qy >= 0.0f && qy < (float)height)) return background;
  const float v = data[(channel * height + (int)qy) * width + (int)qx];
  return isnan(v) ? background : v;
}

float test_value(const int test, const float a, const float b, const float c) {
  if (test == 0) return a - b;
  if (test == 1) return (a - c) - (c - b);
  return fabs(a);
}

// nodes: 9 words a node (6 offsets, threshold, left, meta = test | channel << 8 | viewpoint << 16).
int next_node(__global const float* nodes, const int i, __global const float* data, const int width,
              const int height, const float* qx, const float* qy) {
  __global const float* n = nodes + i * NODE_FIELDS;
  const int left = as_int(n[7]);
  const int meta = as_int(n[8]);
  const int channel = (meta >> 8) & 0xFF;
  const int test = meta & 0xFF;
  // A probe the test does not use cannot change f (f3 reads p1, f1 p1 and p2): its load is skipped.
  const float a = probe(data, width, height, channel, qx[0], qy[0]);
  const float b = test != 2 ? probe(data, width, height, channel, qx[1], qy[1]) : 0.0f;
  const float c = test == 1 ? probe(data, width, height, channel, qx[2], qy[2]) : 0.0f;
  return left + (test_value(test, a, b, c) > n[6] ? 1 : 0);
}

// One work-item per pixel, one tree per launch (tree-major: POCL runs a work-group's items one after
// another, so a loop over trees inside an item would stream the whole forest past every pixel); the leaves
// of tree t are plane t.
__kernel void arf_dense(__global const float* nodes, const int root, const int tree, __global const float* view,
                        const int width, const int height, __global int* leaves) {
  const int x = get_global_id(0);
  const int y = get_global_id(1);
  if (x >= width || y >= height) return;
  const float depth = view[y * width + x];
  const int valid = isfinite(depth) && depth > 0.0f;
  const float inverse_depth = 1.0f / depth;
  int i = root;
  while (valid && as_int(nodes[i * NODE_FIELDS + 7]) >= 0) {
    __global const float* n = nodes + i * NODE_FIELDS;
    float qx[3], qy[3];
    for (int k = 0; k < 3; ++k) {
      qx[k] = (float)x + floor(n[2 * k] * inverse_depth);
      qy[k] = (float)y + floor(n[2 * k + 1] * inverse_depth);
    }
    i = next_node(nodes, i, view, width, height, qx, qy);
  }
  leaves[((long)tree * height + y) * width + x] = valid ? i : -1;
}

// One work-item per tree. views: viewpoint v's planes at views + offset[v] (offset −1: not seen), its size
// size[2v], size[2v + 1] and garment box box[4v … 4v + 3] = x, y, width, height.
__kernel void arf_views(__global const float* nodes, __global const int* roots, const int trees,
                        __global const float* views, __global const int* offset, __global const int* size,
                        __global const int* box, __global int* reached) {
  const int t = get_global_id(0);
  if (t >= trees) return;
  int i = roots[t];
  while (as_int(nodes[i * NODE_FIELDS + 7]) >= 0) {
    __global const float* n = nodes + i * NODE_FIELDS;
    const int v = (as_int(n[8]) >> 16) & 0xFF;
    if (offset[v] < 0) break;
    const float bx = (float)box[4 * v], by = (float)box[4 * v + 1];
    const float bw = (float)box[4 * v + 2], bh = (float)box[4 * v + 3];
    float qx[3], qy[3];
    for (int k = 0; k < 3; ++k) {
      qx[k] = bx + floor(n[2 * k] * bw);
      qy[k] = by + floor(n[2 * k + 1] * bh);
    }
    i = next_node(nodes, i, views + offset[v], size[2 * v], size[2 * v + 1], qx, qy);
  }
  reached[t] = i;
}
