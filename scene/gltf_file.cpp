// The glTF 2.0 reader: tinygltf parses the JSON (or the GLB container) and
// fetches the buffers; everything it hands over is checked here before use.
//   1. Parse with tinygltf: no image decoding, external buffers read only as
//      regular files beside the model, through the same guarded reader as
//      every input.
//   2. Each mesh's triangle primitives: accessors and buffer views checked
//      against their buffers, indices against the vertex count, positions
//      finite; welded into a polyhedron (degenerate faces dropped,
//      non-manifold spots split), once per mesh however many nodes use it.
//   3. The default scene's nodes, depth first, with their transforms (cycles
//      refused, instances bounded), the first camera and the punctual lights
//      placed by their nodes; all under a root that turns +y up into +z up.
#include "scene/gltf_file.h"

#include <cmath>
#include <cstring>
#include <limits>
#include <string>
#include <vector>

#include <tiny_gltf.h>
#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/quaternion.hpp>
#include <nlohmann/json.hpp>

#include "core/input_error.h"
#include "core/input_file.h"
#include "meshing/weld.h"

namespace sightline::scene {

namespace {

using core::InputError;

// The most node instances a model may expand to (a node may be the child of
// many: the hierarchy is then a graph whose instances can grow exponentially).
constexpr std::size_t kMaxInstances = 1'000'000;

// --- step 1: tinygltf with guarded files -------------------------------------

struct Files {
  std::filesystem::path folder;  // empty: no external files at all
};

bool file_exists(const std::string& path, void* user) {
  const auto* files = static_cast<const Files*>(user);
  std::error_code error;
  return !files->folder.empty() && std::filesystem::is_regular_file(path, error);
}

std::string expand_path(const std::string& path, void*) {
  return path;
}

bool read_whole_file(std::vector<unsigned char>* out, std::string* err, const std::string& path,
                     void* user) {
  if (!file_exists(path, user)) {
    if (err) *err += "cannot read " + path + ": not a file beside the model\n";
    return false;
  }
  try {
    const std::string bytes = core::read_input_file(path, "glTF buffer");
    out->assign(bytes.begin(), bytes.end());
    return true;
  } catch (const core::InputError& e) {
    if (err) *err += std::string(e.what()) + "\n";
    return false;
  }
}

bool write_whole_file(std::string* err, const std::string&, const std::vector<unsigned char>&,
                      void*) {
  if (err) *err += "sightline writes no files while reading a model\n";
  return false;
}

// Images are never decoded: geometry only.
bool skip_image(tinygltf::Image*, const int, std::string*, std::string*, int, int,
                const unsigned char*, int, void*) {
  return true;
}

std::string first_line(std::string text) {
  while (!text.empty() && (text.front() == '\n' || text.front() == ' ')) text.erase(0, 1);
  const auto end = text.find('\n');
  return end == std::string::npos ? text : text.substr(0, end);
}

tinygltf::Model load(std::string_view bytes, const std::string& source,
                     const std::filesystem::path& folder) {
  Files files{folder};
  tinygltf::FsCallbacks fs{&file_exists, &expand_path, &read_whole_file, &write_whole_file, &files};
  tinygltf::TinyGLTF loader;
  loader.SetFsCallbacks(fs);
  loader.SetImageLoader(&skip_image, nullptr);
  tinygltf::Model model;
  std::string err, warn;
  const bool binary = bytes.size() >= 4 && std::memcmp(bytes.data(), "glTF", 4) == 0;
  if (bytes.size() > std::numeric_limits<unsigned int>::max())
    throw core::InputError(source + ": the model is larger than 4 GiB");
  bool ok = false;
  try {
    const std::string base = folder.string();
    ok = binary ? loader.LoadBinaryFromMemory(&model, &err, &warn,
                                              reinterpret_cast<const unsigned char*>(bytes.data()),
                                              static_cast<unsigned int>(bytes.size()), base)
                : loader.LoadASCIIFromString(&model, &err, &warn, bytes.data(),
                                             static_cast<unsigned int>(bytes.size()), base);
  } catch (const nlohmann::json::exception& e) {
    throw core::InputError(source + ": malformed glTF JSON: " + first_line(e.what()));
  }
  if (!ok)
    throw core::InputError(
        source + ": not a readable glTF 2.0 " + std::string(binary ? "binary (.glb)" : "file") +
        ": " + (err.empty() ? std::string("tinygltf gave no reason") : first_line(err)));
  return model;
}

// --- step 2: meshes ----------------------------------------------------------

std::string at(std::string_view array, std::size_t i) {
  return std::string(array) + "[" + std::to_string(i) + "]";
}

int component_bytes(int type) {
  switch (type) {
    case TINYGLTF_COMPONENT_TYPE_BYTE:
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE:
      return 1;
    case TINYGLTF_COMPONENT_TYPE_SHORT:
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT:
      return 2;
    case TINYGLTF_COMPONENT_TYPE_INT:
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT:
    case TINYGLTF_COMPONENT_TYPE_FLOAT:
      return 4;
    default:
      return 0;
  }
}

// The elements of an accessor, checked to lie within their buffer.
struct Elements {
  const unsigned char* data = nullptr;
  std::size_t stride = 0;
  std::size_t count = 0;
  int component_type = 0;
};

class MeshReader {
 public:
  MeshReader(const tinygltf::Model& model, std::string source)
      : model_(model), source_(std::move(source)) {}

