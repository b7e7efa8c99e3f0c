// Composing a scene: the tree of nodes placed in the world (a transform per
// object, boxes per node), then the objects the view can show merged into one
// world-space polyhedron for the visible-line algorithms and the solvers.
//   1. place: each node's transform composed with its ancestors'; each
//      object's geometry read or generated once per distinct source (files,
//      glTF models, the teapot), its world box around its moved points;
//      groups' boxes around their children's.
//   2. compose: the tree walked with the view; a node whose box lies outside
//      the view is skipped with everything in it (Clark's hierarchy).
//   3. The objects kept are merged into one mesh: vertices moved, normals by
//      the inverse transpose, faces reversed under a mirroring transform.
#include "scene/compose.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <stdexcept>
#include <type_traits>
#include <variant>

#include "core/input_error.h"
#include "core/memory_budget.h"
#include "curves/sampling.h"
#include "fractals/generator_budget.h"
#include "meshing/mesh_file.h"
#include "meshing/teapot.h"
#include "scene/gltf_file.h"
#include "scene/load_mesh.h"
#include "visibility/view_culling.h"

namespace sightline::scene {

namespace {

using core::InputError;

// A curve of a curve file as a 3D polyline within `relative` of its control
// points' extent (2D curves in the plane z = 0).
std::vector<glm::dvec3> sample_curve(const CurveEntry& entry, double relative) {
  std::vector<glm::dvec3> out;
  std::visit(
      [&](const auto& curve) {
        core::Box3 box;
        for (const auto& p : curve.points()) {
          glm::dvec3 q(0.0);
          for (int k = 0; k < static_cast<int>(p.length()); ++k) q[k] = p[k];
          box.add(q);
        }
        const double tolerance = std::max(relative * glm::length(box.extent()), 1e-12);
        for (const auto& s : curves::sample_adaptive(curve, tolerance)) {
          glm::dvec3 p(0.0);
          for (int k = 0; k < static_cast<int>(s.point.length()); ++k) p[k] = s.point[k];
          out.push_back(p);
        }
      },
      entry.curve);
  return out;
}

}  // namespace

meshing::ImageTolerance image_tolerance(const visibility::View& view, double pixels) {
  const visibility::Camera& camera = view.camera;
  meshing::ImageTolerance image;
  image.pixels = pixels;
  image.eye = camera.eye;
  image.forward = view.forward;
  image.near = view.near;
  if (camera.projection == visibility::Projection::orthographic)
    image.pixel = camera.ortho_height / camera.height;
  else
    image.pixel_per_depth = 2.0 * std::tan(0.5 * glm::radians(camera.fov)) / camera.height;
  return image;
}

namespace {

// The curves of an object sampled within `pixels` of the view's image: the
// tolerance of image_tolerance for each curve's control points (whose hull
// holds it) in its own units, never finer than 1e-6 of their extent (a curve
// passing by the eye would otherwise be cut into millions of pieces).
std::vector<std::vector<glm::dvec3>> sample_for_view(const PlacedObject& o,
                                                     const visibility::View& view, double pixels) {
  meshing::ImageTolerance image = image_tolerance(view, pixels);
  image.to_world = o.to_world;
  std::vector<std::vector<glm::dvec3>> lines;
  for (const CurveEntry& entry : o.curves) {
    auto& line = lines.emplace_back();
    std::visit(
        [&](const auto& curve) {
          std::vector<glm::dvec3> points;
          core::Box3 box;
          for (const auto& p : curve.points()) {
            glm::dvec3 q(0.0);
            for (int k = 0; k < static_cast<int>(p.length()); ++k) q[k] = p[k];
            points.push_back(q);
            box.add(q);
          }
          const double tolerance = std::max(
              {meshing::surface_tolerance(image, points), 1e-6 * glm::length(box.extent()), 1e-12});
          for (const auto& s : curves::sample_adaptive(curve, tolerance)) {
            glm::dvec3 p(0.0);
            for (int k = 0; k < static_cast<int>(s.point.length()); ++k) p[k] = s.point[k];
            line.push_back(glm::dvec3(o.to_world * glm::dvec4(p, 1.0)));
          }
        },
        entry.curve);
  }
  return lines;
}

// The key of a tessellation's cache: its options, and for one made for the
// view, the node it was made for.
std::string tessellation_key(const meshing::TessellationOptions& t, const std::string& path) {
  return (t.image.pixels > 0.0 ? path + " for the view " : std::string()) +
         std::to_string(t.grid_u) + "x" + std::to_string(t.grid_v) + " tol " +
         core::format_number(t.tolerance) + " angle " + core::format_number(t.max_angle) + " iso " +
         std::to_string(t.iso_u) + "x" + std::to_string(t.iso_v) +
         (t.triangles ? " triangles" : "");
}

// A new mesh made by `make` in place (OpenMesh meshes have no move
// constructor: make_shared would copy it).
template <class Make>
std::shared_ptr<const meshing::Polyhedron> built(Make make) {
  return std::shared_ptr<const meshing::Polyhedron>(new meshing::Polyhedron(make()));
}

bool is_identity(const glm::dmat4& m) {
  return m == glm::dmat4(1.0);
}

// The box around the mesh's points moved into the world: as tight as the
// merged mesh's own box, so that a scene frames as its merged mesh would.
core::Box3 world_box(const meshing::Polyhedron& mesh, const glm::dmat4& to_world) {
  if (is_identity(to_world)) return meshing::bounding_box(mesh);
  core::Box3 box;
  for (auto v : mesh.vertices())
    box.add(glm::dvec3(to_world * glm::dvec4(meshing::to_glm(mesh.point(v)), 1.0)));
  return box;
}

// Step 1.
class Placer {
 public:
  Placer(std::string_view source, const visibility::View* view, PlacedScene& out)
      : source_(source), view_(view), out_(out) {}

