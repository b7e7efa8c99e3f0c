// The sightline program, run as a user runs it: good files give the numbers
// of the closed forms; bad input gives exit status 2, one message naming the
// file, the field and the rule, and no output file.
#include <sys/wait.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>
#include <string>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "meshing/raster.h"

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

// The program run with these arguments exactly, progress lines and all.
Run run_as_typed(const std::string& arguments) {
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

// The program run with --quiet: stderr holds its messages and summary lines
// only, however slow the machine (work over a second would add progress).
Run run(const std::string& arguments) {
  return run_as_typed(arguments + " --quiet");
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

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

TEST(Plot, JointsAreMarkedWithTheirContinuity) {
  // Two cubic Bezier curves meeting with proportional tangents (G1, not C1),
  // and a cubic B-spline with a double knot (C1).
  const auto f = write("joints.json", R"([
    {"type": "bezier", "points": [[0, 0], [1, 1], [2, 1], [3, 1]]},
    {"type": "bezier", "points": [[3, 1], [5, 1], [6, 0], [7, 1]]},
    {"type": "bspline", "order": 4, "knots": [0, 0, 0, 0, 1, 1, 2, 2, 2, 2],
     "points": [[0, 3], [1, 4], [2, 3], [3, 4], [4, 3], [5, 4]]}])");
  const fs::path out = scratch() / "joints.svg";
  auto r = run("plot " + f.string() + " --joints -o " + out.string());
  ASSERT_EQ(r.status, 0) << r.err;
  const std::string svg = slurp(out);
  EXPECT_NE(svg.find(">C0 G1<"), std::string::npos);
  EXPECT_NE(svg.find(">C1<"), std::string::npos);
  // The B-spline starts where no curve ends: no joint with the curve before it.
  EXPECT_EQ(svg.find(">break<"), std::string::npos);
  r = run("plot " + f.string() + " -o " + out.string());
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(slurp(out).find(">C1<"), std::string::npos);
}

TEST(Plot, SurfacesAreDrawnAsIsoLinesInTheChosenAxes) {
  // One bicubic patch in the plane y = 0, x in [0, 90], z in [100, 200].
  std::string bpt = "1\n3 3\n";
  for (int j = 0; j < 4; ++j)
    for (int i = 0; i < 4; ++i)
      bpt += std::to_string(30 * i) + " 0 " + std::to_string(100 + 100 * j / 3.0) + "\n";
  const auto f = write("plane.bpt", bpt);
  const fs::path out = scratch() / "plane.svg";
  auto r = run("plot " + f.string() + " --axes xz --iso-lines 2 -o " + out.string());
  ASSERT_EQ(r.status, 0) << r.err;
  std::string svg = slurp(out);
  EXPECT_NE(svg.find(">200<"), std::string::npos);        // a tick of the z axis
  EXPECT_NE(svg.find(">plane<"), std::string::npos);      // the legend names the file
  r = run("plot " + f.string() + " -o " + out.string());  // xy: a line at y = 0
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(slurp(out).find(">200<"), std::string::npos);
  EXPECT_EQ(run("plot " + f.string() + " --axes zz -o " + out.string()).status, 2);
}

TEST(Demo, WritesTheGallery) {
  const fs::path dir = scratch() / "gallery";
  const auto r = run("demo --out " + dir.string());
  ASSERT_EQ(r.status, 0) << r.err;
  for (const char* name : {"bezier", "knot_kinds", "periodic_basis", "open_basis", "continuity",
                           "nurbs_circle", "interpolation"}) {
    for (const char* ext : {".json", ".svg", ".png"})
      EXPECT_TRUE(fs::exists(dir / (std::string(name) + ext))) << name << ext;
  }
  for (const char* name : {"teapot_hidden_lines", "teapot_haloed_wireframe", "boxes_roberts"}) {
    for (const char* ext : {".svg", ".png"})
      EXPECT_GT(fs::file_size(dir / (std::string(name) + ext)), 1000u) << name << ext;
  }
  // The composed scene is written beside its drawing, and `hlr` on that file
  // gives the same drawing, with one Inkscape layer per pen.
  const auto again =
      run("hlr " + (dir / "scenes/composed.json").string() + " -o " + (dir / "again.svg").string());
  ASSERT_EQ(again.status, 0) << again.err;
  EXPECT_NE(again.err.find("objects=7 objects_culled=0"), std::string::npos) << again.err;
  const std::string svg = slurp(dir / "scene_hidden_lines.svg");
  EXPECT_EQ(slurp(dir / "again.svg"), svg);
  for (const char* layer : {"id=\"layer-pen-2\"", "id=\"layer-pen-3\"", "id=\"layer-pen-4\"",
                            "id=\"layer-pen-2-hidden\"", "id=\"visible-silhouette\""})
    EXPECT_NE(svg.find(layer), std::string::npos) << layer;
  EXPECT_EQ(run("render " + (dir / "scenes/composed.json").string() + " -o " +
                (dir / "again.png").string())
                .status,
            0);
}

// The segments of an SVG's polylines, each oriented.
std::vector<std::array<double, 4>> svg_segments(const std::string& svg) {
  std::vector<std::array<double, 4>> out;
  for (std::size_t at = svg.find("points=\""); at != std::string::npos;
       at = svg.find("points=\"", at + 1)) {
    std::istringstream in(svg.substr(at + 8, svg.find('"', at + 8) - at - 8));
    std::vector<std::pair<double, double>> p;
    double x, y;
    char comma;
    while (in >> x >> comma >> y) p.emplace_back(x, y);
    for (std::size_t i = 1; i < p.size(); ++i) {
      auto a = p[i - 1], b = p[i];
      if (b < a) std::swap(a, b);
      out.push_back({a.first, a.second, b.first, b.second});
    }
  }
  return out;
}

TEST(Scene, ASceneFileDrawsAndRendersAsItsGeometryMergedByHand) {
  // Given boxes moved, turned and mirrored in a scene file, and the same
  // boxes merged by hand into one OBJ file,
  const fs::path dir = scratch() / "merged";
  fs::create_directories(dir);
  {
    std::ofstream box(dir / "box.off");
    box << "OFF\n8 6 0\n0 0 0\n1 0 0\n1 1 0\n0 1 0\n0 0 1\n1 0 1\n1 1 1\n0 1 1\n"
           "4 0 3 2 1\n4 4 5 6 7\n4 0 1 5 4\n4 1 2 6 5\n4 2 3 7 6\n4 3 0 4 7\n";
    std::ofstream scene(dir / "scene.json");
    scene << R"({"objects": [
      {"mesh": "box.off", "transform": [{"translate": [2, 0, 0]}]},
      {"transform": [{"translate": [0, 3, 0]}], "group": [
        {"mesh": "box.off", "transform": [{"rotate": [0, 0, 1, 90]}]},
        {"mesh": "box.off", "transform": [{"scale": [-1, 1, 1]}, {"translate": [-2, 0, 0]}]}]}]})";
  }
  const double p[8][3] = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0},
                          {0, 0, 1}, {1, 0, 1}, {1, 1, 1}, {0, 1, 1}};
  const int q[6][4] = {{0, 3, 2, 1}, {4, 5, 6, 7}, {0, 1, 5, 4},
                       {1, 2, 6, 5}, {2, 3, 7, 6}, {3, 0, 4, 7}};
  {
    std::ofstream obj(dir / "merged.obj");
    for (int i = 0; i < 8; ++i)
      obj << "v " << p[i][0] + 2 << " " << p[i][1] << " " << p[i][2] << "\n";
    for (int i = 0; i < 8; ++i)
      obj << "v " << -p[i][1] << " " << p[i][0] + 3 << " " << p[i][2] << "\n";
    for (int i = 0; i < 8; ++i)
      obj << "v " << -p[i][0] - 2 << " " << p[i][1] + 3 << " " << p[i][2] << "\n";
    for (int box = 0; box < 3; ++box)
      for (const auto& f : q) {
        obj << "f";
        for (int k = 0; k < 4; ++k) obj << " " << 8 * box + f[box == 2 ? 3 - k : k] + 1;
        obj << "\n";
      }
  }
  // When both are drawn and rendered with the framing left to sightline,
  for (const char* input : {"scene.json", "merged.obj"}) {
    const std::string stem = (dir / input).replace_extension("").string();
    ASSERT_EQ(run("hlr " + (dir / input).string() + " --hidden dashed -o " + stem + ".svg").status,
              0);
    ASSERT_EQ(run("render " + (dir / input).string() + " -o " + stem + ".png").status, 0);
  }
  // then the drawings hold the same segments
  const auto a = svg_segments(slurp(dir / "scene.svg")),
             b = svg_segments(slurp(dir / "merged.svg"));
  ASSERT_EQ(a.size(), b.size());
  ASSERT_GT(a.size(), 20u);
  std::vector<char> used(b.size(), 0);
  for (const auto& s : a) {
    bool found = false;
    for (std::size_t j = 0; j < b.size() && !found; ++j) {
      bool near = !used[j];
      for (int k = 0; k < 4; ++k) near = near && std::abs(s[k] - b[j][k]) <= 1e-3;
      if (near) {
        used[j] = 1;
        found = true;
      }
    }
    ASSERT_TRUE(found) << s[0] << "," << s[1] << " " << s[2] << "," << s[3];
  }
  // and the images the same pixels (a few on edges may tie differently).
  const auto x = sightline::meshing::read_raster(dir / "scene.png"),
             y = sightline::meshing::read_raster(dir / "merged.png");
  ASSERT_EQ(x.raster.values.size(), y.raster.values.size());
  std::size_t differing = 0;
  for (std::size_t i = 0; i < x.raster.values.size(); ++i)
    differing += std::abs(x.raster.values[i] - y.raster.values[i]) > 1.5f / 255.0f;
  EXPECT_LE(differing, x.raster.values.size() / 1000);
}

