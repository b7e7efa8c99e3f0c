#include "visibility/camera.h"

#include <cmath>

#include <gtest/gtest.h>

#include "core/input_error.h"
#include "visibility/clip.h"

namespace sightline::visibility {
namespace {

glm::dvec3 image_of(const View& view, const glm::dvec3& world) {
  return view.to_image(view.to_view(world));
}

Camera front_camera() {
  Camera c;
  c.eye = {0, -10, 0};
  c.target = {0, 0, 0};
  c.up = {0, 0, 1};
  c.fov = 90.0;
  c.width = 400;
  c.height = 200;
  return c;
}

TEST(Camera, TargetLandsAtTheImageCentre) {
  const View view = make_view(front_camera());
  const glm::dvec3 p = image_of(view, {0, 0, 0});
  EXPECT_NEAR(p.x, 200.0, 1e-9);
  EXPECT_NEAR(p.y, 100.0, 1e-9);
}

TEST(Camera, PerspectiveFieldOfViewSpansTheImageHeightWithYDown) {
  const View view = make_view(front_camera());
  // At distance 10 a 90 degree view spans z in [-10, 10]; up is the top row.
  EXPECT_NEAR(image_of(view, {0, 0, 10}).y, 0.0, 1e-9);
  EXPECT_NEAR(image_of(view, {0, 0, -10}).y, 200.0, 1e-9);
  // The horizontal extent is the vertical one times W/H: x in [-20, 20]; +x is right.
  EXPECT_NEAR(image_of(view, {20, 0, 0}).x, 400.0, 1e-9);
  EXPECT_NEAR(image_of(view, {-20, 0, 0}).x, 0.0, 1e-9);
}

TEST(Camera, OrthographicHeightSpansTheImage) {
  Camera c = front_camera();
  c.projection = Projection::orthographic;
  c.ortho_height = 4.0;
  const View view = make_view(c);
  EXPECT_NEAR(image_of(view, {0, 5, 2}).y, 0.0, 1e-9);
  EXPECT_NEAR(image_of(view, {4, -3, 0}).x, 400.0, 1e-9);
  // Depth grows away from the eye.
  EXPECT_LT(image_of(view, {0, -1, 0}).z, image_of(view, {0, 1, 0}).z);
}

TEST(Camera, NormalizingTransformKeepsPlanesPlanarAndDepthOrdered) {
  Camera c = front_camera();
  c.eye = {3, -7, 2};
  const View view = make_view(c);
  // Four points of one world plane stay coplanar in the normalized space.
  const glm::dvec3 o(0.3, 0.5, -0.2), u(1, 0.2, 0.1), v(-0.3, 0.4, 1);
  const glm::dvec3 p0 = image_of(view, o), p1 = image_of(view, o + u), p2 = image_of(view, o + v),
                   p3 = image_of(view, o + 0.7 * u - 1.3 * v);
  const glm::dvec3 n = glm::cross(p1 - p0, p2 - p0);
  EXPECT_NEAR(glm::dot(n, p3 - p0) / (glm::length(n) * glm::length(p3 - p0)), 0.0, 1e-12);
  // Along a viewing ray, depth grows with the distance.
  const glm::dvec3 ray = glm::normalize(glm::dvec3(0.1, 1, 0.05) - c.eye);
  double last = -1e300;
  for (double s = 1.0; s < 40.0; s *= 1.5) {
    const glm::dvec3 p = image_of(view, c.eye + s * ray);
    EXPECT_GT(p.z, last);
    last = p.z;
  }
}

TEST(Camera, RefusesCamerasWithoutMeaning) {
  auto refuses = [](Camera c, const std::string& fragment) {
    try {
      make_view(c);
      ADD_FAILURE() << "accepted a camera that should fail with " << fragment;
    } catch (const core::InputError& e) {
      EXPECT_NE(std::string(e.what()).find(fragment), std::string::npos) << e.what();
    }
  };
  Camera c = front_camera();
  c.target = c.eye;
  refuses(c, "equals the eye");
  c = front_camera();
  c.up = {0, 3, 0};
  refuses(c, "parallel to the view direction");
  c.up = {0, 0, 0};
  refuses(c, "zero vector");
  c = front_camera();
  c.fov = 180.0;
  refuses(c, "strictly between 0 and 180");
  c = front_camera();
  c.width = 0;
  refuses(c, "each side must be between 1");
  c = front_camera();
  c.eye.x = std::nan("");
  refuses(c, "camera eye nan");
  c = front_camera();
  c.projection = Projection::orthographic;
  c.ortho_height = -1;
  refuses(c, "view height must be a positive number");
}

TEST(Clip, SegmentsAndPolygonsAreCutAtTheNearPlaneNotWrapped) {
  // View space: the eye at the origin looking down -z; near = 1.
  const auto kept = clip_segment_near({0, 0, -3}, {0, 0, 1}, 1.0);
  ASSERT_TRUE(kept);
  EXPECT_DOUBLE_EQ(kept->first, 0.0);
  EXPECT_DOUBLE_EQ(kept->second, 0.5);                           // z = -1 at t = 0.5
  EXPECT_FALSE(clip_segment_near({0, 0, 2}, {1, 0, 0.5}, 1.0));  // behind the eye
  const std::vector<glm::dvec3> square = {{-1, 0, -3}, {1, 0, -3}, {1, 0, 1}, {-1, 0, 1}};
  std::vector<ClippedVertex> clipped;
  clip_polygon_near(square, 1.0, clipped);
  ASSERT_EQ(clipped.size(), 4u);
  for (const auto& v : clipped) EXPECT_LE(v.point.z, -1.0 + 1e-15);
  int cut_edges = 0;
  for (const auto& v : clipped) cut_edges += v.edge < 0;
  EXPECT_EQ(cut_edges, 1);
}

}  // namespace
}  // namespace sightline::visibility
