#pragma once

#include <array>
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "meshing/plane_equation.h"
#include "meshing/polyhedron.h"

namespace sightline::meshing {

// The classic geometric tables of a polyhedron (Hearn and Baker, Computer
// Graphics, "Polygon tables"): a vertex table of coordinates, an edge table of
// vertex-index pairs, and a polygon-surface table listing each polygon's
// edges, in order around the polygon; plus each polygon's plane equation.
struct PolygonTables {
  std::vector<glm::dvec3> vertices;        // V_k
  std::vector<std::array<int, 2>> edges;   // E_k = (V_i, V_j), i < j
  std::vector<std::vector<int>> polygons;  // S_k = (E_a, E_b, ...) counter-clockwise
  std::vector<Plane> planes;               // A x + B y + C z + D = 0 of each S_k
};

PolygonTables polygon_tables(const Polyhedron& mesh);

// The tables as text, one entry a line ("V0 x y z", "E0 V1 V2", "S0 E0 E1 E2",
// "P0 A B C D"), 17 significant digits.
std::string format_tables(const PolygonTables& tables);

}  // namespace sightline::meshing
