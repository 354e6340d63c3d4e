// Moving ridge points onto the fold's top (seed 002 §III: the gripper closes on the fold's top, so the
// candidate must lie on the crest of the height over the table).
//
// Eq. (1)'s response is the smaller of the two flank slopes σ either side of a pixel, so on a fold whose
// flanks differ (an asymmetric fold, or a symmetric one seen by a tilted camera) it peaks off the crest
// towards the gentler flank — the "biased fold locations when folds were asymmetric" of seed 002 §VII-B.
// This step removes that bias after pruning: it walks across each point's fold on the height map itself and
// moves the point to the middle of the top there, and turns its normal to the crest's direction there. It
// runs over the sparse pruned points (not a hot path) and reads only the height map and the points, so
// every backend's points refine to the same bits.
#pragma once

#include <vector>

#include "weft/core/image.hpp"
#include "weft/kernels/backend.hpp"
#include "weft/kernels/ridge_points.hpp"

namespace weft::ridge {

struct CrestRefineParams {
  float half_window_sigmas = 2.0f;   // the profile spans ±this·σ across the fold (px): eq. (1)'s bias stays below σ
  float along_half_sigmas = 1.0f;    // each profile sample averages the heights ±this·σ along the fold (1 px apart)
  float smoothing_px = 2.0f;         // then the profile is smoothed across by a Gaussian of this (px): enough to
                                     // find the middle of the Kinect's 1/8 px disparity plateaus on a rounded top,
                                     // little enough not to move a sharp asymmetric top far towards its gentler flank
  float step_px = 0.5f;              // between profile samples across the fold
  float cliff = 0.0f;                // a larger height step between neighbouring samples is an occluding edge
                                     // (height units; 0: none, as for unitless synthetic heights);
                                     // engine::PileGraspParams sets it for metric height maps
  float cap_depth = 0.0f;            // the crest is the middle of the profile's top this deep (height units; 0:
                                     // the parabola through the maximum, as for unitless synthetic heights)
  float fold_half_length_px = 0.0f;  // the direction is fitted through crests ±this along the fold (0: max(2, σ))
  float straight_within_px = 0.0f;   // a point whose crests there leave their fitted line by more, or miss, is
                                     // dropped (0: never)
};

// For each point: the height profile along its normal n through its position (pixel + sub-pixel offset),
// samples step_px apart within ±half_window_sigmas·σ, each the mean of the bilinearly interpolated heights
// on the lines 1 px apart along the fold (a bilinear sample touching a NaN or outside the image is skipped;
// a profile sample with none is a hole). Each of those lines is first cut at its first cliff on either
// side of the point (a step larger than cliff between neighbouring finite samples, holes bridged: the edge
// of a layer lying over what is below, whose samples beyond become holes), so that an edge crossing the
// fold obliquely is not smeared into a flank. The profile is then smoothed across with a Gaussian over the
// samples that are not holes, to keep the sensor's millimetre steps and noise from moving the maximum
// over a rounded top. The point moves along n to the crest: with cap_depth set, the middle of the
// contiguous stretch around the profile's highest sample that lies within cap_depth of it (its ends
// interpolated where the profile crosses that level) — on a broad top the highest sample of whole-millimetre
// depth wanders by pixels while the stretch's middle does not; otherwise, or where that stretch reaches the
// window's end or a hole, the parabola through the highest sample and its two neighbours. It takes the
// nearest pixel plus the sub-pixel offset. Its normal is then refined from the crests found the same way on
// the profiles every ≈ 1 px along the fold within ±fold_half_length_px (0: max(2, σ)): the least-squares
// line through them and the point's own crest gives the fold's direction (kept as it was when no crest is
// found on one side; the normal's sign is kept). With straight_within_px set, the point is dropped when one
// of those profiles has no crest or a crest lies farther than that from the line: the fold is not one
// straight crest over that length, and a jaw gripper that long cannot close along it (seed 002 §III-B).
// Its response and σ are kept.
// A point whose maximum is not interior — it lies at the window's first or last sample, or next to a hole
// — is dropped, and so is one whose line through the point itself (not averaged along the fold, cut at
// cliffs twice as high for the sensor's overshoots, smoothed alike) peaks at a cliff's brink: the height
// keeps rising beyond the window (a slope or a wider fold's flank) or the top is a layer's edge, so there
// is no fold top near it to close the gripper on. Order is kept. Throws weft::Error (invalid_argument) for
// parameters that are not positive (cliff, cap_depth, fold_half_length_px, straight_within_px: negative) or
// a point with σ ≤ 0, (size_mismatch) for a height map that is empty or has more than one plane.
// The points are shared among ctx's threads; the result does not depend on how many.
std::vector<RidgePoint> refine_to_crest(ConstImageView<float> height, const std::vector<RidgePoint>& points,
                                        const CrestRefineParams& params = {}, const ExecutionContext& ctx = {});

}  // namespace weft::ridge
