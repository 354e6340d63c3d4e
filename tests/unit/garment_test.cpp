// Procedural garments: valid two-layer meshes, sewn seams and open openings, landmarks, determinism.
#include <gtest/gtest.h>

#include <map>
#include <set>

#include "weft/core/error.hpp"
#include "weft/hw_emul/garment.hpp"

namespace weft::hw_emul {
namespace {

const GarmentType all_types[] = {GarmentType::towel,   GarmentType::tshirt, GarmentType::shirt,    GarmentType::polo,
                                 GarmentType::sweater, GarmentType::shorts, GarmentType::trousers, GarmentType::cap};

// Each undirected edge used by exactly one triangle lies on a boundary of the surface.
std::map<std::pair<int, int>, int> edge_use(const TriangleMesh& mesh) {
  std::map<std::pair<int, int>, int> uses;
  for (const auto& t : mesh.triangles) {
    for (int k = 0; k < 3; ++k) {
      const int a = t[k], b = t[(k + 1) % 3];
      ++uses[{std::min(a, b), std::max(a, b)}];
    }
  }
  return uses;
}

TEST(Garment, EveryTypeIsAValidMeshWithPartsAndLandmarks) {
  for (GarmentType type : all_types) {
    const Garment g = make_garment(type, 3);
    EXPECT_NO_THROW(validate(g.mesh, "test")) << to_string(type);
    EXPECT_GT(g.mesh.triangles.size(), 100u) << to_string(type);
    EXPECT_EQ(g.triangle_parts.size(), g.mesh.triangles.size());
    EXPECT_EQ(g.mesh.uv.size(), g.mesh.vertices.size());
    EXPECT_GE(g.landmarks.size(), 3u) << to_string(type);
    for (const auto& [name, vertex] : g.landmarks) {
      EXPECT_GE(vertex, 0);
      EXPECT_LT(vertex, static_cast<int>(g.mesh.vertices.size())) << name;
    }
    EXPECT_EQ(parse_garment_type(to_string(type)), type);
  }
  EXPECT_THROW(parse_garment_type("kimono"), Error);
}

TEST(Garment, TopsHaveTheAnchorPointsOfSeed003) {
  const Garment shirt = make_garment(GarmentType::shirt, 1);
  for (const char* name : {"left_sleeve_end", "right_sleeve_end", "left_elbow", "right_elbow", "left_shoulder",
                           "right_shoulder", "chest", "waist_left", "waist_right", "left_armpit", "neck_front"}) {
    EXPECT_TRUE(shirt.landmarks.count(name)) << name;
  }
  std::set<GarmentPart> parts(shirt.triangle_parts.begin(), shirt.triangle_parts.end());
  EXPECT_TRUE(parts.count(GarmentPart::sleeve));
  EXPECT_TRUE(parts.count(GarmentPart::collar));
  EXPECT_TRUE(parts.count(GarmentPart::body));
}

// Two layers: every interior edge is shared by two triangles; only the openings' edges are free, and a
// T-shirt has four openings (hem, neck, two sleeves), so its free edges are far fewer than its outline's.
TEST(Garment, LayersAreSewnAtSeamsAndOpenAtOpenings) {
  const Garment t = make_garment(GarmentType::tshirt, 5);
  const auto uses = edge_use(t.mesh);
  int free_edges = 0;
  for (const auto& [edge, count] : uses) {
    EXPECT_LE(count, 2) << "edge " << edge.first << "-" << edge.second << " is used " << count << " times";
    free_edges += count == 1;
  }
  EXPECT_GT(free_edges, 0);
  // A towel is one sheet: its boundary is free all around.
  const Garment towel = make_garment(GarmentType::towel, 5);
  int towel_free = 0;
  for (const auto& [edge, count] : edge_use(towel.mesh)) towel_free += count == 1;
  EXPECT_GT(towel_free, 2 * (60 + 40) / 2 - 10);  // perimeter 2 m at 2 cm spacing ≈ 100 edges
  // The front layer lies above the back layer away from the seams.
  const int chest = t.landmarks.at("chest");
  EXPECT_GT(t.mesh.vertices[chest].z(), 0.0f);
}

TEST(Garment, SameSeedSameGarmentOtherSeedOtherProportions) {
  const Garment a = make_garment(GarmentType::trousers, 42), b = make_garment(GarmentType::trousers, 42);
  ASSERT_EQ(a.mesh.vertices.size(), b.mesh.vertices.size());
  for (std::size_t i = 0; i < a.mesh.vertices.size(); ++i) ASSERT_EQ(a.mesh.vertices[i], b.mesh.vertices[i]);
  const Garment c = make_garment(GarmentType::trousers, 43);
  EXPECT_NE(a.mesh.vertices[a.landmarks.at("crotch")], c.mesh.vertices[c.landmarks.at("crotch")]);
}

TEST(Garment, BadOptionsAreRefused) {
  GarmentOptions o;
  o.vertex_spacing_m = 0;
  EXPECT_THROW(make_garment(GarmentType::towel, 1, o), Error);
}

}  // namespace
}  // namespace weft::hw_emul
