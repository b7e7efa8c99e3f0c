// The sightline program, run as a user runs it: good files give the numbers
// of the closed forms; bad input gives exit status 2, one message naming the
// file, the field and the rule, and no output file.
#include <sys/wait.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

namespace {

namespace fs = std::filesystem;

struct Run {
  int status;
  std::string out;
  std::string err;
};

fs::path scratch() {
  static const fs::path dir = [] {
    fs::path d = fs::temp_directory_path() / ("sightline_cli_" + std::to_string(getpid()));
    fs::create_directories(d);
    return d;
  }();
  return dir;
}

Run run(const std::string& arguments) {
  const fs::path out = scratch() / "stdout.txt", err = scratch() / "stderr.txt";
  const std::string command =
      std::string(SIGHTLINE_BINARY) + " " + arguments + " >" + out.string() + " 2>" + err.string();
  const int raw = std::system(command.c_str());
  auto slurp = [](const fs::path& p) {
    std::ifstream in(p);
    return std::string(std::istreambuf_iterator<char>(in), {});
  };
  return {WIFEXITED(raw) ? WEXITSTATUS(raw) : -1, slurp(out), slurp(err)};
}

fs::path write(const std::string& name, const std::string& text) {
  const fs::path p = scratch() / name;
  std::ofstream(p) << text;
  return p;
}

TEST(CurveEval, PeriodicQuadraticMatchesTheClosedForm) {
  const auto r = run("curve eval " + std::string(SIGHTLINE_TEST_DATA) +
                     "/quadratic.json --at 2,2.5,3,4 --derivatives 2 --basis");
  ASSERT_EQ(r.status, 0) << r.err;
  const auto doc = nlohmann::json::parse(r.out);
  EXPECT_EQ(doc["domain"], nlohmann::json::array({2.0, 4.0}));
  // At u = 2.5: B = (b0(2.5), b0(1.5), b0(0.5), 0) = (1/8, 3/4, 1/8, 0).
  const auto& s = doc["samples"][1];
  EXPECT_EQ(s["u"], 2.5);
  EXPECT_EQ(s["basis"], nlohmann::json::array({0.125, 0.75, 0.125, 0.0}));
  EXPECT_DOUBLE_EQ(s["point"][0].get<double>(), 0.75 * 1 + 0.125 * 3);
  EXPECT_DOUBLE_EQ(s["point"][1].get<double>(), 0.75 * 2 + 0.125 * 2);
  EXPECT_EQ(s["derivatives"].size(), 2u);
  // At the end of the domain the limit from the left: (0, b0(3), b0(2), b0(1)) = (0, 0, 1/2, 1/2).
  EXPECT_EQ(doc["samples"][3]["basis"], nlohmann::json::array({0.0, 0.0, 0.5, 0.5}));
}

TEST(CurveEval, PrintsSeventeenSignificantDigits) {
  const auto f = write("third.json", R"({"type": "bezier", "points": [[0, 0], [1, 1]]})");
  const auto r = run("curve eval " + f.string() + " --at 0.1");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.out.find("0.10000000000000001"), std::string::npos) << r.out;
}

TEST(CurveEval, AListOfCurvesGivesAListOfResults) {
  const auto f = write("two.json", R"([{"type": "bezier", "points": [[0, 0], [1, 1]]},
    {"type": "catmull-rom", "points": [[0, 0, 0], [1, 1, 1], [2, 0, 3]]}])");
  const auto r = run("curve eval " + f.string() + " --samples 3");
  ASSERT_EQ(r.status, 0) << r.err;
  const auto doc = nlohmann::json::parse(r.out);
  ASSERT_TRUE(doc.is_array());
  EXPECT_EQ(doc[1]["domain"], nlohmann::json::array({0.0, 2.0}));
  EXPECT_EQ(doc[1]["samples"][2]["point"], nlohmann::json::array({2.0, 0.0, 3.0}));
}

TEST(Plot, WritesSvgAndPng) {
  for (const char* ext : {"svg", "png"}) {
    const fs::path out = scratch() / (std::string("plot.") + ext);
    const auto r = run("plot " + std::string(SIGHTLINE_TEST_DATA) + "/quadratic.json --basis -o " +
                       out.string());
    ASSERT_EQ(r.status, 0) << r.err;
    EXPECT_GT(fs::file_size(out), 1000u);
  }
}