// One row of tests/data/bad_inputs.tsv.
struct BadInput {
  std::string name;
  std::string input;    // a file in tests/data/bad/, or empty
  std::string command;  // {} is the input, OUT the output stem
  int status = 2;       // 2: refused; 0: handled
  std::string message;  // a fragment of stderr; {} is the input path
};

void PrintTo(const BadInput& bad, std::ostream* out) {
  *out << bad.name;
}

std::vector<BadInput> bad_inputs() {
  std::ifstream in(std::string(SIGHTLINE_TEST_DATA) + "/bad_inputs.tsv");
  std::vector<BadInput> rows;
  std::string line;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#') continue;
    std::vector<std::string> fields;
    std::size_t start = 0;
    for (std::size_t tab; (tab = line.find('\t', start)) != std::string::npos; start = tab + 1) {
      fields.push_back(line.substr(start, tab - start));
    }
    fields.push_back(line.substr(start));
    if (fields.size() != 5) {
      ADD_FAILURE() << "bad_inputs.tsv: a row needs 5 tab-separated fields: " << line;
      continue;
    }
    rows.push_back(
        {fields[0], fields[1] == "-" ? "" : fields[1], fields[2], std::stoi(fields[3]), fields[4]});
  }
  return rows;
}

void replace_all(std::string& text, const std::string& from, const std::string& to) {
  for (auto at = text.find(from); at != std::string::npos; at = text.find(from, at + to.size())) {
    text.replace(at, from.size(), to);
  }
}

