#include "visibility/world.h"

#include "meshing/mesh_stats.h"

#include <algorithm>

#include "core/input_error.h"
#include "visibility/intersection_lines.h"
#include "visibility/line_drawing.h"

namespace sightline::visibility {

namespace {

// The objects' iso-parameter edges that `lines` (the selected edges) does
// not hold yet, as EdgeKind::iso on the faces either side.
void append_iso_edges(const World& world, std::vector<WorldSegment>& lines) {
  if (!world.mesh || std::all_of(world.objects.begin(), world.objects.end(),
                                 [](const WorldObject& o) { return o.iso_edges.empty(); }))
    return;
  using Mesh = meshing::Polyhedron;
  const Mesh& mesh = *world.mesh;
  const auto vertices = static_cast<int>(mesh.n_vertices());
  auto edge_between = [&](int a, int b) -> Mesh::HalfedgeHandle {
    if (a < 0 || b < 0 || a >= vertices || b >= vertices) return Mesh::HalfedgeHandle();
    return mesh.find_halfedge(Mesh::VertexHandle(a), Mesh::VertexHandle(b));
  };
  std::vector<char> drawn(mesh.n_edges(), 0);
  for (const WorldSegment& s : lines) {
    const auto h = edge_between(s.vertex_a, s.vertex_b);
    if (h.is_valid()) drawn[mesh.edge_handle(h).idx()] = 1;
  }
  for (const WorldObject& o : world.objects)
    for (const auto& [a, b] : o.iso_edges) {
      const auto h = edge_between(a, b);
      if (!h.is_valid() || drawn[mesh.edge_handle(h).idx()]) continue;
      drawn[mesh.edge_handle(h).idx()] = 1;
      const auto opposite = mesh.opposite_halfedge_handle(h);
      WorldSegment s;
      s.a = meshing::to_glm(mesh.point(Mesh::VertexHandle(a)));
      s.b = meshing::to_glm(mesh.point(Mesh::VertexHandle(b)));
      s.kind = EdgeKind::iso;
      s.face0 = mesh.face_handle(h).idx();  // -1 on a boundary
      s.face1 = mesh.face_handle(opposite).idx();
      if (s.face0 < 0) std::swap(s.face0, s.face1);
      s.vertex_a = a;
      s.vertex_b = b;
      s.layer = o.layer;
      lines.push_back(s);
    }
}

}  // namespace

World borrow_world(const meshing::Polyhedron& mesh) {
  World world;
  // The aliasing constructor: a pointer to `mesh` that owns nothing.
  world.mesh = std::shared_ptr<const meshing::Polyhedron>(std::shared_ptr<void>(), &mesh);
  WorldObject object;
  object.end_face = static_cast<std::uint32_t>(mesh.n_faces());
  world.objects.push_back(object);
  return world;
}

void find_components(World& world) {
  int count = 0;
  world.face_components =
      std::make_shared<const std::vector<int>>(meshing::face_components(*world.mesh, &count));
  world.component_count = count;
}

namespace {

// The world's cache, locked, emptied first if it was made of another mesh.
std::pair<MeshCache&, std::unique_lock<std::mutex>> cache_of(const World& world) {
  MeshCache& cache = *world.cache;
  std::unique_lock<std::mutex> lock(cache.mutex);
  if (cache.mesh != world.mesh) {
    cache.faces.reset();
    cache.bvh.reset();
    cache.mesh = world.mesh;
  }
  return {cache, std::move(lock)};
}

}  // namespace

std::shared_ptr<const Bvh> shadow_hierarchy(const World& world, ShadeReport* report) {
  auto [cache, lock] = cache_of(world);
  if (!cache.bvh) cache.bvh = std::make_shared<const Bvh>(face_hierarchy(*world.mesh, report));
  return cache.bvh;
}

std::shared_ptr<const FaceTable> face_table(const World& world) {
  auto [cache, lock] = cache_of(world);
  if (!cache.faces) cache.faces = std::make_shared<const FaceTable>(face_table(*world.mesh));
  return cache.faces;
}

SceneOptions with_components(const World& world, SceneOptions options) {
  if (world.face_components && world.face_components->size() == world.mesh->n_faces()) {
    options.face_components = world.face_components.get();
    options.component_count = world.component_count;
  }
  return options;
}

int object_of_face(const World& world, int face) {
  if (face < 0) return -1;
  const auto f = static_cast<std::uint32_t>(face);
  const auto after =
      std::upper_bound(world.objects.begin(), world.objects.end(), f,
                       [](std::uint32_t x, const WorldObject& o) { return x < o.first_face; });
  if (after == world.objects.begin()) return -1;
  const auto it = std::prev(after);
  return f < it->end_face ? static_cast<int>(it - world.objects.begin()) : -1;
}

std::vector<MaterialRange> material_ranges(const World& world) {
  std::vector<MaterialRange> ranges;
  for (const WorldObject& o : world.objects) ranges.push_back({o.first_face, o.material});
  return ranges;
}

std::vector<WorldSegment> world_lines(const World& world, std::span<const Facing> facing,
                                      const EdgeSelectionOptions& options) {
  std::vector<WorldSegment> lines =
      world.mesh ? select_edges(*world.mesh, facing, options) : std::vector<WorldSegment>{};
  if (world.objects.size() > 1 || (!world.objects.empty() && world.objects[0].layer >= 0))
    for (WorldSegment& s : lines) {
      const int object = object_of_face(world, s.face0 >= 0 ? s.face0 : s.face1);
      s.layer = object >= 0 ? world.objects[object].layer : -1;
    }
  append_iso_edges(world, lines);
  for (const WorldPolyline& p : world.polylines) {
    const std::size_t first = lines.size();
    append_polyline_segments(p.points, EdgeKind::curve, lines);
    const int layer = p.object < world.objects.size() ? world.objects[p.object].layer : -1;
    for (std::size_t i = first; i < lines.size(); ++i) lines[i].layer = layer;
  }
  for (const WorldObject& o : world.objects) {
    if (!o.contours || !world.mesh) continue;
    std::vector<WorldSegment> contours;
    try {
      contours = contour_lines(*world.mesh, o.first_face, o.end_face, *o.contours);
    } catch (const core::InputError& e) {
      throw e.in(o.name);
    }
    for (WorldSegment& s : contours) s.layer = o.layer;
    lines.insert(lines.end(), contours.begin(), contours.end());
  }
  if (options.intersections && world.mesh) {
    for (WorldSegment& s : intersection_lines(*world.mesh)) {
      const int object = object_of_face(world, s.face0);
      s.layer = object >= 0 ? world.objects[object].layer : -1;
      lines.push_back(s);
    }
  }
  return lines;
}

}  // namespace sightline::visibility