TEST(Demo, WritesTheGallery) {
  const fs::path dir = scratch() / "gallery";
  const auto r = run("demo --out " + dir.string());
  ASSERT_EQ(r.status, 0) << r.err;
  for (const char* name :
       {"bezier", "knot_kinds", "periodic_basis", "open_basis", "nurbs_circle", "interpolation"}) {
    for (const char* ext : {".json", ".svg", ".png"})
      EXPECT_TRUE(fs::exists(dir / (std::string(name) + ext))) << name << ext;
  }
}

struct BadInput {
  const char* name;
  const char* file;     // contents of the input file, or none
  const char* command;  // {} is the file
  const char* message;  // a fragment of the one-line message
  const char* extension = ".json";
};

const BadInput kBadInputs[] = {
    {"malformed", R"({"type": "bezier", "points": [[0, 0], [1, 1]})", "plot {} -o OUT.svg",
     "malformed JSON"},
    {"truncated", R"({"type": "bspline", "points": [[0, 0)", "curve eval {}", "malformed JSON"},
    {"decreasing",
     R"({"type": "bspline", "order": 3, "points": [[0,0],[1,1],[2,0],[3,1],[4,0]], "knots": [0,0,0,1,0.5,2,2,2]})",
     "plot {} -o OUT.svg",
     "knots[4] = 0.5 is less than knots[3] = 1; knots must be non-decreasing"},
    {"knot_count",
     R"({"type": "bspline", "order": 3, "points": [[0,0],[1,1],[2,0]], "knots": [0,0,1,1]})",
     "curve eval {}",
     "knots: 4 knots given; 3 control points of order 3 (degree 2) need n+d+1 = 6"},
    {"order_high", R"({"type": "bspline", "order": 5, "points": [[0,0],[1,1],[2,0]]})",
     "curve eval {}", "order d = 5 (degree 4) needs at least 5 control points"},
    {"degree_high", R"({"type": "bspline", "degree": 3, "points": [[0,0],[1,1],[2,0]]})",
     "curve eval {}", "order d = 4 (degree 3) needs at least 4 control points"},
    {"order_fraction", R"({"type": "bspline", "order": 2.5, "points": [[0,0],[1,1],[2,0]]})",
     "curve eval {}", "order = 2.5 is not a whole number"},
    {"multiplicity",
     R"({"type": "bspline", "order": 2, "points": [[0,0],[1,1],[2,0],[3,3]], "knots": [0,0,1,1,1,2]})",
     "curve eval {}", "knots[4] = 1 is repeated 3 times"},
    {"weight_zero", R"({"type": "bezier", "points": [[0,0],[1,1]], "weights": [1, 0]})",
     "plot {} -o OUT.png", "weights[1] = 0 is not a finite positive number"},
    {"weight_count", R"({"type": "bspline", "points": [[0,0],[1,1],[2,2]], "weights": [1, 2]})",
     "curve eval {}", "weights: 2 weights for 3 control points"},
    {"overflow", R"({"type": "bezier", "points": [[0,0],[1e999,1]]})", "curve eval {}", ""},
    {"not_number", R"({"type": "bezier", "points": [[0,0],["nan",1]]})", "curve eval {}",
     "points[1][0] is a string; expected a number"},
    {"dimension", R"({"type": "bezier", "points": [[0,0],[1,1,1]]})", "curve eval {}",
     "points[1] has 3 coordinates but points[0] has 2"},
    {"no_type", R"({"points": [[0,0],[1,1]]})", "curve eval {}", "type is missing"},
    {"bad_type", R"({"type": "nurbs", "points": [[0,0],[1,1]]})", "curve eval {}",
     "type is \"nurbs\""},
    {"unknown_field", R"({"type": "bezier", "points": [[0,0],[1,1]], "knot": "open"})",
     "curve eval {}", "unknown field \"knot\""},
    {"bad_kind", R"({"type": "bspline", "points": [[0,0],[1,1]], "knots": "clamped"})",
     "curve eval {}", "knots = \"clamped\" is not a knot kind"},
    {"list_entry",
     R"([{"type": "bezier", "points": [[0,0],[1,1]]}, {"type": "bezier", "points": []}])",
     "curve eval {}", "curves[1]: points is empty"},
    {"outside_domain", R"({"type": "bezier", "points": [[0,0],[1,1]]})", "curve eval {} --at 1.5",
     "u = 1.5 lies outside the domain [0, 1]"},
    {"nan_parameter", R"({"type": "bezier", "points": [[0,0],[1,1]]})", "curve eval {} --at nan",
     ""},
    {"repeated_points", R"({"type": "interpolating", "points": [[0,0],[1,1],[1,1]]})",
     "curve eval {}", "points[2] equals points[1]"},
    {"bad_extension", R"({"type": "bezier", "points": [[0,0],[1,1]]})", "plot {} -o OUT.pdf",
     "the output must end in .svg or .png"},
    {"unwritable", R"({"type": "bezier", "points": [[0,0],[1,1]]})",
     "plot {} -o /nonexistent/dir/out.svg", "cannot write the output"},
    {"missing_file", nullptr, "curve eval /nonexistent/curve.json", "cannot read the curve file"},
    {"overflowing_value",
     R"({"type": "bezier", "points": [[0,0],[1.7e308,1],[1.7e308,0]], "weights": [1, 1e300, 1]})",
     "curve eval {} --at 0.5", "the curve's value is not finite"},
    {"huge_order", R"({"type": "bspline", "order": 100000, "points": [[0,0],[1,1]]})",
     "curve eval {}", "order"},
    {"mesh_index_out_of_range", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 9\n", "tessellate {} -o OUT.ply",
     "vertex index 9 is out of range", ".obj"},
    {"mesh_short_off", "OFF\n3 5 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n", "tessellate {} -o OUT.obj",
     "impossible", ".off"},
    {"mesh_no_faces", "v 0 0 0\n", "tessellate {} -o OUT.obj", "holds no faces", ".obj"},
    {"bpt_truncated", "2\n1 1\n0 0 0\n1 0 0\n0 1 0\n1 1 0\n", "tessellate {} -o OUT.obj",
     "impossible", ".bpt"},
    {"surface_bad_type", R"({"type": "nurbs-patch"})", "tessellate {} -o OUT.obj",
     "type is \"nurbs-patch\""},
    {"surface_bad_knots",
     R"({"type": "bspline-surface", "count_u": 2, "count_v": 2, "order_u": 2, "order_v": 2,
      "knots_v": [0, 1, 0.5, 1], "points": [[0,0,0],[1,0,0],[0,1,0],[1,1,0]]})",
     "tessellate {} -o OUT.obj", "knots_v: knots[2] = 0.5 is less than knots[1] = 1"},
    {"surface_bad_profile",
     R"({"type": "revolution", "profile": {"type": "bspline", "order": 9, "points": [[1,0],[1,1]]}})",
     "tessellate {} -o OUT.obj", "profile: order: order d = 9"},
    {"patch_count",
     R"({"type": "bezier-patch", "degree_u": 3, "degree_v": 3, "points": [[0,0,0]]})",
     "tessellate {} -o OUT.obj", "needs (m+1)(n+1) = 16"},
    {"bad_grid", nullptr, "tessellate --teapot --grid 0x4 -o OUT.obj",
     "each count must be between 1 and 1024"},
    {"bad_grid_text", nullptr, "tessellate --teapot --grid ax4 -o OUT.obj", "expected UxV"},
    {"grid_and_tol", nullptr, "tessellate --teapot --grid 4x4 --tol 0.1 -o OUT.obj", ""},
    {"unknown_mesh_output", nullptr, "tessellate --teapot -o OUT.3ds",
     "unknown mesh format '.3ds'"},
    {"unknown_input", "x", "tessellate {} -o OUT.obj", "unknown mesh format '.txt'", ".txt"},
    {"bad_option", R"({"type": "bezier", "points": [[0,0],[1,1]]})", "curve eval {} --samples 0",
     ""},
};