class BadInputTest : public ::testing::TestWithParam<BadInput> {};

TEST_P(BadInputTest, ExitsWithItsStatusAndLosesNothing) {
  const BadInput& bad = GetParam();
  const std::string input =
      bad.input.empty() ? std::string() : std::string(SIGHTLINE_TEST_DATA) + "/bad/" + bad.input;
  const fs::path dir = scratch() / bad.name;
  fs::create_directories(dir);
  const std::string stem = (dir / "out").string();
  std::string command = bad.command;
  replace_all(command, "{}", input);
  replace_all(command, "OUT", stem);
  // An older output at the output path: a failed run must leave it as it was.
  std::string output;
  const auto at = command.find(stem);
  if (at != std::string::npos) {
    const auto end = command.find(' ', at);
    output = command.substr(at, end == std::string::npos ? std::string::npos : end - at);
    std::ofstream(output) << "older";
  }
  const auto r = run(command);
  EXPECT_EQ(r.status, bad.status) << r.err;
  std::string message = bad.message;
  replace_all(message, "{}", input);
  EXPECT_NE(r.err.find(message), std::string::npos)
      << "expected: " << message << "\ngot: " << r.err;
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
  if (!output.empty()) {
    if (bad.status == 0) {
      EXPECT_NE(slurp(output), "older");
    } else {
      EXPECT_EQ(slurp(output), "older");
    }
  }
  if (bad.status != 0) {
    EXPECT_EQ(r.out, "");
  }
  // No temporary file is left beside the output.
  for (const auto& entry : fs::directory_iterator(dir)) {
    EXPECT_EQ(entry.path().filename().string().rfind(".out", 0), std::string::npos) << entry.path();
  }
}

INSTANTIATE_TEST_SUITE_P(Table, BadInputTest, ::testing::ValuesIn(bad_inputs()),
                         [](const auto& param_info) { return param_info.param.name; });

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

