#include "visibility/svg_writer.h"

#include <gtest/gtest.h>

namespace sightline::visibility {
namespace {

int count(const std::string& text, const std::string& what) {
  int n = 0;
  for (auto at = text.find(what); at != std::string::npos; at = text.find(what, at + 1)) ++n;
  return n;
}

TEST(SvgWriter, WritesEachItemInImageCoordinates) {
  Figure figure;
  figure.width = 200;
  figure.height = 100;
  Path path;
  path.points = {{0, 0}, {10.5, 20.25}};
  path.stroke = Stroke{{1, 0, 0}, 2.0, {4, 2}, 1.0};
  figure.items.push_back(path);
  path.closed = true;
  path.fill = Color{0, 0, 1};
  figure.items.push_back(path);
  figure.items.push_back(Circle{{5, 6}, 2.5, std::nullopt, Color{0, 0, 0}});
  Label label;
  label.position = {1, 2};
  label.text = "B<&>";
  label.subscript = "0,3";
  figure.items.push_back(label);
  const std::string svg = to_svg(figure);
  EXPECT_NE(svg.find("viewBox=\"0 0 200 100\""), std::string::npos);
  EXPECT_EQ(count(svg, "<polyline points=\"0,0 10.5,20.25\""), 1);
  EXPECT_EQ(count(svg, "<polygon points=\"0,0 10.5,20.25\""), 1);
  EXPECT_NE(svg.find("stroke=\"#ff0000\" stroke-width=\"2\" stroke-dasharray=\"4 2\""),
            std::string::npos);
  EXPECT_NE(svg.find("<circle cx=\"5\" cy=\"6\" r=\"2.5\" fill=\"#000000\""), std::string::npos);
  EXPECT_NE(svg.find(">B&lt;&amp;&gt;<tspan"), std::string::npos);
  EXPECT_NE(svg.find(">0,3</tspan>"), std::string::npos);
}

}  // namespace
}  // namespace sightline::visibility