  // The nodes of mesh `index`: one per triangle primitive, with its material.
  const std::vector<Node>& primitives(int index, const std::string& where) {
    if (index < 0 || static_cast<std::size_t>(index) >= model_.meshes.size())
      throw error(where + ": mesh " + std::to_string(index) + " does not exist (the file has " +
                  std::to_string(model_.meshes.size()) + ")");
    auto& slot = meshes_[index];
    if (slot) return *slot;
    slot = std::make_unique<std::vector<Node>>();
    const tinygltf::Mesh& mesh = model_.meshes[index];
    for (std::size_t p = 0; p < mesh.primitives.size(); ++p) {
      const std::string path = at("meshes", index) + ".primitives[" + std::to_string(p) + "]";
      if (auto node = primitive(mesh.primitives[p], path)) {
        node->name = mesh.name.empty() ? path : mesh.name;
        slot->push_back(std::move(*node));
      }
    }
    return *slot;
  }

 private:
  core::InputError error(const std::string& message) const {
    return core::InputError(source_ + ": " + message);
  }

  Elements elements(int index, const std::string& where, int components) const {
    if (index < 0 || static_cast<std::size_t>(index) >= model_.accessors.size())
      throw error(where + ": accessor " + std::to_string(index) + " does not exist (the file has " +
                  std::to_string(model_.accessors.size()) + ")");
    const tinygltf::Accessor& a = model_.accessors[index];
    const std::string name = at("accessors", index);
    if (a.sparse.isSparse) throw error(name + ": sparse accessors are not supported");
    if (a.bufferView < 0 || static_cast<std::size_t>(a.bufferView) >= model_.bufferViews.size())
      throw error(name + ": buffer view " + std::to_string(a.bufferView) +
                  " does not exist (the file has " + std::to_string(model_.bufferViews.size()) +
                  ")");
    const tinygltf::BufferView& view = model_.bufferViews[a.bufferView];
    const std::string view_name = at("bufferViews", a.bufferView);
    if (view.buffer < 0 || static_cast<std::size_t>(view.buffer) >= model_.buffers.size())
      throw error(view_name + ": buffer " + std::to_string(view.buffer) +
                  " does not exist (the file has " + std::to_string(model_.buffers.size()) + ")");
    const std::size_t buffer_bytes = model_.buffers[view.buffer].data.size();
    if (view.byteOffset > buffer_bytes || view.byteLength > buffer_bytes - view.byteOffset)
      throw error(view_name + ": bytes " + std::to_string(view.byteOffset) + " + " +
                  std::to_string(view.byteLength) + " lie beyond buffer " +
                  std::to_string(view.buffer) + ", which holds " + std::to_string(buffer_bytes));
    const int component = component_bytes(a.componentType);
    if (component == 0)
      throw error(name + ": component type " + std::to_string(a.componentType) + " is unknown");
    const int per_element = tinygltf::GetNumComponentsInType(static_cast<std::uint32_t>(a.type));
    if (per_element != components)
      throw error(name + ": has " + std::to_string(per_element) + " components an element; " +
                  where + " needs " + std::to_string(components));
    const std::size_t element = static_cast<std::size_t>(component) * components;
    const std::size_t stride = view.byteStride ? view.byteStride : element;
    if (stride < element)
      throw error(view_name + ": the stride " + std::to_string(stride) +
                  " is shorter than an element of " + std::string(name) + " (" +
                  std::to_string(element) + " bytes)");
    Elements e;
    e.stride = stride;
    e.count = a.count;
    e.component_type = a.componentType;
    if (a.count == 0) return e;
    // byteOffset + stride (count - 1) + element <= byteLength, without overflow.
    const std::size_t room = view.byteLength;
    if (a.byteOffset > room || element > room - a.byteOffset ||
        (a.count - 1) > (room - a.byteOffset - element) / stride)
      throw error(name + ": " + std::to_string(a.count) + " elements of " +
                  std::to_string(element) + " bytes from byte " + std::to_string(a.byteOffset) +
                  " read past the end of " + view_name + ", which holds " + std::to_string(room) +
                  " bytes");
    e.data = model_.buffers[view.buffer].data.data() + view.byteOffset + a.byteOffset;
    return e;
  }

