// The Utah teapot as a plotter-ready hidden-line SVG: teapot.svg.
#include <sightline/meshing/teapot.h>
#include <sightline/meshing/tessellate_surface.h>
#include <sightline/visibility/appel.h>
#include <sightline/visibility/line_drawing_file.h>

int main() {
  using namespace sightline;
  meshing::TessellationOptions grid;
  grid.grid_u = grid.grid_v = 12;  // cells per patch
  const meshing::Polyhedron teapot = meshing::tessellate(meshing::teapot(), grid);

  visibility::Camera camera;  // perspective, 800 x 600
  camera.eye = {7.5, -10.0, 6.5};
  camera.target = {0.2, 0.0, 1.35};
  camera.fov = 24.0;

  visibility::HlrOptions options;
  options.keep_hidden = true;  // hidden lines too, dashed
  const visibility::LineDrawing drawing =
      visibility::draw_appel(teapot, visibility::make_view(camera), options);
  visibility::write_line_drawing(drawing, "teapot.svg");
}
