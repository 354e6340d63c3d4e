// OpenCV's cv::ml::RTrees as the peer of ARF traversal: a forest trained by OpenCV on a pool of pixel
// tests (its "features" are the test responses), converted into weft's flat layout, so weft and OpenCV
// traverse the very same trees over the very same features.
#pragma once

#include <opencv2/core.hpp>
#include <opencv2/ml.hpp>
#include <vector>

#include "weft/core/arf_forest.hpp"
#include "weft/core/image.hpp"

namespace weft::harness {

// Dense-mode responses of the pool's tests at every valid pixel (depth finite and > 0), one row a pixel in
// row-major order, as reference::arf_pixel_test computes them. `pixels` receives each row's (x, y).
cv::Mat pixel_features(const std::vector<arf::Node>& pool, ConstImageView<float> view,
                       std::vector<cv::Point>* pixels = nullptr);

// weft's breadth-first copy of every tree of `rtrees`: OpenCV's split on variable k with threshold c
// becomes pool[k]'s test with that threshold (OpenCV goes left when value ≤ c, weft right when f > t, so
// they agree; an `inversed` split swaps the children). `leaf_class[i]` is node i's class label where it
// is a leaf. Only ordered splits without surrogates exist in a forest trained on float features.
arf::Forest forest_from_rtrees(const cv::ml::RTrees& rtrees, const std::vector<arf::Node>& pool,
                               std::vector<int>& leaf_class);

}  // namespace weft::harness