  std::vector<glm::dvec3> vectors(int accessor, const std::string& where) const {
    const Elements e = elements(accessor, where, 3);
    if (e.component_type != TINYGLTF_COMPONENT_TYPE_FLOAT)
      throw error(at("accessors", accessor) + ": " + where + " must be floats (component type " +
                  std::to_string(TINYGLTF_COMPONENT_TYPE_FLOAT) + "), got " +
                  std::to_string(e.component_type));
    std::vector<glm::dvec3> out(e.count);
    for (std::size_t i = 0; i < e.count; ++i) {
      float v[3];
      std::memcpy(v, e.data + i * e.stride, sizeof v);
      out[i] = {v[0], v[1], v[2]};
      if (!std::isfinite(v[0]) || !std::isfinite(v[1]) || !std::isfinite(v[2]))
        throw error(at("accessors", accessor) + ": " + where + " " + std::to_string(i) +
                    " is not finite");
    }
    return out;
  }

  std::vector<std::uint32_t> indices(int accessor, std::size_t vertices,
                                     const std::string& where) const {
    const Elements e = elements(accessor, where, 1);
    std::vector<std::uint32_t> out(e.count);
    for (std::size_t i = 0; i < e.count; ++i) {
      const unsigned char* p = e.data + i * e.stride;
      std::uint32_t v = 0;
      if (e.component_type == TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE) {
        v = p[0];
      } else if (e.component_type == TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT) {
        std::uint16_t s;
        std::memcpy(&s, p, 2);
        v = s;
      } else if (e.component_type == TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT) {
        std::memcpy(&v, p, 4);
      } else {
        throw error(at("accessors", accessor) + ": indices must be unsigned bytes, shorts or ints");
      }
      if (v >= vertices)
        throw error(at("accessors", accessor) + ": index " + std::to_string(v) + " at " +
                    std::to_string(i) + " is out of range (" + where + " has " +
                    std::to_string(vertices) + " vertices)");
      out[i] = v;
    }
    return out;
  }

