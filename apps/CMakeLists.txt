# The demo's scene files are embedded from examples/scenes/ at configure time.
set(_scenes ${PROJECT_SOURCE_DIR}/examples/scenes)
file(READ ${_scenes}/composed.json COMPOSED_JSON)
file(READ ${_scenes}/floor.obj FLOOR_OBJ)
file(READ ${_scenes}/box.off BOX_OFF)
file(READ ${_scenes}/spiral.json SPIRAL_JSON)
configure_file(demo_scenes.h.in ${CMAKE_CURRENT_BINARY_DIR}/generated/apps/demo_scenes.h @ONLY)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS
  ${_scenes}/composed.json ${_scenes}/floor.obj ${_scenes}/box.off ${_scenes}/spiral.json)

add_executable(sightline
  main.cpp
  huge_pages.cpp
  curve_eval.cpp
  plot.cpp
  demo.cpp
  tessellate.cpp
  hlr.cpp
  fractal.cpp
  render.cpp
  camera_options.cpp
  option_values.cpp)
target_include_directories(sightline PRIVATE ${PROJECT_SOURCE_DIR}
                                             ${CMAKE_CURRENT_BINARY_DIR}/generated)
target_link_libraries(sightline PRIVATE
  sightline::scene sightline::visibility sightline::fractals sightline::curves
  CLI11::CLI11 sightline_warnings)
