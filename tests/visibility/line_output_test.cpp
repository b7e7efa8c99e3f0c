// Plotter output: chaining, merging, pen ordering, haloed lines and the
// layered SVG.
#include <cmath>
#include <string>

#include <gtest/gtest.h>

#include "visibility/chain_polylines.h"
#include "visibility/haloed_lines.h"
#include "visibility/hidden_line_svg.h"

namespace sightline::visibility {
namespace {

LinePiece piece(glm::dvec2 a, glm::dvec2 b, EdgeKind kind = EdgeKind::silhouette) {
  return {a, b, kind, 0.0, 0.0};
}

TEST(ChainPolylines, ASquareOfFourPiecesIsOneClosedPolyline) {
  const std::vector<LinePiece> pieces = {piece({0, 0}, {10, 0}), piece({10, 10}, {10, 0}),
                                         piece({10, 10}, {0, 10}), piece({0, 0}, {0, 10})};
  ChainReport report;
  const auto lines = chain_polylines(pieces, {}, &report);
  ASSERT_EQ(lines.size(), 1u);
  EXPECT_EQ(lines[0].points.size(), 5u);
  EXPECT_EQ(lines[0].points.front(), lines[0].points.back());
}

TEST(ChainPolylines, OverlappingPiecesAreDrawnOnce) {
  // Two copies of one edge, and two pieces of a line that overlap by 3.
  const std::vector<LinePiece> pieces = {piece({0, 0}, {10, 0}), piece({10, 0}, {0, 0}),
                                         piece({0, 5}, {7, 5}), piece({4, 5}, {12, 5})};
  ChainReport report;
  const auto lines = chain_polylines(pieces, {}, &report);
  ASSERT_EQ(lines.size(), 2u);
  double length = 0.0;
  for (const auto& l : lines)
    for (std::size_t i = 1; i < l.points.size(); ++i)
      length += glm::length(l.points[i] - l.points[i - 1]);
  EXPECT_NEAR(length, 10.0 + 12.0, 1e-9);
  EXPECT_EQ(report.pieces_merged, 2u);
}

TEST(ChainPolylines, ShortPiecesAreDroppedAndKindsStaySeparate) {
  const std::vector<LinePiece> pieces = {piece({0, 0}, {0.01, 0}),
                                         piece({5, 5}, {6, 5}, EdgeKind::crease),
                                         piece({6, 5}, {7, 5}, EdgeKind::boundary)};
  ChainReport report;
  const auto lines = chain_polylines(pieces, {}, &report);
  EXPECT_EQ(report.pieces_dropped, 1u);
  ASSERT_EQ(lines.size(), 2u);
  EXPECT_NE(lines[0].kind, lines[1].kind);
}

TEST(ChainPolylines, OrderingShortensThePenTravel) {
  // A row of short strokes given in a scrambled order.
  std::vector<LinePiece> pieces;
  for (int i : {7, 2, 9, 0, 5, 3, 8, 1, 6, 4})
    pieces.push_back(piece({10.0 * i, 0}, {10.0 * i + 5, 0}));
  ChainReport report;
  const auto lines = chain_polylines(pieces, {}, &report);
  EXPECT_EQ(lines.size(), 10u);
  EXPECT_LT(report.travel_after, report.travel_before);
  EXPECT_NEAR(report.travel_after, 9 * 5.0, 1e-9);  // left to right, gaps of 5
  EXPECT_GT(report.travel_before, 200.0);           // back and forth as given
}

TEST(HaloedLines, TheBackLineIsCutAroundTheFrontOne) {
  // A horizontal back line crossed at a right angle by a nearer vertical one.
  const std::vector<LinePiece> pieces = {{{0, 0}, {100, 0}, EdgeKind::crease, -0.5, -0.5},
                                         {{50, -50}, {50, 50}, EdgeKind::crease, -0.9, -0.9}};
  const auto out = haloed_lines(pieces, 4.0);
  ASSERT_EQ(out.size(), 3u);  // the back line in two pieces, the front one whole
  double back = 0.0;
  for (const auto& p : out)
    if (p.a.y == 0.0 && p.b.y == 0.0) back += glm::length(p.b - p.a);
  EXPECT_NEAR(back, 100.0 - 8.0, 1e-9);
}

TEST(HaloedLines, LinesMeetingAtAnEndAreLeftAlone) {
  const std::vector<LinePiece> pieces = {{{0, 0}, {10, 0}, EdgeKind::crease, -0.5, -0.5},
                                         {{10, 0}, {10, 10}, EdgeKind::crease, -0.9, -0.9}};
  EXPECT_EQ(haloed_lines(pieces, 3.0).size(), 2u);
}

TEST(HiddenLineSvg, LayersPerKindAndADashedHiddenGroup) {
  const std::vector<Polyline> visible = {{{{0, 0}, {5, 5}}, EdgeKind::silhouette},
                                         {{{1, 0}, {1, 5}}, EdgeKind::boundary}};
  const std::vector<Polyline> hidden = {{{{2, 2}, {3, 3}}, EdgeKind::crease}};
  const std::string svg = hidden_line_svg(320, 200, visible, hidden);
  EXPECT_NE(svg.find("width=\"320\" height=\"200\" viewBox=\"0 0 320 200\""), std::string::npos);
  EXPECT_NE(svg.find("<g id=\"visible-silhouette\" inkscape:groupmode=\"layer\" "
                     "inkscape:label=\"silhouette\">"),
            std::string::npos);
  EXPECT_NE(svg.find("<g id=\"visible-boundary\""), std::string::npos);
  EXPECT_EQ(svg.find("<g id=\"visible-crease\""), std::string::npos);  // no crease is visible
  EXPECT_NE(svg.find("<g id=\"hidden\" class=\"hidden\""), std::string::npos);
  EXPECT_NE(svg.find("stroke-dasharray=\"4 3\""), std::string::npos);
  EXPECT_EQ(svg.find("style="), std::string::npos);  // attributes, not style sheets
}

TEST(HiddenLineSvg, APageIsInMillimetresWithTheImageCentred) {
  const std::vector<Polyline> visible = {{{{0, 0}, {100, 100}}, EdgeKind::crease}};
  HiddenLineSvgOptions options;
  options.page_mm = page_size_mm("A4");
  options.margin_mm = 10.0;
  const std::string svg = hidden_line_svg(100, 100, visible, {}, options);
  EXPECT_NE(svg.find("width=\"210mm\" height=\"297mm\" viewBox=\"0 0 210 297\""),
            std::string::npos);
  // 190 mm of room across: the square image spans x 10..200, centred vertically.
  EXPECT_NE(svg.find("points=\"10,53.5 200,243.5\""), std::string::npos) << svg;
  EXPECT_EQ(page_size_mm("300x200"), glm::dvec2(300, 200));
  EXPECT_FALSE(page_size_mm("b7"));
}

}  // namespace
}  // namespace sightline::visibility