TEST(Hlr, TeapotAsLayeredPlotterSvgWithASummary) {
  const fs::path out = scratch() / "teapot_hlr.svg";
  const auto r = run("hlr --teapot --hidden dashed --size 640x480 -o " + out.string());
  ASSERT_EQ(r.status, 0) << r.err;
  const std::string svg = slurp(out);
  EXPECT_NE(svg.find("width=\"640\" height=\"480\" viewBox=\"0 0 640 480\""), std::string::npos);
  EXPECT_NE(svg.find("<g id=\"visible\" inkscape:groupmode=\"layer\""), std::string::npos);
  EXPECT_NE(
      svg.find(
          "id=\"visible-silhouette\" inkscape:groupmode=\"layer\" inkscape:label=\"silhouette\""),
      std::string::npos);
  EXPECT_NE(svg.find("<g id=\"hidden\" class=\"hidden\""), std::string::npos);
  EXPECT_NE(svg.find("stroke-dasharray"), std::string::npos);
  for (const char* key : {"algorithm=appel", "edges=", "visible_px=", "hidden_px=", "total_ms="})
    EXPECT_NE(r.err.find(key), std::string::npos) << key << " in " << r.err;
}

TEST(Hlr, ContoursAreDrawnInTheirOwnLayerAndTheSceneFileAsksForThem) {
  const fs::path out = scratch() / "teapot_contours.svg";
  auto r = run("hlr --teapot --contours 0.25 --hidden dashed -o " + out.string());
  ASSERT_EQ(r.status, 0) << r.err;
  std::string svg = slurp(out);
  EXPECT_NE(svg.find("id=\"visible-contour\" inkscape:groupmode=\"layer\""), std::string::npos);
  EXPECT_NE(svg.find("<g id=\"hidden\" class=\"hidden\""), std::string::npos);
  // The same from a scene file, on the object's own pen.
  const auto scene = write("contours_scene.json", R"({"objects": [
    {"name": "pot", "teapot": {}, "layer": "blue", "contours": {"interval": 0.25}}]})");
  r = run("hlr " + scene.string() + " -o " + out.string());
  ASSERT_EQ(r.status, 0) << r.err;
  svg = slurp(out);
  EXPECT_NE(svg.find("inkscape:label=\"blue\""), std::string::npos);
  r = run("hlr " + scene.string() + " --contours 100 -o " + out.string());  // one level: z = 0
  ASSERT_EQ(r.status, 0) << r.err;
}

TEST(Hlr, IsoAndIntersectionLinesAreDrawnInTheirOwnLayers) {
  const fs::path out = scratch() / "teapot_iso.svg";
  auto r = run("hlr --teapot --iso 4x3 --intersections -o " + out.string());
  ASSERT_EQ(r.status, 0) << r.err;
  std::string svg = slurp(out);
  EXPECT_NE(svg.find("id=\"visible-iso\" inkscape:groupmode=\"layer\""), std::string::npos);
  EXPECT_NE(svg.find("id=\"visible-intersection\" inkscape:groupmode=\"layer\""),
            std::string::npos);
  // Without them, neither layer.
  r = run("hlr --teapot -o " + out.string());
  ASSERT_EQ(r.status, 0) << r.err;
  svg = slurp(out);
  EXPECT_EQ(svg.find("visible-iso"), std::string::npos);
  EXPECT_EQ(svg.find("visible-intersection"), std::string::npos);
  // The same from a scene file; --grid keeps the file's iso lines.
  const auto scene = write("iso_scene.json", R"({"objects": [
    {"name": "pot", "teapot": {"grid": [6, 6], "iso": [2, 2]}, "layer": "red"}],
    "drawing": {"intersections": true}})");
  r = run("hlr " + scene.string() + " --grid 5x5 -o " + out.string());
  ASSERT_EQ(r.status, 0) << r.err;
  svg = slurp(out);
  EXPECT_NE(svg.find("inkscape:label=\"red\""), std::string::npos);
  const auto plain = write("plain_scene.json", R"({"objects": [
    {"name": "pot", "teapot": {"grid": [6, 6]}, "layer": "red"}]})");
  const fs::path plain_out = scratch() / "teapot_plain.svg";
  r = run("hlr " + plain.string() + " --grid 5x5 -o " + plain_out.string());
  ASSERT_EQ(r.status, 0) << r.err;
  auto strokes = [](const std::string& text) {
    std::size_t n = 0;
    for (std::size_t at = text.find("<polyline"); at != std::string::npos;
         at = text.find("<polyline", at + 1))
      ++n;
    return n;
  };
  EXPECT_GT(strokes(svg), strokes(slurp(plain_out)) + 10);
}

