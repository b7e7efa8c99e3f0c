#include "scene/input_scene.h"

#include <filesystem>

#include "core/input_file.h"
#include "meshing/mesh_file.h"
#include "meshing/raster.h"
#include "scene/curve_file.h"
#include "scene/gltf_file.h"
#include "scene/scene_file.h"
#include "scene/surface_file.h"

namespace sightline::scene {

namespace {

Scene of_one(Content content) {
  Scene scene;
  Node node;
  node.content = std::move(content);
  scene.objects.push_back(std::move(node));
  return scene;
}

// `change` applied to the tessellation options of every teapot and surface.
template <class Change>
void change_tessellation(std::vector<Node>& nodes, const Change& change) {
  for (Node& n : nodes) {
    if (auto* t = std::get_if<Teapot>(&n.content)) change(t->tessellation);
    if (auto* s = std::get_if<Surfaces>(&n.content)) change(s->tessellation);
    if (auto* g = std::get_if<Group>(&n.content)) change_tessellation(g->children, change);
  }
}

void set_contours(std::vector<Node>& nodes, const visibility::ContourOptions& options) {
  for (Node& n : nodes) {
    n.contours = options;
    if (auto* g = std::get_if<Group>(&n.content)) set_contours(g->children, options);
  }
}

}  // namespace

InputScene input_scene(const std::string& input) {
  if (input.empty()) return {of_one(Teapot{}), ""};
  const std::string ext = core::lower_extension(input);
  if (ext == ".json") {
    const std::string text = core::read_input_file(input, "scene, curve or surface");
    if (looks_like_scene_file(text))
      return {parse_scene_file(text, input, std::filesystem::path(input).parent_path()), input};
    if (looks_like_curve_file(text)) return {of_one(Curves{parse_curve_file(text, input), {}}), ""};
    return {of_one(Surfaces{parse_surface_file(text, input), {}, {}}), ""};
  }
  if (ext == ".bpt") return {of_one(Surfaces{{}, input, {}}), ""};
  if (is_gltf_path(input)) return {read_gltf(input), ""};
  if (meshing::is_raster_path(input)) return {of_one(Heightfield{input, {}}), ""};
  meshing::mesh_format(input);  // refuses unknown extensions by name
  return {of_one(MeshFile{input}), ""};
}

void set_tessellation(Scene& scene, const meshing::TessellationOptions& options) {
  change_tessellation(scene.objects, [&](meshing::TessellationOptions& t) {
    const int iso_u = t.iso_u, iso_v = t.iso_v;
    t = options;
    t.iso_u = iso_u;
    t.iso_v = iso_v;
  });
}

void set_image_tolerance(Scene& scene, double pixels) {
  change_tessellation(scene.objects, [&](meshing::TessellationOptions& t) {
    t.tolerance = 0.0;
    t.image.pixels = pixels;
  });
}

void set_iso_lines(Scene& scene, int iso_u, int iso_v) {
  change_tessellation(scene.objects, [&](meshing::TessellationOptions& t) {
    t.iso_u = iso_u;
    t.iso_v = iso_v;
  });
}

void set_contours(Scene& scene, const visibility::ContourOptions& options) {
  set_contours(scene.objects, options);
}

}  // namespace sightline::scene