  PlacedNode place(const Node& node, const std::string& path, const glm::dmat4& parent,
                   const std::optional<visibility::Material>& material,
                   const std::optional<std::string>& layer,
                   const std::optional<visibility::ContourOptions>& contours) {
    const glm::dmat4 to_world = parent * node.transform;
    const auto own_material = node.material ? node.material : material;
    const auto own_layer = node.layer ? node.layer : layer;
    const auto own_contours = node.contours ? node.contours : contours;
    PlacedNode placed;
    if (const auto* gltf = std::get_if<GltfFile>(&node.content)) {
      // The model's hierarchy as a group in the node's place.
      // A model named by many nodes is read once; its meshes are shared.
      Node model = node;
      auto& nodes = gltf_cache_[gltf->path.string()];
      if (!nodes) try {
          nodes = std::make_shared<const std::vector<Node>>(read_gltf(gltf->path).objects);
        } catch (const core::InputError& e) {
          if (source_.empty()) throw;
          throw e.in(std::string(source_) + ": " + path + ".gltf");
        }
      model.content = Group{*nodes};
      return place(model, path, parent, material, layer, contours);
    }
    if (const auto* group = std::get_if<Group>(&node.content)) {
      for (std::size_t i = 0; i < group->children.size(); ++i) {
        placed.children.push_back(place(group->children[i],
                                        path + ".group[" + std::to_string(i) + "]", to_world,
                                        own_material, own_layer, own_contours));
        placed.box.add(placed.children.back().box);
      }
      return placed;
    }
    PlacedObject object;
    object.name = node.name.empty() ? path : node.name;
    object.layer = own_layer;
    object.material = own_material;
    object.contours = own_contours;
    object.to_world = to_world;
    const std::string at = path + "." + content_name(node.content);
    try {
      if (const auto* curves = std::get_if<Curves>(&node.content)) {
        object.curves = curves->file.empty() ? curves->curves : read_curve_file(curves->file);
        for (const CurveEntry& entry : object.curves) {
          auto& line = object.polylines.emplace_back();
          for (const glm::dvec3& p : sample_curve(entry, curves->tolerance)) {
            line.push_back(glm::dvec3(to_world * glm::dvec4(p, 1.0)));
            object.box.add(line.back());
          }
        }
      } else if (const auto* polylines = std::get_if<Polylines>(&node.content)) {
        for (const auto& given : polylines->lines) {
          auto& line = object.polylines.emplace_back();
          for (const glm::dvec3& p : given) {
            line.push_back(glm::dvec3(to_world * glm::dvec4(p, 1.0)));
            object.box.add(line.back());
          }
        }
      } else {
        Geometry geometry = geometry_of(for_view(node.content, to_world), path);
        object.mesh = std::move(geometry.mesh);
        object.iso_edges = std::move(geometry.iso_edges);
        object.box = world_box(*object.mesh, to_world);
      }
    } catch (const core::InputError& e) {
      if (source_.empty()) throw;
      throw e.in(std::string(source_) + ": " + at);
    }
    placed.box = object.box;
    placed.object = static_cast<int>(out_.objects.size());
    out_.objects.push_back(std::move(object));
    return placed;
  }

