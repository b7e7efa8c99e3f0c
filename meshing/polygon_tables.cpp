#include "meshing/polygon_tables.h"

#include <cstdio>

namespace sightline::meshing {

PolygonTables polygon_tables(const Polyhedron& mesh) {
  PolygonTables t;
  for (auto v : mesh.vertices()) t.vertices.push_back(to_glm(mesh.point(v)));
  for (auto e : mesh.edges()) {
    const int a = e.v0().idx(), b = e.v1().idx();
    t.edges.push_back({std::min(a, b), std::max(a, b)});
  }
  for (auto f : mesh.faces()) {
    std::vector<int> edges;
    std::vector<glm::dvec3> polygon;
    for (auto h : f.halfedges()) {
      edges.push_back(h.edge().idx());
      polygon.push_back(to_glm(mesh.point(h.from())));
    }
    t.polygons.push_back(std::move(edges));
    t.planes.push_back(newell_plane(polygon));
  }
  return t;
}

std::string format_tables(const PolygonTables& t) {
  std::string out;
  char buffer[160];
  out += "# vertex table: V x y z\n";
  for (std::size_t i = 0; i < t.vertices.size(); ++i) {
    std::snprintf(buffer, sizeof buffer, "V%zu %.17g %.17g %.17g\n", i, t.vertices[i].x,
                  t.vertices[i].y, t.vertices[i].z);
    out += buffer;
  }
  out += "# edge table: E V1 V2\n";
  for (std::size_t i = 0; i < t.edges.size(); ++i) {
    out += "E" + std::to_string(i) + " V" + std::to_string(t.edges[i][0]) + " V" +
           std::to_string(t.edges[i][1]) + "\n";
  }
  out += "# polygon-surface table: S E1 E2 ... (counter-clockwise)\n";
  for (std::size_t i = 0; i < t.polygons.size(); ++i) {
    out += "S" + std::to_string(i);
    for (int e : t.polygons[i]) out += " E" + std::to_string(e);
    out += "\n";
  }
  out += "# plane equations: P A B C D (A x + B y + C z + D = 0, (A, B, C) outward)\n";
  for (std::size_t i = 0; i < t.planes.size(); ++i) {
    std::snprintf(buffer, sizeof buffer, "P%zu %.17g %.17g %.17g %.17g\n", i, t.planes[i].a,
                  t.planes[i].b, t.planes[i].c, t.planes[i].d);
    out += buffer;
  }
  return out;
}

}  // namespace sightline::meshing
