#include "meshing/mesh_file.h"

#include <cstring>
#include <filesystem>
#include <fstream>

#include <gtest/gtest.h>

#include "core/input_error.h"
#include "meshing/mesh_stats.h"
#include "meshing/teapot.h"
#include "meshing/tessellate_surface.h"

namespace sightline::meshing {
namespace {

namespace fs = std::filesystem;

std::vector<int> corners(std::span<const int> face) {
  return {face.begin(), face.end()};
}

fs::path scratch(const std::string& name) {
  const fs::path dir = fs::temp_directory_path() / ("sightline_mesh_" + std::to_string(getpid()));
  fs::create_directories(dir);
  return dir / name;
}

TEST(MeshFile, EveryFormatRoundTripsTheTeapot) {
  const auto patches = teapot();
  const auto mesh = tessellate(patches);
  const auto before = mesh_stats(mesh);
  std::size_t triangles = 0;  // what STL holds: each polygon fanned
  for (auto f : mesh.faces()) triangles += f.valence() - 2;
  for (const char* ext : {".obj", ".off", ".ply", ".stl"}) {
    SCOPED_TRACE(ext);
    const fs::path path = scratch(std::string("teapot") + ext);
    write_mesh(mesh, path);
    const auto back = read_mesh(path);
    const auto after = mesh_stats(back);
    EXPECT_EQ(after.vertices, before.vertices);
    EXPECT_EQ(after.boundary_loops, before.boundary_loops);
    EXPECT_EQ(after.components, before.components);
    EXPECT_EQ(after.euler_characteristic, before.euler_characteristic);
    // STL stores triangles in single precision; the others keep every digit.
    const bool exact = std::string(ext) != ".stl";
    EXPECT_EQ(static_cast<std::size_t>(after.faces), exact ? before.faces : triangles);
    EXPECT_NEAR(after.signed_volume, before.signed_volume, exact ? 1e-12 : 1e-4);
  }
}

TEST(MeshFile, PlyIsWrittenBinaryByDefaultAndBothEncodingsKeepEveryBit) {
  const auto mesh = tessellate(teapot());
  for (const MeshEncoding encoding : {MeshEncoding::binary, MeshEncoding::ascii}) {
    const bool binary = encoding == MeshEncoding::binary;
    SCOPED_TRACE(binary ? "binary" : "ascii");
    const fs::path path = scratch(binary ? "teapot_binary.ply" : "teapot_ascii.ply");
    MeshWriteOptions options;
    options.encoding = encoding;
    write_mesh(mesh, path, options);
    std::ifstream in(path, std::ios::binary);
    std::string header;
    std::getline(in, header);
    std::getline(in, header);
    EXPECT_EQ(header, binary ? "format binary_little_endian 1.0" : "format ascii 1.0");
    const auto back = read_mesh(path);
    ASSERT_EQ(back.n_vertices(), mesh.n_vertices());
    ASSERT_EQ(back.n_faces(), mesh.n_faces());
    for (auto v : mesh.vertices())
      ASSERT_EQ(back.point(back.vertex_handle(v.idx())), mesh.point(v));
    for (auto f : mesh.faces()) {
      std::vector<int> a, b;
      for (auto v : f.vertices()) a.push_back(v.idx());
      for (auto v : back.fv_range(back.face_handle(f.idx()))) b.push_back(v.idx());
      ASSERT_EQ(a, b);
    }
  }
  // The binary file is the smaller: 48 bytes a vertex against 17 digits a number.
  EXPECT_LT(fs::file_size(scratch("teapot_binary.ply")),
            fs::file_size(scratch("teapot_ascii.ply")));
}

TEST(MeshFile, BinaryPlyOfBothByteOrdersAndExtraProperties) {
  // One triangle, big-endian, with an extra uchar per vertex and an edge element.
  std::string ply =
      "ply\nformat binary_big_endian 1.0\ncomment test\nelement vertex 3\nproperty float x\n"
      "property float y\nproperty float z\nproperty uchar red\nelement face 1\n"
      "property list uchar int vertex_indices\nelement edge 1\nproperty int vertex1\n"
      "property int vertex2\nend_header\n";
  auto put_float = [&](float f) {
    unsigned char b[4];
    std::memcpy(b, &f, 4);
    for (int i = 3; i >= 0; --i) ply.push_back(static_cast<char>(b[i]));
  };
  auto put_int = [&](int v) {
    for (int i = 3; i >= 0; --i) ply.push_back(static_cast<char>((v >> (8 * i)) & 0xff));
  };
  const float xyz[3][3] = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}};
  for (const auto& p : xyz) {
    for (float c : p) put_float(c);
    ply.push_back('\x7f');
  }
  ply.push_back('\x03');
  put_int(0), put_int(1), put_int(2);
  put_int(0), put_int(1);
  const auto soup = parse_mesh(ply, MeshFormat::ply, "t.ply");
  ASSERT_EQ(soup.points.size(), 3u);
  EXPECT_EQ(soup.points[1], glm::dvec3(1, 0, 0));
  ASSERT_EQ(soup.faces.size(), 1u);
  EXPECT_EQ(corners(soup.faces[0]), (std::vector<int>{0, 1, 2}));
}

