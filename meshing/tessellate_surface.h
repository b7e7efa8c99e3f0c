#pragma once

#include <array>
#include <span>
#include <vector>

#include "curves/bezier_patch.h"
#include "curves/bspline_surface.h"
#include "meshing/polyhedron.h"
#include "meshing/weld.h"

namespace sightline::meshing {

// A chordal tolerance given in pixels of an image: converted for each patch
// into the surface's units by the size of a pixel at the patch's nearest
// depth (the nearest of its control points, whose hull holds the patch),
// halved for the magnification off the view axis, and divided by the
// placement's largest stretch. The view is given by plain numbers, so that
// meshing needs no camera.
struct ImageTolerance {
  double pixels = 0.0;  // > 0: the tolerance, in pixels
  glm::dvec3 eye{0.0};
  glm::dvec3 forward{0.0, 0.0, -1.0};  // unit view direction
  // A pixel's size at depth 1 (perspective: 2 tan(fov / 2) / height), or 0
  // for an orthographic view, whose pixels are `pixel` wide at every depth.
  double pixel_per_depth = 0.0;
  double pixel = 0.0;
  double near = 1e-6;        // depths are taken as at least this
  glm::dmat4 to_world{1.0};  // the surface's placement in the view's world
};

// The tolerance in the surface's own units for points (in its own
// coordinates) whose nearest one to the eye decides: see ImageTolerance.
double surface_tolerance(const ImageTolerance& image, std::span<const glm::dvec3> points);

// The most iso-parameter cells along u or v of one patch.
constexpr int kMaxIsoCells = 256;

struct TessellationOptions {
  // Uniform: grid_u x grid_v cells per Bezier patch, or per knot span of a
  // B-spline surface (so that every knot lies on a grid line).
  int grid_u = 8;
  int grid_v = 8;
  // Adaptive when > 0: the chordal tolerance in model units. Each patch gets
  // the fewest cells whose bilinear facets are within it, and then more until
  // neighbouring vertex normals differ by at most max_angle degrees. For
  // Bezier patches the cells come from a bound (cells_for_tolerance) that
  // guarantees the tolerance for polynomial patches; for B-spline surfaces
  // (often rational, as revolutions are) they are refined until the error
  // measured at each cell's centre and edge midpoints is within it.
  double tolerance = 0.0;
  double max_angle = 15.0;
  // Adaptive to a tolerance in the image when image.pixels > 0 (instead of
  // `tolerance`), patch by patch (a B-spline surface by its nearest point).
  ImageTolerance image;
  // Iso-parameter lines (0: none): each patch, or each knot span of a
  // B-spline surface, is divided into iso_u x iso_v parameter cells whose
  // borders are edges of the mesh (TessellationReport::iso_edges); the grid's
  // cells are rounded up to multiples of them. At most kMaxIsoCells.
  int iso_u = 0;
  int iso_v = 0;
  // Split every quad along its shorter diagonal.
  bool triangles = false;
  // The most faces a tessellation may make (about 400 bytes each while it is
  // built); more throws core::InputError before any surface is sampled.
  std::size_t max_faces = 10'000'000;
};

// Edges of a mesh as pairs of vertex indices.
using EdgeList = std::vector<std::array<int, 2>>;

// What tessellation did.
struct TessellationReport {
  WeldReport weld;
  int samples = 0;                        // surface evaluations
  std::vector<double> grid_u, grid_v;     // a B-spline surface's grid lines
  std::vector<std::array<int, 2>> cells;  // per Bezier patch: its cells along u and v
  // With iso-parameter lines: the edges along them, as pairs of vertex
  // indices of the mesh, each edge once.
  EdgeList iso_edges;
};

// A polyhedron of the patches, which may share boundaries (as the teapot's do):
// shared boundary vertices are welded into one, so the mesh has no cracks; in
// adaptive mode patches that share a boundary share its number of cells.
// Vertex normals are the surfaces' own; faces are counter-clockwise seen from
// outside (orientation made consistent, then outward by signed volume).
Polyhedron tessellate(std::span<const curves::BezierPatch> patches,
                      const TessellationOptions& options = {},
                      TessellationReport* report = nullptr);
Polyhedron tessellate(const curves::BSplineSurface& surface,
                      const TessellationOptions& options = {},
                      TessellationReport* report = nullptr);

// The number of cells along u and v that keep the bilinear facets of a
// polynomial patch within `tolerance` of it: with M_uu = m(m-1) max|D2_u p|,
// M_vv = n(n-1) max|D2_v p|, M_uv = m n max|D_u D_v p| over the control net,
// the error is at most (M_uu h_u^2 + 2 M_uv h_u h_v + M_vv h_v^2) / 8 (Filip,
// Magedson and Markot 1986), met by n_u^2 >= (M_uu + M_uv) / (4 tol) and
// n_v^2 >= (M_vv + M_uv) / (4 tol).
std::pair<int, int> cells_for_tolerance(const curves::BezierPatch& patch, double tolerance);

}  // namespace sightline::meshing
