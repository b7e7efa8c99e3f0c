#pragma once

// The scene model: a tree of nodes, each with a transform, a material, a layer
// (pen) and one content, together with the camera, the lights and the
// drawing options. A scene file (scene/scene_file.h) is read into it; a C++
// program may build one directly. compose() (scene/compose.h) turns it into
// world-space geometry for the visible-line algorithms and the solvers.

#include <cstdint>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <variant>
#include <vector>

#include <glm/glm.hpp>

#include "fractals/fractal_tree.h"
#include "fractals/terrain.h"
#include "meshing/heightfield.h"
#include "meshing/polyhedron.h"
#include "meshing/tessellate_surface.h"
#include "scene/curve_file.h"
#include "scene/surface_file.h"
#include "visibility/contour_lines.h"
#include "visibility/framing.h"
#include "visibility/hatching.h"
#include "visibility/shading.h"

namespace sightline::scene {

// A mesh file (.obj .off .ply .stl), read once however many nodes name it.
struct MeshFile {
  std::filesystem::path path;
};

// A mesh already in memory (a glTF model's primitives), shared by every
// node that holds it.
struct MeshData {
  std::shared_ptr<const meshing::Polyhedron> mesh;
};

// A glTF 2.0 model (.gltf or .glb, scene/gltf_file.h): its node hierarchy
// becomes a group; its camera and lights are not used.
struct GltfFile {
  std::filesystem::path path;
};

// The Utah teapot, tessellated.
struct Teapot {
  meshing::TessellationOptions tessellation;
};

// Surfaces (Bezier patches, B-spline surfaces, revolutions, extrusions),
// tessellated: inline, or read from a surface file (.json) or a Bezier patch
// file (.bpt) when `file` is set.
struct Surfaces {
  std::vector<AnySurface> surfaces;
  std::filesystem::path file;
  meshing::TessellationOptions tessellation;
};

// Curves drawn as 3D polylines (2D curves in the plane z = 0): inline, or
// read from a curve file when `file` is set. Sampled adaptively within
// `tolerance` times the extent of each curve's control points.
struct Curves {
  std::vector<CurveEntry> curves;
  std::filesystem::path file;
  double tolerance = 1e-4;
};

// Polylines given point by point (plotted data, paths), in the object's
// coordinates: drawn as curves are, with their hidden parts removed.
struct Polylines {
  std::vector<std::vector<glm::dvec3>> lines;
};

// The generators of `sightline fractal`, with its options.
struct Terrain {
  fractals::TerrainOptions options;
};
struct Heightfield {  // an elevation raster (.png .exr .tif .tiff) as a terrain mesh
  std::filesystem::path path;
  meshing::HeightfieldMeshOptions placement;
};
struct Tree {
  fractals::TreeOptions options;
};
struct SierpinskiTetrahedron {
  int depth = 4;
};
struct SierpinskiGasket {
  int depth = 6;
};
struct Snowflake {
  int depth = 5;
};

struct Node;

// Child nodes, placed together by their group's transform.
struct Group {
  std::vector<Node> children;
};

using Content =
    std::variant<MeshFile, MeshData, GltfFile, Teapot, Surfaces, Curves, Polylines, Terrain,
                 Heightfield, Tree, SierpinskiTetrahedron, SierpinskiGasket, Snowflake, Group>;

// A node of the scene tree. The transform maps the node's own coordinates to
// its parent's (a group's transform applies after its children's own); an
// unset material, layer or contours is the nearest ancestor's.
struct Node {
  std::string name;
  glm::dmat4 transform{1.0};
  std::optional<visibility::Material> material;
  std::optional<std::string> layer;
  std::optional<visibility::ContourOptions> contours;  // contour lines of its faces (hlr)
  Content content = Group{};
};

// The lights of `render`: an unset ambient level and an empty list leave the
// command's defaults.
struct Lights {
  std::optional<glm::dvec3> ambient;
  std::vector<visibility::Light> lights;
  bool shadows = false;  // shadow rays from every seen point to every light
};

// The options of `render`, by their option names; unset ones take the
// command's defaults.
struct RenderOptions {
  std::optional<std::string> solver;
  std::optional<int> antialias;        // subsamples along a side of a pixel
  std::optional<visibility::Sky> sky;  // "sky": true, or {"horizon": c, "zenith": c}
  std::optional<double> haze;          // world units
};

// The options of `hlr`, by their option names; unset ones take the
// command's defaults.
struct DrawingOptions {
  std::optional<std::string> algorithm;           // "appel" or "roberts"
  std::optional<bool> all_edges;                  // "edges": "all" or "feature"
  std::optional<double> crease;                   // degrees
  std::optional<bool> intersections;              // draw the lines where faces cross
  std::optional<visibility::HatchOptions> hatch;  // tone drawn with lines (its lights: the scene's)
  std::optional<bool> hidden_dashed;              // "hidden": "dashed" or "none"
  std::optional<double> halo;                     // pixels
  std::optional<double> stroke;                   // pixels, or millimetres on a page
  std::optional<double> min_length;               // pixels
  std::optional<std::string> page;                // a4, a3, a5, letter, legal or WxH millimetres
  std::optional<double> margin;                   // millimetres
};

struct Scene {
  std::vector<Node> objects;
  visibility::CameraRequest camera;
  Lights lights;
  DrawingOptions drawing;
  RenderOptions render;
};

// The name of a content kind as scene files spell it ("mesh", "teapot", ...).
std::string content_name(const Content& content);

}  // namespace sightline::scene
