// Contour lines of a polyhedral surface: for each fan triangle of each face
// and each level z = base + k h between its lowest and highest corner,
//   1. classify the corners as below (z < level) or above (z >= level): a
//      corner at the level counts as above (Simulation of Simplicity's rule,
//      Edelsbrunner and Muecke 1990), so no level passes through a corner;
//   2. a triangle with corners on both sides has exactly two edges with one
//      corner on each side; the level crosses each at the point interpolated
//      from its lower corner (the corner itself when it lies at the level);
//   3. the piece between the two points lies on the face.
// Pieces of neighbouring triangles meet at the same points (bit for bit), so
// the output's chaining joins them into polylines.
#include "visibility/contour_lines.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "core/input_error.h"
#include "core/memory_budget.h"

namespace sightline::visibility {

namespace {

// The point at `level` on the edge from `below` (z < level) to `above`
// (z >= level).
glm::dvec3 level_point(const glm::dvec3& below, const glm::dvec3& above, double level) {
  if (above.z == level) return above;
  const double t = (level - below.z) / (above.z - below.z);
  return below + t * (above - below);
}

}  // namespace

std::vector<WorldSegment> contour_lines(const meshing::Polyhedron& mesh, std::uint32_t first_face,
                                        std::uint32_t end_face, const ContourOptions& options) {
  const double h = options.interval, base = options.base;
  if (!(h > 0.0) || !std::isfinite(h) || !std::isfinite(base)) {
    throw core::InputError("contours: interval " + core::format_number(h) + " and base " +
                           core::format_number(base) +
                           ": the interval must be positive and both finite");
  }
  end_face = std::min<std::uint32_t>(end_face, static_cast<std::uint32_t>(mesh.n_faces()));
  double lo = INFINITY, hi = -INFINITY;
  for (std::uint32_t f = first_face; f < end_face; ++f)
    for (auto v : mesh.fv_range(meshing::Polyhedron::FaceHandle(static_cast<int>(f)))) {
      lo = std::min(lo, mesh.point(v)[2]);
      hi = std::max(hi, mesh.point(v)[2]);
    }
  std::vector<WorldSegment> out;
  if (!(lo <= hi)) return out;
  if ((hi - lo) / h > kMaxContourLevels) {
    throw core::InputError("contours: interval " + core::format_number(h) + " gives " +
                           core::format_number(std::floor((hi - lo) / h)) +
                           " levels over the heights " + core::format_number(lo) + " to " +
                           core::format_number(hi) + "; at most " +
                           core::format_number(kMaxContourLevels) + " are drawn");
  }
  // The pieces there will be, at most: the levels each face spans.
  double pieces = 0.0;
  for (std::uint32_t f = first_face; f < end_face; ++f) {
    const auto face = meshing::Polyhedron::FaceHandle(static_cast<int>(f));
    double zmin = INFINITY, zmax = -INFINITY;
    for (auto v : mesh.fv_range(face)) {
      zmin = std::min(zmin, mesh.point(v)[2]);
      zmax = std::max(zmax, mesh.point(v)[2]);
    }
    pieces += double(mesh.valence(face) - 2) *
              (std::floor((zmax - base) / h) - std::floor((zmin - base) / h) + 1.0);
  }
  if (pieces > kMaxContourPieces) {
    throw core::InputError("contours: interval " + core::format_number(h) + " would cross the " +
                           std::to_string(end_face - first_face) + " faces about " +
                           core::format_number(std::round(pieces)) + " times; at most " +
                           core::format_number(kMaxContourPieces) + " pieces are drawn");
  }
  core::check_memory("contours every " + core::format_number(h) + ": up to " +
                         core::format_number(pieces) + " pieces",
                     pieces * sizeof(WorldSegment));
  out.reserve(static_cast<std::size_t>(std::min(pieces, 1e8)));
  std::vector<glm::dvec3> corners;
  for (std::uint32_t f = first_face; f < end_face; ++f) {
    corners.clear();
    for (auto v : mesh.fv_range(meshing::Polyhedron::FaceHandle(static_cast<int>(f))))
      corners.push_back(meshing::to_glm(mesh.point(v)));
    for (std::size_t i = 1; i + 1 < corners.size(); ++i) {
      const glm::dvec3 p[3] = {corners[0], corners[i], corners[i + 1]};
      const double zmin = std::min({p[0].z, p[1].z, p[2].z});
      const double zmax = std::max({p[0].z, p[1].z, p[2].z});
      // The levels with a corner below (z < level) and one above (z >= level).
      for (double k = std::floor((zmin - base) / h); base + k * h <= zmax; ++k) {
        const double level = base + k * h;
        if (!(level > zmin)) continue;
        // 1.-2. The two edges with a corner on each side.
        glm::dvec3 ends[2];
        int found = 0;
        for (int e = 0; e < 3; ++e) {
          const glm::dvec3 &u = p[e], &w = p[(e + 1) % 3];
          const bool u_above = u.z >= level, w_above = w.z >= level;
          if (u_above == w_above) continue;
          if (found < 2)
            ends[found] = u_above ? level_point(w, u, level) : level_point(u, w, level);
          ++found;
        }
        // 3. The piece (none when both points are one corner).
        if (found == 2 && ends[0] != ends[1])
          out.push_back({ends[0], ends[1], EdgeKind::contour, static_cast<int>(f), -1});
      }
    }
  }
  return out;
}

}  // namespace sightline::visibility
