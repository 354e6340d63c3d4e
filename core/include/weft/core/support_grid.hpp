// FINDDD's support square and its grid of sub-regions (seed 000 §5, step 3), shared by every backend.
//
// The descriptor of pixel (x, y) covers the s×s square whose top-left pixel is (x − ⌊s/2⌋, y − ⌊s/2⌋) (centred
// for the paper's odd s = 21, 43, 65). Its g×g sub-regions have edges at offsets ⌊i·s/g⌋, i = 0 … g, so for
// s = 43, g = 4 the cells are 10, 11, 11 and 11 pixels wide. A pixel has a descriptor only where its square
// fits the image.
#pragma once

namespace weft::finddd {

struct SupportGrid {
  int support_side = 43;   // s, pixels
  int cells_per_side = 4;  // g: the paper's 4×4 sub-regions

  int half() const { return support_side / 2; }  // pixels left of (and above) the centre
  int edge(int i) const { return i * support_side / cells_per_side; }
  int cells() const { return cells_per_side * cells_per_side; }
};

}  // namespace weft::finddd