 private:
  // A mesh and the edges of its iso-parameter lines (empty for none).
  struct Geometry {
    std::shared_ptr<const meshing::Polyhedron> mesh;
    std::shared_ptr<const meshing::EdgeList> iso_edges;
  };

  // The geometry cached under `key`, made by `make` (which returns a new
  // Polyhedron, built in place: OpenMesh meshes have no move constructor,
  // and fills the edge list) the first time.
  template <class Make>
  Geometry shared(const std::string& key, Make make) {
    auto& slot = cache_[key];
    if (!slot.mesh) {
      auto edges = std::make_shared<meshing::EdgeList>();
      slot.mesh.reset(make(*edges));
      slot.iso_edges = std::move(edges);
    }
    return slot;
  }

  // The content with a tolerance in pixels (TessellationOptions::image)
  // converted for the view and the placement, or without one when there is
  // no view (the uniform grid, for framing).
  Content for_view(Content content, const glm::dmat4& to_world) const {
    auto convert = [&](meshing::TessellationOptions& t) {
      if (!(t.image.pixels > 0.0)) return;
      if (!view_) {
        t.image.pixels = 0.0;
        return;
      }
      t.image = image_tolerance(*view_, t.image.pixels);
      t.image.to_world = to_world;
    };
    if (auto* t = std::get_if<Teapot>(&content)) convert(t->tessellation);
    if (auto* s = std::get_if<Surfaces>(&content)) convert(s->tessellation);
    return content;
  }

  // The geometry of a content other than curves and groups, shared where the
  // same source was met before (tessellated for the view: by the node at
  // `path` alone).
  Geometry geometry_of(const Content& content, const std::string& path) {
    const std::string what = "the " + content_name(content);
    auto mesh_only = [](std::shared_ptr<const meshing::Polyhedron> mesh) {
      return Geometry{std::move(mesh), nullptr};
    };
    return std::visit(
        [&](const auto& c) -> Geometry {
          using T = std::decay_t<decltype(c)>;
          if constexpr (std::is_same_v<T, MeshData>) {
            return mesh_only(c.mesh);
          } else if constexpr (std::is_same_v<T, MeshFile>) {
            return shared("mesh " + c.path.string(), [&](meshing::EdgeList&) {
              ++out_.meshes_read;
              return new meshing::Polyhedron(meshing::read_mesh(c.path));
            });
          } else if constexpr (std::is_same_v<T, Teapot>) {
            return shared("teapot " + tessellation_key(c.tessellation, path),
                          [&](meshing::EdgeList& iso) {
                            meshing::TessellationReport report;
                            auto* mesh = new meshing::Polyhedron(
                                meshing::tessellate(meshing::teapot(), c.tessellation, &report));
                            iso = std::move(report.iso_edges);
                            return mesh;
                          });
          } else if constexpr (std::is_same_v<T, Surfaces>) {
            if (!c.file.empty())
              return shared(
                  "surface " + c.file.string() + " " + tessellation_key(c.tessellation, path),
                  [&](meshing::EdgeList& iso) {
                    return new meshing::Polyhedron(surface_file_mesh(c.file, c.tessellation, &iso));
                  });
            auto iso = std::make_shared<meshing::EdgeList>();
            auto mesh =
                built([&] { return tessellate_surfaces(c.surfaces, c.tessellation, iso.get()); });
            return Geometry{std::move(mesh), std::move(iso)};
          } else if constexpr (std::is_same_v<T, Terrain>) {
            return mesh_only(built([&] { return fractals::terrain_mesh(c.options, what); }));
          } else if constexpr (std::is_same_v<T, Heightfield>) {
            return mesh_only(built([&] { return heightfield_file_mesh(c.path, c.placement); }));
          } else if constexpr (std::is_same_v<T, Tree>) {
            return mesh_only(built([&] { return fractals::budgeted_tree(c.options, what); }));
          } else if constexpr (std::is_same_v<T, SierpinskiTetrahedron>) {
            return mesh_only(built([&] { return fractals::budgeted_tetrahedron(c.depth, what); }));
          } else if constexpr (std::is_same_v<T, SierpinskiGasket>) {
            return mesh_only(built([&] { return fractals::budgeted_gasket(c.depth, what); }));
          } else if constexpr (std::is_same_v<T, Snowflake>) {
            return mesh_only(built([&] { return fractals::budgeted_snowflake(c.depth, what); }));
          } else {
            throw std::logic_error("geometry_of: curves, polylines and groups have no mesh");
          }
        },
        content);
  }