TEST(Hlr, HatchFamiliesAreDrawnOnPensOfTheirOwn) {
  const fs::path out = scratch() / "teapot_hatch.svg";
  auto r = run("hlr --teapot --hatch -o " + out.string());
  ASSERT_EQ(r.status, 0) << r.err;
  std::string svg = slurp(out);
  for (const char* layer : {"hatch-1", "hatch-2", "hatch-3"})
    EXPECT_NE(svg.find(std::string("inkscape:label=\"") + layer + "\""), std::string::npos)
        << layer;
  const auto scene = write("hatch_scene.json", R"({"objects": [{"teapot": {}}],
    "lights": {"ambient": 0.1, "sun": [{"direction": [1, -1, 2]}]},
    "drawing": {"hatch": {"spacing": 6, "angles": [30], "levels": [0.5]}}})");
  r = run("hlr " + scene.string() + " -o " + out.string());
  ASSERT_EQ(r.status, 0) << r.err;
  svg = slurp(out);
  EXPECT_NE(svg.find("inkscape:label=\"hatch-1\""), std::string::npos);
  EXPECT_EQ(svg.find("inkscape:label=\"hatch-2\""), std::string::npos);
}

TEST(Hlr, PageOutputIsInMillimetresAndCentred) {
  const fs::path out = scratch() / "teapot_a4.svg";
  const auto r = run("hlr --teapot --page a4 --margin 15 --stroke 0.3 -o " + out.string());
  ASSERT_EQ(r.status, 0) << r.err;
  const std::string svg = slurp(out);
  EXPECT_NE(svg.find("width=\"210mm\" height=\"297mm\" viewBox=\"0 0 210 297\""),
            std::string::npos);
  EXPECT_NE(svg.find("stroke-width=\"0.3\""), std::string::npos);
}

TEST(Hlr, RobertsAndAppelDrawTheSameConvexScene) {
  const auto f = write(
      "two_boxes.obj",
      "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nv 0 0 1\nv 1 0 1\nv 1 1 1\nv 0 1 1\n"
      "f 1 4 3 2\nf 5 6 7 8\nf 1 2 6 5\nf 2 3 7 6\nf 3 4 8 7\nf 4 1 5 8\n"
      "v 2 0.5 0\nv 3 0.5 0\nv 3 1.5 0\nv 2 1.5 0\nv 2 0.5 2\nv 3 0.5 2\nv 3 1.5 2\nv 2 1.5 2\n"
      "f 9 12 11 10\nf 13 14 15 16\nf 9 10 14 13\nf 10 11 15 14\nf 11 12 16 15\nf 12 9 13 16\n");
  std::string visible[2];
  int k = 0;
  for (const char* algorithm : {"appel", "roberts"}) {
    const auto r = run("hlr " + f.string() + " --algorithm " + algorithm + " --eye 6,-5,4 -o " +
                       (scratch() / (std::string(algorithm) + ".svg")).string());
    ASSERT_EQ(r.status, 0) << r.err;
    const auto at = r.err.find("visible_px=");
    visible[k++] = r.err.substr(at, r.err.find(' ', at) - at);
  }
  EXPECT_EQ(visible[0], visible[1]);
}

TEST(Hlr, CurveFilesAreDrawnAsTheirCurvesInTheirOwnLayer) {
  const auto f = write("space_curve.json",
                       R"({"curves": [{"type": "bspline", "order": 3,
      "points": [[0, 0, 0], [1, 0, 1], [1, 1, 2], [0, 1, 3]]}]})");
  const fs::path out = scratch() / "space_curve.svg";
  const auto r = run("hlr " + f.string() + " -o " + out.string());
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(slurp(out).find("id=\"visible-curve\""), std::string::npos);
  EXPECT_NE(r.err.find("hidden_px=0.0"), std::string::npos) << r.err;
}

TEST(Render, EverySolverGivesTheSameFacesAndOneStatsLine) {
  // Given the teapot rendered by each solver with its visibility buffer,
  std::vector<float> reference;
  for (const char* solver :
       {"zbuffer", "depth-sort", "bsp", "scanline", "warnock", "weiler-atherton", "raycast"}) {
    SCOPED_TRACE(solver);
    const fs::path image = scratch() / (std::string(solver) + ".png");
    const fs::path ids = scratch() / (std::string(solver) + "_ids.exr");
    const auto r = run(std::string("render --teapot --size 120x90 --stats --solver ") + solver +
                       " --ids " + ids.string() + " -o " + image.string());
    ASSERT_EQ(r.status, 0) << r.err;
    // Then the summary is one line of key=value pairs with the issue's keys,
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
    for (const std::string& key :
         {std::string("solver=") + solver, std::string(" triangles="), std::string(" build_ms="),
          std::string(" solve_ms="), std::string(" shade_ms=")})
      EXPECT_NE(r.err.find(key), std::string::npos) << key << " in " << r.err;
    // and the faces seen are the z-buffer's (a pixel centre on an edge may
    // go either way).
    const auto buffer = sightline::meshing::read_raster(ids);
    ASSERT_EQ(buffer.raster.channels, 2);
    std::vector<float> faces;
    for (int y = 0; y < buffer.raster.height; ++y)
      for (int x = 0; x < buffer.raster.width; ++x) faces.push_back(buffer.raster.at(x, y, 0));
    if (reference.empty()) {
      reference = faces;
      EXPECT_GT(std::count_if(faces.begin(), faces.end(), [](float f) { return f >= 0.0f; }), 500);
      continue;
    }
    int differ = 0;
    for (std::size_t i = 0; i < faces.size(); ++i) differ += faces[i] != reference[i];
    EXPECT_LE(differ, 10);
  }
}

