#include "visibility/world.h"

#include <algorithm>

#include "core/input_error.h"
#include "visibility/line_drawing.h"

namespace sightline::visibility {

World borrow_world(const meshing::Polyhedron& mesh) {
  World world;
  // The aliasing constructor: a pointer to `mesh` that owns nothing.
  world.mesh = std::shared_ptr<const meshing::Polyhedron>(std::shared_ptr<void>(), &mesh);
  WorldObject object;
  object.end_face = static_cast<std::uint32_t>(mesh.n_faces());
  world.objects.push_back(object);
  return world;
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
  return lines;
}

}  // namespace sightline::visibility