void PrintTo(const BadInput& bad, std::ostream* out) {
  *out << bad.name;
}

class BadInputTest : public ::testing::TestWithParam<BadInput> {};

TEST_P(BadInputTest, ExitsWithStatusTwoAndWritesNothing) {
  const BadInput& bad = GetParam();
  std::string command = bad.command;
  fs::path file;
  if (bad.file) {
    file = write(std::string(bad.name) + bad.extension, bad.file);
    command.replace(command.find("{}"), 2, file.string());
  }
  const fs::path out = scratch() / (std::string(bad.name) + "_out");
  for (auto at = command.find("OUT"); at != std::string::npos; at = command.find("OUT")) {
    command.replace(at, 3, out.string());
  }
  const auto r = run(command);
  EXPECT_EQ(r.status, 2) << r.err;
  EXPECT_EQ(r.out, "");
  EXPECT_NE(r.err.find(bad.message), std::string::npos) << r.err;
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
  if (bad.file && std::string(bad.message).size() > 0 && std::string(bad.command).find("{}") == 0) {
    EXPECT_NE(r.err.find(file.string()), std::string::npos)
        << "the message names the file: " << r.err;
  }
  for (const char* ext : {".svg", ".png", ".pdf", ".obj", ".ply", ".3ds"}) {
    EXPECT_FALSE(fs::exists(out.string() + ext));
  }
  // No temporary file left beside the output either.
  for (const auto& entry : fs::directory_iterator(scratch())) {
    EXPECT_EQ(entry.path().filename().string().find("." + out.filename().string()),
              std::string::npos);
  }
}

