// Grass placement (dusk/scene/grass.h): the report's wrap puts every object in the box around
// the camera, is periodic in the box size, and is stable: a place has the same grass whichever
// way the box got there.
#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <set>

#include "dusk/scene/grass.h"
#include "dusk/scene/water.h"

namespace dusk::scene {

using namespace dusk::gl;
namespace {

TEST(GrassWrap, LandsInTheBoxAroundTheCentre) {
  const double box = 80;
  const std::vector<GrassObject> objects = grassObjects(7, 5000, box, 4, 0.3, 0.2);
  for (const glm::dvec2 c : {glm::dvec2(0, 0), glm::dvec2(-431.7, 1209.25), glm::dvec2(1e5 + 0.3, -77.0)}) {
    for (const GrassObject& o : objects) {
      const glm::dvec2 p = grassWrap(glm::dvec2(o.base), c, box);
      ASSERT_GT(p.x, c.x - box / 2 - 1e-9);
      ASSERT_LE(p.x, c.x + box / 2 + 1e-9);
      ASSERT_GT(p.y, c.y - box / 2 - 1e-9);
      ASSERT_LE(p.y, c.y + box / 2 + 1e-9);
      // A whole number of box steps from the base.
      const glm::dvec2 steps = (p - glm::dvec2(o.base)) / box;
      ASSERT_NEAR(steps.x, std::round(steps.x), 1e-9);
      ASSERT_NEAR(steps.y, std::round(steps.y), 1e-9);
    }
  }
}

TEST(GrassWrap, IsPeriodicInTheBoxSize) {
  const double box = 50;
  const glm::dvec2 base(12.5, 41.0), c(-310.2, 95.7);
  for (int kx = -3; kx <= 3; ++kx) {
    for (int kz = -3; kz <= 3; ++kz) {
      const glm::dvec2 shifted = base + box * glm::dvec2(kx, kz);
      const glm::dvec2 a = grassWrap(shifted, c, box), b = grassWrap(base, c, box);
      EXPECT_NEAR(a.x, b.x, 1e-9);
      EXPECT_NEAR(a.y, b.y, 1e-9);
    }
  }
  // Moving the centre by whole boxes moves every object by exactly as much.
  const glm::dvec2 moved = grassWrap(base, c + glm::dvec2(3 * box, -2 * box), box);
  EXPECT_NEAR(moved.x, grassWrap(base, c, box).x + 3 * box, 1e-9);
  EXPECT_NEAR(moved.y, grassWrap(base, c, box).y - 2 * box, 1e-9);
}

// The field is fixed in the world: for two box centres, the objects in the overlap of the two
// boxes are the same objects at the same places (the camera-return render test checks the rest).
TEST(GrassWrap, IsStableWhereBoxesOverlap) {
  const double box = 60;
  const std::vector<GrassObject> objects = grassObjects(3, 4000, box, 2, 0.3, 0.2);
  const glm::dvec2 a(100.0, -20.0), b(131.3, -2.4);
  size_t shared = 0;
  for (size_t i = 0; i < objects.size(); ++i) {
    const glm::dvec2 pa = grassWrap(glm::dvec2(objects[i].base), a, box), pb = grassWrap(glm::dvec2(objects[i].base), b, box);
    const bool in_b = std::abs(pa.x - b.x) < box / 2 && std::abs(pa.y - b.y) < box / 2;
    if (in_b) {
      ++shared;
      EXPECT_EQ(pa, pb) << "object " << i;
    }
  }
  EXPECT_GT(shared, objects.size() / 4);
}

TEST(GrassBox, IsPushedForwardByHalfItsSize) {
  const glm::dvec2 c = grassBoxCenter(glm::dvec3(10, 50, 20), glm::dvec3(0.6, -0.5, -0.8), 80);
  EXPECT_NEAR(c.x, 10 + 40 * 0.6, 1e-9);
  EXPECT_NEAR(c.y, 20 - 40 * 0.8, 1e-9);
  // Looking straight down: around the eye.
  const glm::dvec2 down = grassBoxCenter(glm::dvec3(10, 50, 20), glm::dvec3(0, -1, 0), 80);
  EXPECT_EQ(down, glm::dvec2(10, 20));
}

TEST(GrassObjects, AreDeterministicAndSpreadOverTheBox) {
  const auto a = grassObjects(5, 20000, 40, 4, 0.35, 0.2), b = grassObjects(5, 20000, 40, 4, 0.35, 0.2), c = grassObjects(6, 20000, 40, 4, 0.35, 0.2);
  ASSERT_EQ(a.size(), 20000u);
  int differ = 0, cells[4][4] = {};
  std::set<int> variants;
  for (size_t i = 0; i < a.size(); ++i) {
    ASSERT_EQ(a[i].base, b[i].base);
    ASSERT_EQ(a[i].angle, b[i].angle);
    differ += a[i].base != c[i].base;
    ASSERT_GE(a[i].base.x, 0.0f);
    ASSERT_LT(a[i].base.x, 40.0f);
    ASSERT_GE(a[i].height_scale, 0.65f - 1e-6f);
    ASSERT_LE(a[i].height_scale, 1.35f + 1e-6f);
    cells[static_cast<int>(a[i].base.x / 10)][static_cast<int>(a[i].base.y / 10)]++;
    variants.insert(static_cast<int>(a[i].variant));
  }
  EXPECT_GT(differ, 19900);  // another seed, another field
  for (auto& row : cells) {
    for (int n : row) EXPECT_NEAR(n, 20000 / 16, 150);  // uniform: 1250 ± 4 sigma
  }
  EXPECT_EQ(variants, (std::set<int>{0, 1, 2, 3}));
}

TEST(Water, MirroredViewReflectsAboutThePlane) {
  const glm::dmat4 view = glm::lookAt(glm::dvec3(3, 40, 9), glm::dvec3(0, 0, 0), glm::dvec3(0, 1, 0));
  const glm::dmat4 m = mirroredView(view, 5.0);
  // A point above the plane seen by the mirrored view is where the real view sees its mirror image.
  const glm::dvec4 p(7, 12, -4, 1), image(7, 2 * 5.0 - 12, -4, 1);
  const glm::dvec4 a = m * p, b = view * image;
  for (int i = 0; i < 4; ++i) EXPECT_NEAR(a[i], b[i], 1e-9);
  EXPECT_LT(glm::determinant(glm::dmat3(m)), 0.0);  // handedness flips
}

}  // namespace
}  // namespace dusk::scene
