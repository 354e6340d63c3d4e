// Garment outlines in metres for an adult medium, after the polygonal models of seed 002 (Fig. 10) and the
// anchor points of seed 003 (sleeve ends, elbows, shoulders, chest, waist).
#include "garment_outline.hpp"

#include <cmath>
#include <numbers>

#include "weft/core/error.hpp"

namespace weft::hw_emul {
namespace {

using Eigen::Vector2f;

void add(GarmentOutline& o, const char* name, Vector2f corner, bool next_edge_is_opening) {
  o.corners.push_back(corner);
  o.edge_is_opening.push_back(next_edge_is_opening);
  if (name != nullptr) o.landmarks[name] = corner;
}

// A top: body, two sleeves running down and out from the shoulders at `sleeve_angle` below horizontal.
GarmentOutline top(float sleeve_length, float sleeve_angle_deg, bool collar) {
  const float half_width = 0.25f, length = 0.70f, shoulder_half = 0.22f, neck_half = 0.09f;
  const float cuff_width = sleeve_length > 0.4f ? 0.10f : 0.15f;
  const float angle = sleeve_angle_deg * std::numbers::pi_v<float> / 180.0f;
  const Vector2f dir(std::cos(angle), -std::sin(angle));
  const Vector2f across(-dir.y(), dir.x());  // perpendicular, pointing up-and-out of the sleeve's lower edge
  const Vector2f shoulder(shoulder_half, length);
  const Vector2f cuff_top = shoulder + sleeve_length * dir;
  const Vector2f cuff_bottom = cuff_top - cuff_width * across;
  const Vector2f armpit(half_width, length - 0.22f);
  const auto mirror = [](Vector2f p) { return Vector2f(-p.x(), p.y()); };

  GarmentOutline o;
  add(o, "right_bottom_corner", {half_width, 0}, false);
  add(o, "right_armpit", armpit, false);
  add(o, "right_sleeve_end_bottom", cuff_bottom, true);
  add(o, "right_sleeve_end_top", cuff_top, false);
  add(o, "right_shoulder", shoulder, false);
  add(o, "right_neck", {neck_half, length + 0.02f}, true);
  add(o, "neck_front", {0, length - 0.06f}, true);
  add(o, "left_neck", {-neck_half, length + 0.02f}, false);
  add(o, "left_shoulder", mirror(shoulder), false);
  add(o, "left_sleeve_end_top", mirror(cuff_top), true);
  add(o, "left_sleeve_end_bottom", mirror(cuff_bottom), false);
  add(o, "left_armpit", mirror(armpit), false);
  add(o, "left_bottom_corner", {-half_width, 0}, true);  // the hem is open
  o.landmarks["right_sleeve_end"] = cuff_top - 0.5f * cuff_width * across;
  o.landmarks["left_sleeve_end"] = mirror(o.landmarks["right_sleeve_end"]);
  if (sleeve_length > 0.4f) {
    o.landmarks["right_elbow"] = shoulder + 0.55f * sleeve_length * dir - 0.5f * cuff_width * across;
    o.landmarks["left_elbow"] = mirror(o.landmarks["right_elbow"]);
  }
  o.landmarks["chest"] = {0, length - 0.20f};
  o.landmarks["waist_right"] = {half_width, 0.25f};
  o.landmarks["waist_left"] = {-half_width, 0.25f};
  o.body_half_width = half_width;
  o.collar_y = collar ? length - 0.10f : 0;
  return o;
}

// Trousers or shorts: a waistband and two legs meeting at the crotch.
GarmentOutline bottoms(float length, float crotch_height) {
  const float waist_half = 0.20f, hem_outer = 0.23f, hem_inner = 0.03f;
  GarmentOutline o;
  add(o, "right_leg_outer", {hem_outer, 0}, false);
  add(o, "right_waist", {waist_half, length}, true);  // the waistband is open
  add(o, "left_waist", {-waist_half, length}, false);
  add(o, "left_leg_outer", {-hem_outer, 0}, true);
  add(o, "left_leg_inner", {-hem_inner, 0}, false);
  add(o, "crotch", {0, crotch_height}, false);
  add(o, "right_leg_inner", {hem_inner, 0}, true);
  o.crotch_y = crotch_height;
  return o;
}

GarmentOutline towel() {
  GarmentOutline o;
  add(o, "corner_a", {0.30f, 0}, false);
  add(o, "corner_b", {0.30f, 0.40f}, false);
  add(o, "corner_c", {-0.30f, 0.40f}, false);
  add(o, "corner_d", {-0.30f, 0}, false);
  o.single_layer = true;
  return o;
}

}  // namespace

GarmentOutline flat_outline(GarmentType type, float width_scale, float length_scale) {
  GarmentOutline o;
  switch (type) {
    case GarmentType::towel: o = towel(); break;
    case GarmentType::tshirt: o = top(0.20f, 32, false); break;
    case GarmentType::polo: o = top(0.20f, 32, true); break;
    case GarmentType::shirt: o = top(0.62f, 55, true); break;
    case GarmentType::sweater: o = top(0.60f, 55, false); break;
    case GarmentType::shorts: o = bottoms(0.50f, 0.22f); break;
    case GarmentType::trousers: o = bottoms(1.02f, 0.74f); break;
    case GarmentType::cap: throw Error(ErrorCode::invalid_argument, "a cap has no flat outline");
  }
  const auto stretch = [&](Vector2f& p) { p = Vector2f(p.x() * width_scale, p.y() * length_scale); };
  for (Vector2f& c : o.corners) stretch(c);
  for (auto& [name, p] : o.landmarks) stretch(p);
  o.body_half_width *= width_scale;
  o.crotch_y *= length_scale;
  o.collar_y *= length_scale;
  return o;
}

GarmentPart part_at(const GarmentOutline& outline, GarmentType type, const Vector2f& p) {
  switch (type) {
    case GarmentType::tshirt:
    case GarmentType::polo:
    case GarmentType::shirt:
    case GarmentType::sweater:
      if (std::abs(p.x()) > outline.body_half_width) return GarmentPart::sleeve;
      if (outline.collar_y > 0 && p.y() > outline.collar_y && std::abs(p.x()) < 0.14f) return GarmentPart::collar;
      return GarmentPart::body;
    case GarmentType::shorts:
    case GarmentType::trousers: return p.y() < outline.crotch_y ? GarmentPart::leg : GarmentPart::body;
    case GarmentType::towel: return GarmentPart::body;
    case GarmentType::cap: return GarmentPart::crown;
  }
  return GarmentPart::body;
}

}  // namespace weft::hw_emul
