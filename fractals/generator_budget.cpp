#include "fractals/generator_budget.h"

#include <algorithm>
#include <cmath>
#include <vector>

#include "core/memory_budget.h"
#include "fractals/koch.h"
#include "fractals/sierpinski.h"

namespace sightline::fractals {

namespace {

double power(double base, int depth) {
  return std::pow(base, std::max(depth, 0));
}

}  // namespace

meshing::Polyhedron budgeted_gasket(int depth, const std::string& what) {
  const double triangles = power(3.0, depth);
  core::check_memory(what, meshing::mesh_bytes(3 * triangles, triangles));
  return sierpinski_gasket_mesh(depth);
}

meshing::Polyhedron budgeted_tetrahedron(int depth, const std::string& what) {
  const double count = power(4.0, depth);
  core::check_memory(what, meshing::mesh_bytes(4 * count, 4 * count));
  return sierpinski_tetrahedron(depth);
}

meshing::Polyhedron budgeted_snowflake(int depth, const std::string& what) {
  core::check_memory(what, koch_bytes(depth));
  const auto points = koch_snowflake(depth);
  meshing::Polyhedron mesh;
  std::vector<meshing::Polyhedron::VertexHandle> face;
  for (const auto& p : points) face.push_back(mesh.add_vertex({p.x, p.y, 0.0}));
  mesh.add_face(face);
  mesh.update_normals();
  return mesh;
}

meshing::Polyhedron budgeted_tree(const TreeOptions& options, const std::string& what) {
  const double branches = tree_branch_count(options);
  core::check_memory(
      what, meshing::mesh_bytes(2.0 * options.sides * branches, (options.sides + 2.0) * branches));
  return fractal_tree(options);
}

double gasket_figure_bytes(int depth) {
  return 200.0 * power(3.0, depth);
}

double koch_bytes(int depth) {
  return 120.0 * 3.0 * power(4.0, depth);
}

double clouds_bytes(int width, int height) {
  return 24.0 * width * height;
}

double escape_time_bytes(int width, int height) {
  return 32.0 * width * height;
}

double point_set_bytes(double points) {
  return 16.0 * points;
}

double ifs_deterministic_bytes(std::size_t maps, int depth) {
  return 32.0 * power(double(maps), depth);
}

}  // namespace sightline::fractals
