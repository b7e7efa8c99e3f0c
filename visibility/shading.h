#pragma once

#include <cstdint>
#include <optional>
#include <span>
#include <vector>

#include <glm/glm.hpp>

#include "meshing/polyhedron.h"
#include "meshing/raster.h"
#include "visibility/a_buffer.h"
#include "visibility/bvh.h"
#include "visibility/colour_ramp.h"
#include "visibility/projected_scene.h"
#include "visibility/visibility_buffer.h"

namespace sightline::visibility {

// A light source: a point light at `position`, or a directional light (at
// infinity) shining from `direction` (the direction toward the light, any
// length but zero). `intensity` is I_p per RGB channel, linear light. A point
// light at distance d is attenuated by f_att = min(1, 1 / (c1 + c2 d + c3 d^2))
// with (c1, c2, c3) = `attenuation`; a directional light is not.
struct Light {
  glm::dvec3 position{0.0};
  glm::dvec3 direction{0.0};
  bool directional = false;
  glm::dvec3 intensity{1.0};
  glm::dvec3 attenuation{1.0, 0.0, 0.0};
};

// How a surface reflects light: the ambient and diffuse reflection
// coefficients k_a and k_d per RGB channel, each in [0, 1] for a physical
// surface. With a ramp, both are multiplied at each vertex by the ramp's
// colour there (by the vertex's height or slope), and these vertex colours
// are interpolated across the faces as the Gouraud intensities are (flat
// shading: the colour at the face's centroid, by its plane's slope).
struct Material {
  glm::dvec3 k_a{0.8};
  glm::dvec3 k_d{0.8};
  std::optional<ColourRamp> ramp;
};

// The material of the faces from `first_face` up to the next range's first
// face (or the last face): objects merged into one polyhedron, in order. None:
// the shading options' material.
struct MaterialRange {
  std::uint32_t first_face = 0;
  std::optional<Material> material;
};

enum class ShadingModel {
  flat,     // one intensity per face, lit at its centroid with its plane's normal
  gouraud,  // intensities at the vertices (vertex normals), interpolated across faces
};

// A sky behind the scene: the background of a pixel graded from `horizon` to
// `zenith` by the sine of its viewing ray's elevation above the plane z = 0
// (the horizon colour at and below the horizon). Linear light.
struct Sky {
  glm::dvec3 horizon{0.80, 0.86, 0.93};
  glm::dvec3 zenith{0.30, 0.48, 0.78};
};

// The illumination model of Foley et al. 16.1, per RGB channel:
//   I = I_a k_a + sum over lights of f_att I_p k_d max(0, N . L).
// Colours are linear light in [0, 1].
struct ShadingOptions {
  glm::dvec3 ambient{0.15};  // I_a
  Material material;         // of the faces that have none of their own
  std::vector<Light> lights;
  ShadingModel model = ShadingModel::gouraud;
  glm::dvec3 background{1.0};
  std::optional<Sky> sky;  // instead of the flat background
  // Aerial perspective (depth cueing) when > 0: a seen point's colour blends
  // toward the horizon colour (the sky's, or the background) by
  // 1 - exp(-distance / haze), distance from the eye in world units.
  double haze = 0.0;
  // Light the side of a face that is seen (for open surfaces seen from
  // behind), rather than only the side its normal points to.
  bool two_sided = true;
  // Shadows: a seen point is lit by a light only when the side of its face
  // that is lit faces the light (a face turned away lies in its own shadow)
  // and a shadow ray from it to the light meets no face of the mesh. The ray
  // starts off the face by kShadowOffset of the point's distance from the eye,
  // along the face's normal on the side toward the light, so that a face
  // never shadows itself, and a neighbour across a concave corner, which
  // stands on that side, still does.
  bool shadows = false;
  // The hierarchy of the shadow rays, face_hierarchy(mesh), when it is built
  // already (a World keeps one: shadow_hierarchy); it must outlive the
  // shading. When null, shading builds one for the image.
  const Bvh* shadow_hierarchy = nullptr;
};

// The offset of a shadow ray's origin from its face, relative to the
// distance from the eye.
constexpr double kShadowOffset = 1e-7;

// What shading did beyond the pixels: its shadow rays and the time spent
// building their hierarchy.
struct ShadeReport {
  std::uint64_t shadow_rays = 0;
  double shadow_build_ms = 0.0;
};

// A hierarchy over every face of the mesh, fanned into triangles in face
// order: what shadow rays are cast through (back faces and faces outside the
// view cast shadows too). Its build time is added to report->shadow_build_ms.
Bvh face_hierarchy(const meshing::Polyhedron& mesh, ShadeReport* report = nullptr);

// The light a surface point with unit normal `normal` (world coordinates)
// receives from the lights, before k_d: sum of f_att I_p max(0, N . L).
glm::dvec3 diffuse_light(const glm::dvec3& point, const glm::dvec3& normal,
                         std::span<const Light> lights);

// The unit normal shading uses at a vertex: the mesh's vertex normal where it
// is set (surfaces, heightfields), else the area-weighted mean of the normals
// of the faces around it (zero where there is none).
glm::dvec3 shading_normal(const meshing::Polyhedron& mesh, meshing::Polyhedron::VertexHandle v);

// The material of face `face` by the ranges (in increasing order of first
// face), or `fallback` where no range gives one.
const Material& material_of_face(std::span<const MaterialRange> materials, int face,
                                 const Material& fallback);

// The intensity of a surface point of `material` with unit normal `normal`
// under the options' ambient light and lights.
glm::dvec3 illuminate(const glm::dvec3& point, const glm::dvec3& normal, const Material& material,
                      const ShadingOptions& options);

// The shaded image of a visibility buffer: each pixel lit at the point of its
// triangle seen through the pixel centre, the background where none is. The
// scene must be the mesh's projection. Vertex normals are the mesh's where
// they are set (surfaces, heightfields) and the area-weighted mean of the
// faces' normals elsewhere. Faces take their material from `materials`
// (ranges in increasing order of first face), and options.material where no
// range holds them. Returns an RGB raster of the buffer's size.
meshing::Raster shade(const meshing::Polyhedron& mesh, const ProjectedScene& scene,
                      const VisibilityBuffer& buffer, const ShadingOptions& options = {},
                      std::span<const MaterialRange> materials = {}, ShadeReport* report = nullptr);

// The same for resolved A-buffer fragments, `fine` the scene projected at S
// times the image's size: each fragment lit once, at the centroid of the
// subsamples it won (exact for what is linear across a pixel; a shadow is
// tested at each of those subsamples), the background at the centroid of the
// subsamples none covers, and each pixel the mean of its subsamples in linear
// light. Returns an RGB raster of the fragments' size.
meshing::Raster shade_fragments(const meshing::Polyhedron& mesh, const ProjectedScene& fine,
                                const FragmentBuffer& fragments, const ShadingOptions& options = {},
                                std::span<const MaterialRange> materials = {},
                                ShadeReport* report = nullptr);

}  // namespace sightline::visibility