namespace help {

// The lines of a --help text's section that starts with `title` (up to the
// first empty line), without their indentation.
std::vector<std::string> section(const std::string& text, const std::string& title) {
  std::vector<std::string> lines;
  std::istringstream in(text);
  std::string line;
  bool inside = false;
  while (std::getline(in, line)) {
    if (inside && line.find_first_not_of(' ') == std::string::npos) break;
    if (inside) lines.push_back(line.substr(line.find_first_not_of(' ')));
    if (line == title) inside = true;
  }
  return lines;
}

// Every command of the program, found from the "Subcommands:" sections.
void commands(const std::string& command, std::vector<std::string>& out) {
  out.push_back(command);
  const auto r = run(command + " --help");
  for (const auto& line : section(r.out, "Subcommands:"))
    commands(command + (command.empty() ? "" : " ") + line.substr(0, line.find(' ')), out);
}

}  // namespace help

TEST(Help, EveryCommandEndsWithExamplesThatWorkWhenPasted) {
  std::vector<std::string> commands;
  help::commands("", commands);
  EXPECT_GE(commands.size(), 18u);  // the program, 7 subcommands, eval and 10 fractal kinds
  const fs::path dir = scratch() / "examples";
  fs::create_directories(dir);
  const std::string cd = "cd " + dir.string() + " && ";
  ASSERT_EQ(run("demo --out " + (dir / "out").string()).status, 0);  // what examples may read
  for (const auto& command : commands) {
    SCOPED_TRACE("sightline " + command);
    const auto r = run(command + " --help");
    ASSERT_EQ(r.status, 0);
    EXPECT_NE(r.out.find("Exit status: 0 on success; 2 on bad input"), std::string::npos);
    const auto examples = help::section(r.out, "Examples:");
    EXPECT_GE(examples.size(), 2u);
    EXPECT_LE(examples.size(), 3u);
    for (const auto& example : examples) {
      ASSERT_EQ(example.rfind("sightline ", 0), 0u) << example;
      const int raw = std::system((cd + std::string(SIGHTLINE_BINARY) + example.substr(9) +
                                   " >/dev/null 2>" + (dir / "err.txt").string())
                                      .c_str());
      EXPECT_TRUE(WIFEXITED(raw) && WEXITSTATUS(raw) == 0) << example;
    }
  }
}

TEST(Help, VersionNamesTheReleaseAndTheRevision) {
  const auto r = run("--version");
  ASSERT_EQ(r.status, 0);
  EXPECT_EQ(r.out.rfind("sightline 0.", 0), 0u) << r.out;
  const auto at = r.out.find("(git revision ");
  ASSERT_NE(at, std::string::npos) << r.out;
  EXPECT_GT(r.out.find(')', at), at + 15) << r.out;  // a revision, not an empty one
}

TEST(Progress, WorkOverASecondShowsPlainLinesInALogAndNothingWithQuiet) {
  // The filled Julia set of the rabbit at 12000 iterations: its interior takes seconds.
  const std::string command =
      "fractal julia --c -0.123,0.745 --iterations 12000 -o " + (scratch() / "slow.png").string();
  const auto shown = run_as_typed(command);
  ASSERT_EQ(shown.status, 0) << shown.err;
  EXPECT_NE(shown.err.find("sightline: escape time "), std::string::npos) << shown.err;
  EXPECT_NE(shown.err.find("sightline: escape time done in "), std::string::npos) << shown.err;
  EXPECT_EQ(shown.err.find('\r'), std::string::npos);  // not a terminal: no bar redrawn
  const auto quiet = run_as_typed(command + " --quiet");
  ASSERT_EQ(quiet.status, 0) << quiet.err;
  EXPECT_EQ(quiet.err, "");
}

