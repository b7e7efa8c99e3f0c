#pragma once

#include <cstddef>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <glm/glm.hpp>

#include "core/box.h"
#include "meshing/polyhedron.h"
#include "scene/scene.h"
#include "visibility/camera.h"
#include "visibility/world.h"

namespace sightline::scene {

// One object of a scene placed in the world: its geometry in its own
// coordinates (shared by every instance of the same file or teapot), the
// matrix to world coordinates, its material and layer (inherited where the
// node has none), and its world bounding box.
struct PlacedObject {
  std::string name;  // the node's name, or its path in the scene ("objects[2].group[0]")
  std::optional<std::string> layer;
  std::optional<visibility::Material> material;
  std::optional<visibility::ContourOptions> contours;
  glm::dmat4 to_world{1.0};
  std::shared_ptr<const meshing::Polyhedron> mesh;  // null for curves
  // Edges of `mesh` along iso-parameter lines, if any (surfaces, the teapot).
  std::shared_ptr<const meshing::EdgeList> iso_edges;
  std::vector<std::vector<glm::dvec3>> polylines;  // curves, in world coordinates
  std::vector<CurveEntry> curves;  // the curves behind `polylines`, resampled for a view
  core::Box3 box;                  // world coordinates
};

// The scene tree with world boxes: a leaf names its object; a group's box
// holds its children's.
struct PlacedNode {
  core::Box3 box;
  int object = -1;
  std::vector<PlacedNode> children;
};

struct PlacedScene {
  std::vector<PlacedObject> objects;
  std::vector<PlacedNode> roots;
  core::Box3 box;               // of everything
  std::size_t meshes_read = 0;  // mesh files read (each once, however often named)
};

// Reads and generates every object of the scene (mesh, curve, surface and
// heightfield files, the teapot, the fractal generators) and places it in the
// world. A file named by many nodes is read once and its mesh shared. Throws
// core::InputError located as "SOURCE: objects[1].group[0].mesh: ..." for
// a file that cannot be read or a generator that is refused (with an empty
// source, the error as the reader gave it: a scene of one input file).
// With a view, the teapot and surfaces that ask for a tolerance in pixels
// (meshing::TessellationOptions::image) are tessellated for it, each node on
// its own; without one they take their uniform grid (as for framing).
PlacedScene place(const Scene& scene, std::string_view source = "scene",
                  const visibility::View* view = nullptr);

// Whether place() wants the view for some object of the scene (a
// tessellation tolerance in pixels).
bool needs_view(const Scene& scene);

// A tolerance of `pixels` pixels in the view's image, for
// meshing::TessellationOptions::image (its placement left to the caller).
meshing::ImageTolerance image_tolerance(const visibility::View& view, double pixels);

// The composed world and what composing left out.
struct Composition {
  visibility::World world;
  std::size_t objects = 0;  // objects in the scene
  std::size_t objects_culled =
      0;  // skipped because their box (or their group's) is outside the view
};

// The world-space geometry of the placed scene: the meshes of the objects
// moved by their transforms into one polyhedron, object after object (normals
// by the inverse transpose; the faces of a mirrored object reversed so that
// they stay counter-clockwise seen from outside), the curves as polylines,
// the layers by name in order of first use. With a view, objects and whole
// groups whose box lies outside it (visibility::box_outside_view) are
// skipped, and curves are sampled within kCurveTolerancePx pixels of the
// image (without one, within 1e-4 of their extent). A single object without a
// transform shares its mesh.
Composition compose(const PlacedScene& placed, const visibility::View* view = nullptr);

// How far a curve's polyline may stray from the curve in the image, pixels.
constexpr double kCurveTolerancePx = 0.1;

// Both steps, without culling: the world of a scene built in a program.
visibility::World compose(const Scene& scene);

}  // namespace sightline::scene
