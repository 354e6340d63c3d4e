// Procedural garments: two-layer triangle meshes (front and back sewn at the seams, openings left open)
// with UV coordinates, part labels and the named landmarks the papers grasp at.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <map>
#include <string>
#include <string_view>
#include <vector>

#include "weft/core/mesh.hpp"

namespace weft::hw_emul {

enum class GarmentType { towel, tshirt, shirt, polo, sweater, shorts, trousers, cap };

std::string_view to_string(GarmentType type);
GarmentType parse_garment_type(std::string_view name);  // throws weft::Error for an unknown name

// Which part of the garment a triangle belongs to; rendered into the label image.
enum class GarmentPart : std::uint8_t { body = 1, sleeve = 2, collar = 3, leg = 4, crown = 5 };

struct Garment {
  GarmentType type = GarmentType::towel;
  TriangleMesh mesh;                         // metres, garment frame: x right, y up the garment, z out of the front
  std::vector<GarmentPart> triangle_parts;   // one per triangle
  std::map<std::string, int> landmarks;      // name → vertex index (front layer): "left_shoulder", ...
  Eigen::Vector3f colour{0.6f, 0.6f, 0.6f};  // linear RGB in [0, 1]
  int stripe_count = 0;                      // 0: plain; n: n darker stripes across the UV's v axis
  // The shape the cloth's stretch and bending return to, the pattern as sewn and laid flat, where
  // mesh.vertices are not it (dropped, hung, folded); empty: mesh.vertices are the rest shape.
  std::vector<Eigen::Vector3f> rest_vertices;
};

// The garment's triangles at its rest shape: what a cloth simulation of it is built from.
TriangleMesh rest_mesh(const Garment& garment);
// Every garment's rest shape in one mesh, in order (one simulation of several garments is built from it);
// `first_vertex` receives where each garment's vertices start.
TriangleMesh combined_rest_mesh(const std::vector<Garment>& garments, std::vector<int>& first_vertex);
// `garment` with its vertices moved to `positions`, its rest shape kept.
Garment moved_to(const Garment& garment, const std::vector<Eigen::Vector3f>& positions);

struct GarmentOptions {
  float size_scale = 1.0f;         // 1 = an adult medium
  float vertex_spacing_m = 0.02f;  // mesh resolution
  float layer_gap_m = 0.004f;      // distance between front and back layers where they are not sewn
};

// Deterministic for a given seed: the seed varies proportions (±8 %), colour and stripes.
Garment make_garment(GarmentType type, std::uint64_t seed, const GarmentOptions& options = {});

}  // namespace weft::hw_emul