TEST(Demo, ThePageShowsEveryPictureAndEachCommandMakesItsPictureAgain) {
  const fs::path dir = scratch() / "page";
  ASSERT_EQ(run("demo --out " + dir.string()).status, 0);
  const std::string page = slurp(dir / "index.html");
  ASSERT_EQ(page.rfind("<!DOCTYPE html>", 0), 0u);
  EXPECT_EQ(page.find("<script"), std::string::npos);  // nothing needed to see the pictures
  // Every picture and every linked file is there.
  std::size_t pictures = 0;
  for (const std::string attribute : {"src=\"", "href=\""}) {
    for (auto at = page.find(attribute); at != std::string::npos;
         at = page.find(attribute, at + 1)) {
      const auto begin = at + attribute.size();
      const std::string file = page.substr(begin, page.find('"', begin) - begin);
      EXPECT_TRUE(fs::is_regular_file(dir / file)) << file;
      pictures += attribute == "src=\"";
    }
  }
  EXPECT_GE(pictures, 30u);
  // Each command shown, run again in the folder, writes the same bytes.
  int commands = 0;
  for (auto at = page.find("<code>sightline "); at != std::string::npos;
       at = page.find("<code>sightline ", at + 1)) {
    const auto begin = at + 16;
    const std::string command = page.substr(begin, page.find("</code>", begin) - begin);
    if (command.find(" -o ") == std::string::npos) continue;
    const std::string output = command.substr(command.rfind(" -o ") + 4);
    const std::string before = slurp(dir / output);
    const int raw = std::system(("cd " + dir.string() + " && " + SIGHTLINE_BINARY + " " + command +
                                 " --quiet >/dev/null 2>&1")
                                    .c_str());
    ASSERT_TRUE(WIFEXITED(raw) && WEXITSTATUS(raw) == 0) << command;
    EXPECT_EQ(slurp(dir / output), before) << command;
    ++commands;
  }
  EXPECT_GE(commands, 10);
}

namespace chromium {

// The page with a check added that, once everything has loaded, writes into
// the title how many images there are and which did not decode.
std::string checked(const std::string& page) {
  const std::string check =
      "<script>\nwindow.addEventListener('load', () => {\n"
      "  const images = Array.from(document.images);\n"
      "  const broken = images.filter(i => !(i.complete && i.naturalWidth > 0))\n"
      "                       .map(i => i.getAttribute('src'));\n"
      "  document.title = 'images=' + images.length + ' broken=' + broken.length + ' ' +\n"
      "                   broken.join(',');\n"
      "});\n</script>\n</body>";
  std::string out = page;
  out.replace(out.rfind("</body>"), 7, check);
  return out;
}

// The title of `page` (in `dir`) after headless Chromium has loaded it.
std::string title(const fs::path& dir, const std::string& page) {
  const fs::path file = dir / "chromium_check.html";
  std::ofstream(file) << checked(page);
  const fs::path dom = dir / "chromium_dom.html";
  const std::string command =
      "chromium --headless --no-sandbox --disable-gpu --disable-dev-shm-usage "
      "--virtual-time-budget=30000 --dump-dom file://" +
      fs::absolute(file).string() + " >" + dom.string() + " 2>/dev/null";
  if (std::system(command.c_str()) != 0) return "chromium failed";
  const std::string text = slurp(dom);
  const auto begin = text.find("<title>"), end = text.find("</title>");
  return begin == std::string::npos || end == std::string::npos
             ? "no title"
             : text.substr(begin + 7, end - begin - 7);
}

}  // namespace chromium

TEST(Demo, EveryPictureOnThePageDecodesInHeadlessChromium) {
  ASSERT_EQ(std::system("command -v chromium >/dev/null"), 0)
      << "headless Chromium is needed: scripts/setup.sh --tests installs it";
  const fs::path dir = scratch() / "browser";
  ASSERT_EQ(run("demo --out " + dir.string()).status, 0);
  const std::string page = slurp(dir / "index.html");
  std::size_t images = 0;
  for (auto at = page.find("<img "); at != std::string::npos; at = page.find("<img ", at + 1))
    ++images;
  EXPECT_EQ(chromium::title(dir, page), "images=" + std::to_string(images) + " broken=0 ");
  // The check itself sees a picture that does not decode.
  std::ofstream(dir / "not_a_picture.png") << "not a PNG";
  EXPECT_EQ(chromium::title(dir,
                            "<!DOCTYPE html><html><body><img src=\"not_a_picture.png\">"
                            "<img src=\"bezier.svg\"></body></html>"),
            "images=2 broken=1 not_a_picture.png");
}