  std::optional<Node> primitive(const tinygltf::Primitive& p, const std::string& path) const {
    const int mode = p.mode < 0 ? TINYGLTF_MODE_TRIANGLES : p.mode;
    if (mode == TINYGLTF_MODE_POINTS || mode == TINYGLTF_MODE_LINE ||
        mode == TINYGLTF_MODE_LINE_LOOP || mode == TINYGLTF_MODE_LINE_STRIP)
      return std::nullopt;  // no faces to draw
    if (mode != TINYGLTF_MODE_TRIANGLES && mode != TINYGLTF_MODE_TRIANGLE_STRIP &&
        mode != TINYGLTF_MODE_TRIANGLE_FAN)
      throw error(path + ".mode = " + std::to_string(mode) + " is not a glTF primitive mode");
    const auto position = p.attributes.find("POSITION");
    if (position == p.attributes.end()) throw error(path + ": has no POSITION attribute");
    meshing::FaceSoup soup;
    soup.points = vectors(position->second, "POSITION");
    const auto normal = p.attributes.find("NORMAL");
    if (normal != p.attributes.end()) {
      soup.normals = vectors(normal->second, "NORMAL");
      if (soup.normals.size() != soup.points.size())
        throw error(path + ": " + std::to_string(soup.normals.size()) + " normals for " +
                    std::to_string(soup.points.size()) + " positions");
    }
    std::vector<std::uint32_t> order;
    if (p.indices >= 0) {
      order = indices(p.indices, soup.points.size(), path);
    } else {
      order.resize(soup.points.size());
      for (std::size_t i = 0; i < order.size(); ++i) order[i] = static_cast<std::uint32_t>(i);
    }
    auto triangle = [&](std::uint32_t a, std::uint32_t b, std::uint32_t c) {
      soup.faces.add({static_cast<int>(a), static_cast<int>(b), static_cast<int>(c)});
    };
    if (mode == TINYGLTF_MODE_TRIANGLES) {
      if (order.size() % 3 != 0)
        throw error(path + ": " + std::to_string(order.size()) +
                    " vertices of triangles; a multiple of 3 is needed");
      for (std::size_t i = 0; i + 2 < order.size(); i += 3)
        triangle(order[i], order[i + 1], order[i + 2]);
    } else if (mode == TINYGLTF_MODE_TRIANGLE_STRIP) {
      for (std::size_t i = 0; i + 2 < order.size(); ++i)
        i % 2 ? triangle(order[i + 1], order[i], order[i + 2])
              : triangle(order[i], order[i + 1], order[i + 2]);
    } else {
      for (std::size_t i = 1; i + 1 < order.size(); ++i) triangle(order[0], order[i], order[i + 1]);
    }
    meshing::WeldOptions weld;
    weld.merge = false;   // the vertices as the file gives them
    weld.orient = false;  // glTF's front faces are counter-clockwise already
    Node node;
    node.content = MeshData{std::shared_ptr<const meshing::Polyhedron>(
        new meshing::Polyhedron(meshing::weld(std::move(soup), weld)))};
    if (p.material >= 0) {
      if (static_cast<std::size_t>(p.material) >= model_.materials.size())
        throw error(path + ": material " + std::to_string(p.material) +
                    " does not exist (the file has " + std::to_string(model_.materials.size()) +
                    ")");
      const auto& factor = model_.materials[p.material].pbrMetallicRoughness.baseColorFactor;
      glm::dvec3 colour(1.0);
      if (factor.size() >= 3) colour = {factor[0], factor[1], factor[2]};
      if (!glm::all(glm::greaterThanEqual(colour, glm::dvec3(0.0))) ||
          !std::isfinite(colour.x + colour.y + colour.z))
        throw error(at("materials", p.material) +
                    ".pbrMetallicRoughness.baseColorFactor must be finite and not negative");
      node.material = visibility::Material{colour, colour, std::nullopt};
    }
    return node;
  }