INSTANTIATE_TEST_SUITE_P(Cli, BadInputTest, ::testing::ValuesIn(kBadInputs),
                         [](const auto& param_info) { return std::string(param_info.param.name); });

TEST(Tessellate, TeapotToEveryFormatWithStatistics) {
  for (const char* ext : {"obj", "off", "ply", "stl"}) {
    const fs::path out = scratch() / (std::string("teapot.") + ext);
    const auto r = run("tessellate --teapot --grid 6x6 -o " + out.string());
    ASSERT_EQ(r.status, 0) << r.err;
    EXPECT_NE(r.err.find("faces=1152"), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("boundary_loops=6 components=4"), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("manifold=yes"), std::string::npos) << r.err;
    EXPECT_GT(fs::file_size(out), 1000u);
    // The file converts back through the checked reader.
    const auto back =
        run("tessellate " + out.string() + " -o " + (scratch() / "back.off").string());
    EXPECT_EQ(back.status, 0) << back.err;
  }
}

TEST(Tessellate, TablesAndAClosedSphere) {
  const auto f =
      write("sphere.json", R"({"type": "revolution", "profile": {"type": "bspline", "order": 3,
    "knots": [0, 0, 0, 1, 1, 2, 2, 2], "points": [[0, -1], [1, -1], [1, 0], [1, 1], [0, 1]],
    "weights": [1, 0.70710678118654752, 1, 0.70710678118654752, 1]}})");
  const auto r = run("tessellate " + f.string() + " --grid 4x4 --tables -o " +
                     (scratch() / "sphere.obj").string());
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.err.find("closed=yes manifold=yes euler=2"), std::string::npos) << r.err;
  EXPECT_NE(r.out.find("# vertex table"), std::string::npos);
  EXPECT_NE(r.out.find("\nE0 V"), std::string::npos);
  EXPECT_NE(r.out.find("\nS0 E"), std::string::npos);
  EXPECT_NE(r.out.find("\nP0 "), std::string::npos);
}

TEST(Plot, AFailedRunKeepsTheOlderOutput) {
  const fs::path out = scratch() / "keep.svg";
  std::ofstream(out) << "older";
  const auto f =
      write("bad_keep.json", R"({"type": "bezier", "points": [[0,0],[1,1]], "weights": [1, -1]})");
  EXPECT_EQ(run("plot " + f.string() + " -o " + out.string()).status, 2);
  std::ifstream in(out);
  EXPECT_EQ(std::string(std::istreambuf_iterator<char>(in), {}), "older");
}

}  // namespace