TEST(MeshFile, ObjNegativeIndicesAndTextureSlashes) {
  const auto soup = parse_mesh(
      "v 0 0 0\nv 1 0 0\nv 0 1 0 1\nvt 0 0\nvt 1\nvn 0 0 1\n"
      "f -3/1/1 -2/2/1 3/-1/-1\nf 1//1 2//1 3//-1\nf 1/1 2/2 3/2\nf 3 2 1\n",
      MeshFormat::obj, "t.obj");
  ASSERT_EQ(soup.faces.size(), 4u);
  EXPECT_EQ(corners(soup.faces[0]), (std::vector<int>{0, 1, 2}));
  EXPECT_EQ(corners(soup.faces[1]), (std::vector<int>{0, 1, 2}));
  EXPECT_EQ(corners(soup.faces[3]), (std::vector<int>{2, 1, 0}));
}

struct BadMesh {
  const char* name;
  MeshFormat format;
  std::string bytes;
  const char* message;
};

std::string binary_stl_with_count(std::uint32_t promised, int actual) {
  std::string s(80, ' ');
  for (int i = 0; i < 4; ++i) s.push_back(static_cast<char>((promised >> (8 * i)) & 0xff));
  s.append(50 * actual, '\0');
  return s;
}

const BadMesh kBadMeshes[] = {
    // OpenMesh 9 reads this as success and silently drops the face.
    {"obj_index_out_of_range", MeshFormat::obj, "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 4\n",
     "m:4: vertex index 4 is out of range; 3 v lines come before this face"},
    {"obj_texture_index_out_of_range", MeshFormat::obj,
     "v 0 0 0\nv 1 0 0\nv 0 1 0\nvt 0 0\nf 1/1 2/2 3/1\n",
     "m:5: texture coordinate index 2 is out of range; 1 vt lines come before this face"},
    {"obj_normal_index_out_of_range", MeshFormat::obj,
     "v 0 0 0\nv 1 0 0\nv 0 1 0\nvn 0 0 1\nf 1//1 2//1 3//-2\n",
     "m:5: normal index -2 is out of range; 1 vn lines come before this face"},
    {"obj_normal_before_its_line", MeshFormat::obj,
     "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1//1 2//1 3//1\nvn 0 0 1\n",
     "m:4: normal index 1 is out of range; 0 vn lines come before this face"},
    {"obj_mixed_forms", MeshFormat::obj, "v 0 0 0\nv 1 0 0\nv 0 1 0\nvt 0 0\nf 1 2/1 3\n",
     "m:5: face vertex '2/1' is not of the form of the face's first ('1')"},
    {"obj_four_fields", MeshFormat::obj, "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1/1/1/1 2 3\n",
     "m:4: face vertex '1/1/1/1' has more than 3 fields (v/vt/vn)"},
    {"obj_empty_texture", MeshFormat::obj, "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1/ 2/ 3/\n",
     "m:4: face vertex '1/' has an empty texture coordinate index"},
    {"obj_bad_normal_index", MeshFormat::obj,
     "v 0 0 0\nv 1 0 0\nv 0 1 0\nvn 0 0 1\nf 1//x 2//1 3//1\n",
     "m:5: normal index 'x' is not a whole number"},
    {"obj_vertex_two_values", MeshFormat::obj, "v 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n",
     "m:1: 'v' with 2 values; expected x y z, x y z w or x y z r g b"},
    {"obj_vertex_five_values", MeshFormat::obj, "v 0 0 0 1 1\nv 1 0 0\nv 0 1 0\nf 1 2 3\n",
     "m:1: 'v' with 5 values"},
    {"obj_normal_two_values", MeshFormat::obj, "v 0 0 0\nvn 0 1\n",
     "m:2: 'vn' with 2 values; expected x y z"},
    {"obj_texture_nan", MeshFormat::obj, "v 0 0 0\nvt nan 0\n",
     "m:2: coordinate nan is not finite"},
    {"obj_texture_four_values", MeshFormat::obj, "vt 0 0 0 0\n",
     "m:1: 'vt' with 4 values; expected u, u v or u v w"},
    {"obj_index_zero", MeshFormat::obj, "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 0 1 2\n",
     "vertex index 0 is out of range"},
    // OpenMesh 9 silently drops the vertex.
    {"obj_nan", MeshFormat::obj, "v 0 0 0\nv nan 0 0\nv 0 1 0\nf 1 2 3\n",
     "m:2: coordinate nan is not finite"},
    {"obj_inf", MeshFormat::obj, "v 0 0 0\nv 1e999 0 0\nv 0 1 0\nf 1 2 3\n", "m:2:"},
    {"obj_two_vertex_face", MeshFormat::obj, "v 0 0 0\nv 1 0 0\nf 1 2\n",
     "m:3: a face needs at least 3 vertices"},
    {"obj_no_faces", MeshFormat::obj, "v 0 0 0\nv 1 0 0\nv 0 1 0\n", "m: the file holds no faces"},
    {"obj_empty", MeshFormat::obj, "", "m: the file holds no faces"},
    {"obj_bad_number", MeshFormat::obj, "v 0 0 zero\n", "m:1: 'zero' is not a number"},
    // OpenMesh 9 spins for minutes printing "complex edge".
    {"off_promises_more_faces", MeshFormat::off, "OFF\n3 5 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n",
     "m:2: counts of 3 vertices and 5 faces are impossible"},
    // OpenMesh 9 tries to allocate about 128 GiB.
    {"off_negative_count", MeshFormat::off, "OFF\n-1 1 0\n", "m:2: counts of -1 vertices"},
    {"off_huge_count", MeshFormat::off, "OFF\n2000000000 1 0\n0 0 0\n", "impossible"},
    {"off_truncated_vertices", MeshFormat::off, "OFF\n4 1 0\n0 0 0\n1 0 0\n0 1 0\n",
     "m: the file ends after 3 of 4 vertices"},
    {"off_index_out_of_range", MeshFormat::off, "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 3\n",
     "m:6: vertex index 3 is out of range"},
    {"off_short_face", MeshFormat::off, "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1\n",
     "m:6: the face promises 3 vertex indices but gives 2"},
    {"off_nan", MeshFormat::off, "OFF\n3 1 0\n0 0 0\n1 nan 0\n0 1 0\n3 0 1 2\n",
     "m:4: coordinate nan is not finite"},
    {"off_bad_keyword", MeshFormat::off, "4OFF\n", "not an OFF variant"},
    {"off_empty", MeshFormat::off, "", "m: the file is empty"},
    // OpenMesh 9 aborts.
    {"ply_property_before_element", MeshFormat::ply,
     "ply\nformat ascii 1.0\nproperty float x\nend_header\n",
     "m:3: a property comes before any element"},
    {"ply_huge_count", MeshFormat::ply,
     "ply\nformat binary_little_endian 1.0\nelement vertex 4000000000\nproperty float x\nproperty "
     "float y\n"
     "property float z\nend_header\n",
     "promises 4000000000 entries"},
    {"ply_negative_count", MeshFormat::ply,
     "ply\nformat ascii 1.0\nelement vertex -5\nend_header\n", "element count -5 is negative"},
    {"ply_no_end_header", MeshFormat::ply, "ply\nformat ascii 1.0\nelement vertex 3\n",
     "no end_header"},
    {"ply_no_format", MeshFormat::ply, "ply\nelement vertex 0\nend_header\n", "no format line"},
    {"ply_bad_type", MeshFormat::ply,
     "ply\nformat ascii 1.0\nelement vertex 1\nproperty quad x\nend_header\n",
     "unknown property type 'quad'"},
    {"ply_truncated_binary", MeshFormat::ply,
     "ply\nformat binary_little_endian 1.0\nelement vertex 1\nproperty float x\nproperty float y\n"
     "property float z\nend_header\n\x01\x02",
     "promises"},
    {"ply_index_out_of_range", MeshFormat::ply,
     "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\nproperty float "
     "z\n"
     "element face 1\nproperty list uchar int vertex_indices\nend_header\n0 0 0\n1 0 0\n0 1 0\n3 0 "
     "1 7\n",
     "vertex index 7 is out of range"},
    {"ply_huge_list", MeshFormat::ply,
     "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\nproperty float "
     "z\n"
     "element face 1\nproperty list uchar int vertex_indices\nend_header\n0 0 0\n1 0 0\n0 1 0\n200 "
     "0 1 2\n",
     "list length 200 is impossible here"},
    {"ply_no_xyz", MeshFormat::ply,
     "ply\nformat ascii 1.0\nelement vertex 1\nproperty float x\nend_header\n1\n",
     "lacks x, y or z"},
    {"ply_not_ply", MeshFormat::ply, "PLY?\n", "not a PLY file"},
    {"ply_nan", MeshFormat::ply,
     "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\nproperty float "
     "z\n"
     "element face 1\nproperty list uchar int vertex_indices\nend_header\n0 0 0\nnan 0 0\n0 1 0\n3 "
     "0 1 2\n",
     "vertex 1 has a coordinate that is not finite"},
    {"stl_truncated_ascii", MeshFormat::stl,
     "solid t\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\nvertex 1 0 0\n",
     "ends before 'endsolid'"},
    {"stl_two_vertex_facet", MeshFormat::stl,
     "solid t\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\nvertex 1 0 "
     "0\nendloop\nendfacet\nendsolid\n",
     "a facet needs 3 vertices, found 2"},
    {"stl_binary_count_mismatch", MeshFormat::stl, binary_stl_with_count(1000, 2),
     "do not match 84 + 50 x the triangle count"},
    {"stl_empty_binary", MeshFormat::stl, binary_stl_with_count(0, 0), "the file holds no faces"},
    {"stl_garbage", MeshFormat::stl, "hello", "neither ASCII STL"},
};