// GDAL's gdaldem is the reference for hillshading: the same float elevation
// raster (no georeferencing: cells one unit apart) through both, with edges
// computed, under four suns and exaggerations and a cell size, must agree
// within one grey level at every pixel, borders and corners included; and
// with north up, against the raster georeferenced north up.
TEST(Hillshade, AgreesWithGdaldemWithinOneGreyLevel) {
  ASSERT_EQ(std::system("command -v gdaldem >/dev/null"), 0)
      << "GDAL's gdaldem is needed: scripts/setup.sh --tests installs it";
  const fs::path dir = scratch() / "hillshade";
  fs::create_directories(dir);
  // Rough heights: a sum of waves and random bumps, 53 x 37 samples.
  sightline::meshing::Raster heights(53, 37, 1);
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> bump(-2.0, 2.0);
  for (int y = 0; y < heights.height; ++y)
    for (int x = 0; x < heights.width; ++x)
      heights.at(x, y) =
          float(20.0 * std::sin(0.21 * x) * std::cos(0.17 * y) + 0.3 * x + bump(rng));
  const fs::path dem = dir / "dem.tif";
  sightline::meshing::RasterWriteOptions floats;
  floats.format = sightline::meshing::SampleFormat::float32;
  sightline::meshing::write_raster(heights, dem, floats);
  // The same raster georeferenced north up (rows running south), for --north top.
  const fs::path north_up = dir / "dem_north_up.tif";
  ASSERT_EQ(
      std::system(("gdal_translate -q -a_ullr 0 37 53 0 " + dem.string() + " " + north_up.string())
                      .c_str()),
      0);
  const struct {
    std::string ours, gdal;
    fs::path gdal_input;
  } cases[] = {{"", "", dem},
               {"--azimuth 100 --altitude 20 --z-factor 3", "-az 100 -alt 20 -z 3", dem},
               {"--azimuth 0 --altitude 70 --z-factor 0.5", "-az 0 -alt 70 -z 0.5", dem},
               {"--azimuth 225 --altitude 5", "-az 225 -alt 5", dem},
               {"--cell-size 2.5", "-s 2.5", dem},
               {"--north top --azimuth 300 --z-factor 2", "-az 300 -z 2", north_up}};
  for (const auto& c : cases) {
    SCOPED_TRACE(c.ours);
    const fs::path ours = dir / "ours.tif", theirs = dir / "gdal.tif";
    ASSERT_EQ(run("hillshade " + dem.string() + " " + c.ours + " -o " + ours.string()).status, 0);
    ASSERT_EQ(std::system(("gdaldem hillshade -q -compute_edges " + c.gdal + " " +
                           c.gdal_input.string() + " " + theirs.string())
                              .c_str()),
              0);
    const auto a = sightline::meshing::read_raster(ours).raster;
    const auto b = sightline::meshing::read_raster(theirs).raster;
    ASSERT_EQ(a.width, b.width);
    ASSERT_EQ(a.height, b.height);
    int worst = 0, differing = 0;
    for (int y = 0; y < a.height; ++y)
      for (int x = 0; x < a.width; ++x) {
        const int d =
            std::abs(int(std::lround(255.0 * a.at(x, y))) - int(std::lround(255.0 * b.at(x, y))));
        worst = std::max(worst, d);
        differing += d > 0;
      }
    EXPECT_LE(worst, 1);
    EXPECT_LT(differing, a.width * a.height / 100);
  }
}

// Given a terrain over [-2, 2]^2 with heights times 0.6, written once as
// float heights and once as its relief,
// Then `fractal terrain --hillshade` is `hillshade` of those heights with
// north up and cells 4 / (N - 1) apart, pixel for pixel; a mesh output or
// cells that are not square are refused.
TEST(Hillshade, OfAFractalTerrainIsTheReliefOfItsHeights) {
  const fs::path dir = scratch() / "terrain_relief";
  fs::create_directories(dir);
  const std::string terrain = "fractal terrain --size 65 --seed 4 --scale 2,2,0.6 ";
  ASSERT_EQ(run(terrain + "-o " + (dir / "heights.exr").string()).status, 0);
  ASSERT_EQ(
      run(terrain + "--hillshade --azimuth 280 --altitude 30 -o " + (dir / "direct.png").string())
          .status,
      0);
  ASSERT_EQ(run("hillshade " + (dir / "heights.exr").string() +
                " --north top --azimuth 280 --altitude 30 --cell-size 0.0625 -o " +
                (dir / "relief.png").string())
                .status,
            0);
  const auto a = sightline::meshing::read_raster(dir / "direct.png").raster;
  const auto b = sightline::meshing::read_raster(dir / "relief.png").raster;
  ASSERT_EQ(a.width, 65);
  ASSERT_EQ(a.values, b.values);
  EXPECT_EQ(run(terrain + "--hillshade -o " + (dir / "t.ply").string()).status, 2);
  EXPECT_EQ(
      run("fractal terrain --size 65 --scale 2,1,1 --hillshade -o " + (dir / "t.png").string())
          .status,
      2);
}