  const tinygltf::Model& model_;
  std::string source_;
  std::map<int, std::unique_ptr<std::vector<Node>>> meshes_;
};

// --- step 3: nodes, the camera and the lights --------------------------------

glm::dmat4 node_matrix(const tinygltf::Node& n, const std::string& where,
                       const std::string& source) {
  glm::dmat4 m(1.0);
  if (n.matrix.size() == 16) {
    for (int i = 0; i < 16; ++i) m[i / 4][i % 4] = n.matrix[i];  // column-major, as GLM
  } else {
    glm::dmat4 t(1.0), r(1.0), s(1.0);
    if (n.translation.size() == 3)
      t = glm::translate(glm::dmat4(1.0), {n.translation[0], n.translation[1], n.translation[2]});
    if (n.rotation.size() == 4) {
      glm::dquat q(n.rotation[3], n.rotation[0], n.rotation[1], n.rotation[2]);  // w, x, y, z
      const double length = glm::length(q);
      if (!(length > 0.0) || !std::isfinite(length))
        throw core::InputError(source + ": " + where + ".rotation is not a rotation quaternion");
      r = glm::mat4_cast(q / length);
    }
    if (n.scale.size() == 3) s = glm::scale(glm::dmat4(1.0), {n.scale[0], n.scale[1], n.scale[2]});
    m = t * r * s;
  }
  for (int c = 0; c < 4; ++c)
    for (int r = 0; r < 4; ++r)
      if (!std::isfinite(m[c][r]))
        throw core::InputError(source + ": " + where + ": the transform is not finite");
  const double det = glm::determinant(glm::dmat3(m));
  if (!(std::abs(det) > 0.0))
    throw core::InputError(source + ": " + where + ": the transform is singular");
  if (m[0][3] != 0.0 || m[1][3] != 0.0 || m[2][3] != 0.0 || m[3][3] != 1.0)
    throw core::InputError(source + ": " + where + ".matrix: the last row must be 0 0 0 1");
  return m;
}

class NodeReader {
 public:
  NodeReader(const tinygltf::Model& model, std::string source)
      : model_(model), source_(source), meshes_(model, source), on_path_(model.nodes.size(), 0) {}

  Node node(int index, const glm::dmat4& parent, Scene& scene) {
    const std::string where = at("nodes", index);
    if (index < 0 || static_cast<std::size_t>(index) >= model_.nodes.size())
      throw core::InputError(source_ + ": node " + std::to_string(index) +
                             " does not exist (the file has " +
                             std::to_string(model_.nodes.size()) + ")");
    if (on_path_[index]) throw core::InputError(source_ + ": " + where + " is its own ancestor");
    if (++instances_ > kMaxInstances)
      throw core::InputError(source_ + ": the node hierarchy expands to more than " +
                             std::to_string(kMaxInstances) + " instances");
    on_path_[index] = 1;
    const tinygltf::Node& n = model_.nodes[index];
    Node out;
    out.name = n.name.empty() ? where : n.name;
    out.transform = node_matrix(n, where, source_);
    const glm::dmat4 world = parent * out.transform;
    Group group;
    if (n.mesh >= 0)
      for (const Node& p : meshes_.primitives(n.mesh, where)) group.children.push_back(p);
    if (n.camera == 0 && !model_.cameras.empty() && !scene.camera.eye) scene.camera = camera(world);
    light(n, world, scene);
    for (int child : n.children) group.children.push_back(node(child, world, scene));
    out.content = std::move(group);
    on_path_[index] = 0;
    return out;
  }

 private:
  // glTF cameras look down their -z with +y up.
  visibility::CameraRequest camera(const glm::dmat4& world) const {
    const tinygltf::Camera& c = model_.cameras[0];
    visibility::CameraRequest r;
    const glm::dvec3 eye(world * glm::dvec4(0, 0, 0, 1));
    const glm::dvec3 forward = glm::normalize(glm::dvec3(world * glm::dvec4(0, 0, -1, 0)));
    const double near = c.type == "perspective" ? c.perspective.znear : c.orthographic.znear;
    r.eye = eye;
    r.target = eye + forward * (near > 0.0 && std::isfinite(near) ? 1000.0 * near : 1.0);
    r.up = glm::dvec3(world * glm::dvec4(0, 1, 0, 0));
    double aspect = 4.0 / 3.0;
    if (c.type == "orthographic") {
      r.ortho = 2.0 * c.orthographic.ymag;
      if (c.orthographic.ymag > 0.0 && c.orthographic.xmag > 0.0)
        aspect = c.orthographic.xmag / c.orthographic.ymag;
    } else {
      r.fov = glm::degrees(c.perspective.yfov);
      if (c.perspective.aspectRatio > 0.0) aspect = c.perspective.aspectRatio;
    }
    if (std::isfinite(aspect) && aspect > 0.01 && aspect < 100.0)
      r.size = glm::ivec2(800, std::max(1, static_cast<int>(std::lround(800.0 / aspect))));
    return r;
  }