void PrintTo(const BadMesh& bad, std::ostream* out) {
  *out << bad.name;
}

class BadMeshTest : public ::testing::TestWithParam<BadMesh> {};

TEST_P(BadMeshTest, GivesItsErrorQuickly) {
  const BadMesh& bad = GetParam();
  try {
    parse_mesh(bad.bytes, bad.format, "m");
    FAIL() << "no error";
  } catch (const core::InputError& error) {
    EXPECT_NE(std::string(error.what()).find(bad.message), std::string::npos) << error.what();
  }
}

INSTANTIATE_TEST_SUITE_P(MeshFiles, BadMeshTest, ::testing::ValuesIn(kBadMeshes),
                         [](const auto& param_info) { return std::string(param_info.param.name); });

TEST(MeshFile, AllDegenerateFacesIsAnError) {
  const fs::path path = scratch("flat.obj");
  std::ofstream(path) << "v 0 0 0\nv 1 0 0\nv 2 0 0\nf 1 2 3\n";
  EXPECT_THROW(read_mesh(path), core::InputError);
}

TEST(MeshFile, UnknownExtensionsAreRefusedByName) {
  try {
    mesh_format("mesh.3ds");
    FAIL();
  } catch (const core::InputError& error) {
    EXPECT_NE(std::string(error.what()).find("unknown mesh format '.3ds'"), std::string::npos);
  }
}

}  // namespace
}  // namespace sightline::meshing
