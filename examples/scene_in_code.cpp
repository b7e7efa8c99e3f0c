// A scene built in code: a teapot standing on a Sierpinski tetrahedron
// beside a fractal tree, each with its own colour and pen; drawn with hidden
// lines (scene.svg, one Inkscape layer per pen) and shaded (scene.png).
#include <glm/gtc/matrix_transform.hpp>

#include <sightline/meshing/raster.h>
#include <sightline/scene/compose.h>
#include <sightline/visibility/appel.h>
#include <sightline/visibility/line_drawing_file.h>
#include <sightline/visibility/render.h>

int main() {
  using namespace sightline;
  scene::Scene s;

  scene::Node pot;
  pot.name = "pot";
  pot.content = scene::Teapot{};
  pot.layer = "pen-1";
  pot.material = visibility::Material{{0.75, 0.3, 0.15}, {0.75, 0.3, 0.15}, std::nullopt};
  pot.transform = glm::translate(glm::dmat4(1.0), {0.0, 0.0, 1.633}) *
                  glm::scale(glm::dmat4(1.0), glm::dvec3(0.4));
  s.objects.push_back(pot);

  scene::Node base;
  base.content = scene::SierpinskiTetrahedron{3};
  base.layer = "pen-2";
  base.transform = glm::scale(glm::dmat4(1.0), glm::dvec3(2.0));  // apex at z = 1.633
  s.objects.push_back(base);

  scene::Node tree;
  tree.content = scene::Tree{};
  tree.layer = "pen-3";
  tree.material = visibility::Material{{0.3, 0.5, 0.2}, {0.3, 0.5, 0.2}, std::nullopt};
  tree.transform = glm::translate(glm::dmat4(1.0), {2.2, 1.0, 0.0}) *
                   glm::scale(glm::dmat4(1.0), glm::dvec3(1.5));
  s.objects.push_back(tree);

  const scene::PlacedScene placed = scene::place(s);
  visibility::CameraRequest request;
  request.size = glm::ivec2(1000, 700);
  const visibility::View view =
      visibility::make_view(visibility::frame_camera(request, placed.box));
  const scene::Composition composed = scene::compose(placed, &view);

  visibility::HlrOptions options;
  options.keep_hidden = true;
  visibility::write_line_drawing(visibility::draw_appel(composed.world, view, options),
                                 "scene.svg");
  const auto zbuffer = visibility::hidden_surface_solvers()[0];
  meshing::write_raster(visibility::render(composed.world, view, zbuffer).image, "scene.png");
}