  std::string_view source_;
  const visibility::View* view_;
  PlacedScene& out_;
  std::map<std::string, Geometry> cache_;
  std::map<std::string, std::shared_ptr<const std::vector<Node>>> gltf_cache_;
};

// Step 3: `object`'s faces appended to `mesh`, moved into the world.
void append_moved(meshing::Polyhedron& mesh, const PlacedObject& object) {
  const meshing::Polyhedron& source = *object.mesh;
  const glm::dmat4& m = object.to_world;
  const glm::dmat3 normal_matrix = glm::transpose(glm::inverse(glm::dmat3(m)));
  const bool mirrored = glm::determinant(glm::dmat3(m)) < 0.0;
  const int first = static_cast<int>(mesh.n_vertices());
  for (auto v : source.vertices()) {
    const auto w = mesh.add_vertex(
        meshing::to_openmesh(glm::dvec3(m * glm::dvec4(meshing::to_glm(source.point(v)), 1.0))));
    const glm::dvec3 n = normal_matrix * meshing::to_glm(source.normal(v));
    const double length = glm::length(n);
    mesh.set_normal(w, meshing::to_openmesh(length > 0.0 ? n / length : glm::dvec3(0.0)));
  }
  std::vector<meshing::Polyhedron::VertexHandle> face;
  for (auto f : source.faces()) {
    face.clear();
    for (auto v : f.vertices()) face.push_back(mesh.vertex_handle(first + v.idx()));
    if (mirrored) std::reverse(face.begin(), face.end());
    if (!mesh.add_face(face).is_valid())
      throw std::logic_error("compose: a face of " + object.name + " could not be copied");
  }
}

// Step 2: the objects of the tree that the view may show, in order.
void kept_objects(const PlacedNode& node, const visibility::View* view, std::vector<int>& kept,
                  std::size_t& culled) {
  auto count = [](const PlacedNode& n, auto& self) -> std::size_t {
    if (n.object >= 0) return 1;
    std::size_t total = 0;
    for (const auto& c : n.children) total += self(c, self);
    return total;
  };
  if (view && visibility::box_outside_view(node.box, *view)) {
    culled += count(node, count);
    return;
  }
  if (node.object >= 0) {
    kept.push_back(node.object);
    return;
  }
  for (const auto& c : node.children) kept_objects(c, view, kept, culled);
}

}  // namespace

std::string content_name(const Content& content) {
  return std::visit(
      [](const auto& c) -> std::string {
        using T = std::decay_t<decltype(c)>;
        if constexpr (std::is_same_v<T, MeshFile>) return "mesh";
        if constexpr (std::is_same_v<T, MeshData>) return "mesh";
        if constexpr (std::is_same_v<T, GltfFile>) return "gltf";
        if constexpr (std::is_same_v<T, Teapot>) return "teapot";
        if constexpr (std::is_same_v<T, Surfaces>) return "surface";
        if constexpr (std::is_same_v<T, Curves>) return "curves";
        if constexpr (std::is_same_v<T, Polylines>) return "polylines";
        if constexpr (std::is_same_v<T, Terrain>) return "terrain";
        if constexpr (std::is_same_v<T, Heightfield>) return "heightfield";
        if constexpr (std::is_same_v<T, Tree>) return "tree";
        if constexpr (std::is_same_v<T, SierpinskiTetrahedron>) return "sierpinski-tetrahedron";
        if constexpr (std::is_same_v<T, SierpinskiGasket>) return "sierpinski";
        if constexpr (std::is_same_v<T, Snowflake>) return "snowflake";
        return "group";
      },
      content);
}

PlacedScene place(const Scene& scene, std::string_view source, const visibility::View* view) {
  PlacedScene out;
  Placer placer(source, view, out);
  for (std::size_t i = 0; i < scene.objects.size(); ++i) {
    out.roots.push_back(placer.place(scene.objects[i], "objects[" + std::to_string(i) + "]",
                                     glm::dmat4(1.0), std::nullopt, std::nullopt, std::nullopt));
    out.box.add(out.roots.back().box);
  }
  return out;
}

bool needs_view(const Scene& scene) {
  auto any = [](const std::vector<Node>& nodes, auto& self) -> bool {
    for (const Node& n : nodes) {
      if (const auto* t = std::get_if<Teapot>(&n.content); t && t->tessellation.image.pixels > 0)
        return true;
      if (const auto* s = std::get_if<Surfaces>(&n.content); s && s->tessellation.image.pixels > 0)
        return true;
      if (const auto* g = std::get_if<Group>(&n.content); g && self(g->children, self)) return true;
    }
    return false;
  };
  return any(scene.objects, any);
}

Composition compose(const PlacedScene& placed, const visibility::View* view) {
  Composition c;
  c.objects = placed.objects.size();
  std::vector<int> kept;
  for (const PlacedNode& root : placed.roots) kept_objects(root, view, kept, c.objects_culled);

  visibility::World& world = c.world;
  std::map<std::string, int> layer_index;
  std::vector<const PlacedObject*> with_mesh;
  for (int i : kept)
    if (placed.objects[i].mesh) with_mesh.push_back(&placed.objects[i]);
  // A single mesh in place is shared, not copied.
  const bool share = with_mesh.size() == 1 && is_identity(with_mesh[0]->to_world);
  if (!share) {
    // Instances share their meshes until here: the merged copy is held to
    // the memory budget before it is made.
    double vertices = 0.0, faces = 0.0;
    for (const PlacedObject* o : with_mesh) {
      vertices += double(o->mesh->n_vertices());
      faces += double(o->mesh->n_faces());
    }
    core::check_memory("the composed scene (" + std::to_string(with_mesh.size()) + " objects)",
                       meshing::mesh_bytes(vertices, faces));
  }
  auto mesh = share ? nullptr : std::make_shared<meshing::Polyhedron>();
  if (mesh) {
    std::size_t vertices = 0, edges = 0, faces = 0;
    for (const PlacedObject* o : with_mesh) {
      vertices += o->mesh->n_vertices();
      edges += o->mesh->n_edges();
      faces += o->mesh->n_faces();
    }
    meshing::reserve_polyhedron(*mesh, vertices, edges, faces);
  }
  std::uint32_t faces = 0;
  for (int i : kept) {
    const PlacedObject& o = placed.objects[i];
    visibility::WorldObject w;
    w.name = o.name;
    w.material = o.material;
    w.contours = o.contours;
    if (o.layer) {
      auto [it, inserted] = layer_index.emplace(*o.layer, static_cast<int>(world.layers.size()));
      if (inserted) world.layers.push_back(*o.layer);
      w.layer = it->second;
    }
    w.first_face = faces;
    if (o.mesh) {
      const auto first = static_cast<int>(mesh ? mesh->n_vertices() : 0);
      if (mesh) append_moved(*mesh, o);
      faces += static_cast<std::uint32_t>(o.mesh->n_faces());
      if (o.iso_edges)
        for (const auto& [a, b] : *o.iso_edges) w.iso_edges.push_back({first + a, first + b});
    }
    w.end_face = faces;
    const auto index = static_cast<std::uint32_t>(world.objects.size());
    const auto lines =
        view && !o.curves.empty() ? sample_for_view(o, *view, kCurveTolerancePx) : o.polylines;
    for (const auto& line : lines) world.polylines.push_back({line, index});
    world.objects.push_back(std::move(w));
  }
  if (mesh) {
    meshing::update_normals(*mesh, meshing::NormalsToUpdate::faces);
    world.mesh = std::move(mesh);
  } else {
    world.mesh = with_mesh[0]->mesh;
  }
  if (world.mesh) visibility::find_components(world);
  return c;
}

visibility::World compose(const Scene& scene) {
  return compose(place(scene)).world;
}

}  // namespace sightline::scene