  // KHR_lights_punctual: {"light": index} on the node.
  void light(const tinygltf::Node& n, const glm::dmat4& world, Scene& scene) const {
    const auto ext = n.extensions.find("KHR_lights_punctual");
    if (ext == n.extensions.end() || !ext->second.Has("light")) return;
    const int index = ext->second.Get("light").GetNumberAsInt();
    if (index < 0 || static_cast<std::size_t>(index) >= model_.lights.size())
      throw core::InputError(source_ + ": light " + std::to_string(index) +
                             " does not exist (the file has " +
                             std::to_string(model_.lights.size()) + ")");
    const tinygltf::Light& l = model_.lights[index];
    glm::dvec3 colour(1.0);
    if (l.color.size() == 3) colour = {l.color[0], l.color[1], l.color[2]};
    if (!std::isfinite(colour.x + colour.y + colour.z + l.intensity) || l.intensity < 0.0 ||
        glm::any(glm::lessThan(colour, glm::dvec3(0.0))))
      throw core::InputError(source_ + ": " + at("lights", index) +
                             ": colour and intensity must be finite and not negative");
    visibility::Light light;
    if (l.type == "directional") {
      light.directional = true;
      light.direction = glm::dvec3(world * glm::dvec4(0, 0, 1, 0));  // toward the light
      light.intensity = colour * std::min(l.intensity, 1.0);
      if (glm::length(light.direction) == 0.0) return;
    } else {
      if (!(l.intensity > 0.0)) return;
      light.position = glm::dvec3(world * glm::dvec4(0, 0, 0, 1));
      light.intensity = colour;
      light.attenuation = {0.0, 0.0, 1.0 / l.intensity};  // intensity / d^2
    }
    scene.lights.lights.push_back(light);
  }

  const tinygltf::Model& model_;
  std::string source_;
  MeshReader meshes_;
  std::vector<char> on_path_;
  std::size_t instances_ = 0;
};

}  // namespace

bool is_gltf_path(const std::filesystem::path& path) {
  const std::string ext = core::lower_extension(path);
  return ext == ".gltf" || ext == ".glb";
}

Scene parse_gltf(std::string_view bytes, std::string_view source,
                 const std::filesystem::path& folder) {
  const std::string name(source);
  const tinygltf::Model model = load(bytes, name, folder);
  std::vector<int> roots;
  if (!model.scenes.empty()) {
    const int chosen = model.defaultScene >= 0 ? model.defaultScene : 0;
    if (static_cast<std::size_t>(chosen) >= model.scenes.size())
      throw core::InputError(name + ": scene " + std::to_string(chosen) +
                             " does not exist (the file has " +
                             std::to_string(model.scenes.size()) + ")");
    roots = model.scenes[chosen].nodes;
  } else {
    // No scene: every node that is nobody's child.
    std::vector<char> child(model.nodes.size(), 0);
    for (const auto& n : model.nodes)
      for (int c : n.children)
        if (c >= 0 && static_cast<std::size_t>(c) < child.size()) child[c] = 1;
    for (std::size_t i = 0; i < model.nodes.size(); ++i)
      if (!child[i]) roots.push_back(static_cast<int>(i));
  }
  Scene scene;
  Node root;
  root.name = name;
  // glTF's +y up becomes +z up: 90 degrees about x, (x, y, z) -> (x, -z, y).
  root.transform = glm::rotate(glm::dmat4(1.0), glm::radians(90.0), glm::dvec3(1, 0, 0));
  root.transform[1][2] = 1.0;  // exact zeros and ones, not cos(pi/2)
  root.transform[1][1] = 0.0;
  root.transform[2][1] = -1.0;
  root.transform[2][2] = 0.0;
  NodeReader reader(model, name);
  Group group;
  for (int r : roots) group.children.push_back(reader.node(r, root.transform, scene));
  root.content = std::move(group);
  scene.objects.push_back(std::move(root));
  return scene;
}

Scene read_gltf(const std::filesystem::path& path) {
  const std::string bytes = core::read_input_file(path, "glTF");
  return parse_gltf(bytes, path.string(), path.parent_path().empty() ? "." : path.parent_path());
}

}  // namespace sightline::scene
