#pragma once

#include <cstdint>
#include <memory>
#include <mutex>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "meshing/polyhedron.h"
#include "meshing/tessellate_surface.h"
#include "visibility/contour_lines.h"
#include "visibility/edge_selection.h"
#include "visibility/face_table.h"
#include "visibility/shading.h"

namespace sightline::visibility {

// One object of a world: a name, the pen it is drawn with, the material it is
// shaded with, and its faces [first_face, end_face) in the world's mesh.
struct WorldObject {
  std::string name;
  int layer = -1;                          // index into World::layers; -1: layers by edge kind
  std::optional<Material> material;        // none: the shading options' material
  std::optional<ContourOptions> contours;  // contour lines of its faces, if any
  // Its edges along iso-parameter lines (vertex indices of the world's mesh),
  // drawn whichever way their faces turn.
  meshing::EdgeList iso_edges;
  std::uint32_t first_face = 0;
  std::uint32_t end_face = 0;
};

// A 3D polyline drawn through the world (a sampled curve, plotted data),
// belonging to an object (for its layer).
struct WorldPolyline {
  std::vector<glm::dvec3> points;
  std::uint32_t object = 0;
};

// What a world keeps of its mesh once made, for every later view, shared by
// its copies: the face table (face_table) and the hierarchy of its faces
// (shadow_hierarchy).
struct MeshCache {
  std::mutex mutex;
  std::shared_ptr<const meshing::Polyhedron> mesh;  // the mesh they were made of
  std::shared_ptr<const FaceTable> faces;
  std::shared_ptr<const Bvh> bvh;
};

// World-space geometry, what the visible-line algorithms and hidden-surface
// solvers draw: the faces of every object in one polyhedron, object after
// object (each face knows its object by its range), the polylines, and the
// names of the layers. Copies share the mesh.
struct World {
  std::shared_ptr<const meshing::Polyhedron> mesh;
  std::vector<WorldObject> objects;
  std::vector<WorldPolyline> polylines;
  std::vector<std::string> layers;
  // The mesh's connected components (meshing::face_components) once found:
  // the same from every eye, so that a world drawn or rendered again does
  // not look for them again (find_components).
  std::shared_ptr<const std::vector<int>> face_components;
  int component_count = 0;
  // The face table, made by the first image, and the hierarchy of the shadow
  // rays, built by the first image with shadows, kept for the next ones
  // (face_table, shadow_hierarchy).
  std::shared_ptr<MeshCache> cache = std::make_shared<MeshCache>();
};

// Finds the world mesh's connected components, for every later view.
void find_components(World& world);

// The hierarchy of the world mesh's faces (face_hierarchy) that shadow rays
// are cast through: built on the first call (its time added to
// report->shadow_build_ms) and kept, for the world and its copies, while
// their mesh stays the same. Thread-safe.
std::shared_ptr<const Bvh> shadow_hierarchy(const World& world, ShadeReport* report = nullptr);

// The world mesh's face table, made on the first call and kept as the
// hierarchy above is. Thread-safe.
std::shared_ptr<const FaceTable> face_table(const World& world);

// The options with the world's components, when known.
SceneOptions with_components(const World& world, SceneOptions options);

// A world of one object, the given mesh, which it borrows: the mesh must
// outlive the world and its copies.
World borrow_world(const meshing::Polyhedron& mesh);

// The object that face `face` belongs to (-1 for none).
int object_of_face(const World& world, int face);

// The objects' materials as ranges of faces, for shade().
std::vector<MaterialRange> material_ranges(const World& world);

// The lines of a hidden-line drawing of the world, each on its object's
// layer: the mesh edges that select_edges chooses, the objects' iso-parameter
// edges that it did not choose (EdgeKind::iso), the segments of the
// polylines (EdgeKind::curve), the contour lines of the objects that have
// them (EdgeKind::contour), and with `options.intersections` the lines where
// faces cross (EdgeKind::intersection, on the layer of the first face's
// object). Throws core::InputError, naming the object, as contour_lines
// does, and as intersection_lines does.
std::vector<WorldSegment> world_lines(const World& world, std::span<const Facing> facing,
                                      const EdgeSelectionOptions& options = {});

}  // namespace sightline::visibility
