#include "meshing/teapot.h"

#include <set>

#include <gtest/gtest.h>

#include "core/input_error.h"
#include "meshing/bezier_patch_file.h"

namespace sightline::meshing {
namespace {

TEST(Teapot, HasNewellsThirtyTwoBicubicPatchesOver290DistinctPoints) {
  const auto patches = teapot();
  ASSERT_EQ(patches.size(), 32u);
  std::set<std::array<double, 3>> distinct;
  glm::dvec3 lo(INFINITY), hi(-INFINITY);
  for (const auto& p : patches) {
    EXPECT_EQ(p.degree_u(), 3);
    EXPECT_EQ(p.degree_v(), 3);
    for (const auto& q : p.points()) {
      distinct.insert({q.x, q.y, q.z});
      lo = glm::min(lo, q);
      hi = glm::max(hi, q);
    }
  }
  EXPECT_EQ(distinct.size(), 290u);
  EXPECT_EQ(teapot_table().points.size(), 290u);
  // Newell's coordinates: z up from the base at 0 to the knob at 3.15; from
  // the handle at x = -3 to the spout tip at x = 3.525 (control points).
  EXPECT_EQ(lo.z, 0.0);
  EXPECT_EQ(hi.z, 3.15);
  EXPECT_EQ(lo.x, -3.0);
  EXPECT_EQ(hi.x, 3.525);
}

TEST(Teapot, LowerBodyPatchesAreFourFoldSymmetric) {
  // Patches 8..11 are one quarter of the lower body turned by 90 degrees each
  // time: (x, y) -> (y, -x) maps patch k onto patch k+1 (cyclically). The
  // povray data's 1.20 for 1.12 in patch 11 would break this.
  const auto patches = teapot();
  for (int k = 8; k < 12; ++k) {
    const auto& a = patches[k];
    const auto& b = patches[k == 11 ? 8 : k + 1];
    for (int i = 0; i < 16; ++i) {
      const glm::dvec3 p = a.points()[i];
      const glm::dvec3 turned(p.y, -p.x, p.z);
      bool found = false;
      for (const auto& q : b.points()) found = found || glm::length(q - turned) < 1e-12;
      EXPECT_TRUE(found) << "patch " << k << " point " << i;
    }
  }
}

TEST(BezierPatchFile, RoundTripsTheTeapot) {
  const auto patches = teapot();
  const auto text = format_bezier_patches(patches);
  const auto back = parse_bezier_patches(text, "teapot.bpt");
  ASSERT_EQ(back.size(), patches.size());
  for (std::size_t p = 0; p < patches.size(); ++p) {
    for (std::size_t i = 0; i < 16; ++i) EXPECT_EQ(back[p].points()[i], patches[p].points()[i]);
  }
}

struct BadPatchFile {
  const char* name;
  const char* text;
  const char* message;
};

const BadPatchFile kBadPatchFiles[] = {
    {"empty", "", "a.bpt: the file is empty"},
    {"not_a_count", "two\n", "a.bpt:1: patch count 'two' is not a whole number"},
    {"impossible_count", "1000000\n1 1\n0 0 0\n1 0 0\n0 1 0\n1 1 0\n",
     "a.bpt:1: patch count 1000000 is impossible"},
    {"negative_count", "-3\n", "patch count -3 is impossible"},
    {"truncated", "1\n3 3\n0 0 0\n1 0 0\n0 1 0\n1 1 0\n2 0 0\n",
     "ends inside patch 1, which needs 16"},
    {"two_coordinates", "1\n1 1\n0 0 0\n1 0\n0 1 0\n1 1 0\n",
     "a.bpt:4: expected 3 numbers x y z, found 2"},
    {"nan", "1\n1 1\n0 0 0\nnan 0 0\n0 1 0\n1 1 0\n", "a.bpt:4: coordinate nan is not finite"},
    {"bad_degree", "1\n0 3\n0 0 0\n1 0 0\n0 1 0\n1 1 0\n",
     "degrees 0 x 3 of patch 1 are out of range"},
    {"huge_degree", "1\n100000 100000\n0 0 0\n1 0 0\n0 1 0\n1 1 0\n", "out of range"},
    {"trailing", "1\n1 1\n0 0 0\n1 0 0\n0 1 0\n1 1 0\n5 5 5\n",
     "a.bpt:7: unexpected text after the last of 1 patches"},
};

void PrintTo(const BadPatchFile& bad, std::ostream* out) {
  *out << bad.name;
}

class BadPatchFileTest : public ::testing::TestWithParam<BadPatchFile> {};

TEST_P(BadPatchFileTest, GivesItsError) {
  try {
    parse_bezier_patches(GetParam().text, "a.bpt");
    FAIL() << "no error";
  } catch (const core::InputError& error) {
    EXPECT_NE(std::string(error.what()).find(GetParam().message), std::string::npos)
        << error.what();
  }
}

INSTANTIATE_TEST_SUITE_P(Bpt, BadPatchFileTest, ::testing::ValuesIn(kBadPatchFiles),
                         [](const auto& param_info) { return std::string(param_info.param.name); });

}  // namespace
}  // namespace sightline::meshing
