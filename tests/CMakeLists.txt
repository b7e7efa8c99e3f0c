include(GoogleTest)
find_package(PkgConfig REQUIRED)
pkg_check_modules(GMPXX REQUIRED IMPORTED_TARGET gmpxx)

# One GoogleTest binary per folder: sightline_<folder>_tests.
function(sightline_test_suite folder)
  cmake_parse_arguments(SUITE "" "" "SOURCES;LIBRARIES" ${ARGN})
  set(target sightline_${folder}_tests)
  add_executable(${target} ${SUITE_SOURCES})
  target_include_directories(${target} PRIVATE ${PROJECT_SOURCE_DIR})
  target_link_libraries(${target} PRIVATE ${SUITE_LIBRARIES} GTest::gtest_main sightline_warnings)
  gtest_discover_tests(${target} DISCOVERY_TIMEOUT 60)
endfunction()

sightline_test_suite(core
  SOURCES core/progress_test.cpp
  LIBRARIES sightline::core TBB::tbb)

sightline_test_suite(curves
  SOURCES
    curves/bernstein_test.cpp
    curves/knot_vector_test.cpp
    curves/cox_de_boor_test.cpp
    curves/bezier_curve_test.cpp
    curves/bspline_curve_test.cpp
    curves/exact_evaluation_test.cpp
    curves/continuity_test.cpp
    curves/interpolation_test.cpp
    curves/convex_hull_test.cpp
    curves/sampling_test.cpp
    curves/closest_point_test.cpp
    curves/surface_test.cpp
  LIBRARIES sightline::curves PkgConfig::GMPXX)

sightline_test_suite(meshing
  SOURCES
    meshing/teapot_test.cpp
    meshing/tessellate_test.cpp
    meshing/plane_equation_test.cpp
    meshing/mesh_file_test.cpp
    meshing/raster_test.cpp
    meshing/weld_test.cpp
  LIBRARIES sightline::meshing)
target_compile_definitions(sightline_meshing_tests PRIVATE
  SIGHTLINE_TEST_DATA="${CMAKE_CURRENT_SOURCE_DIR}/data")

sightline_test_suite(fractals
  SOURCES
    fractals/self_similar_test.cpp
    fractals/self_affine_test.cpp
    fractals/self_squaring_test.cpp
  LIBRARIES sightline::fractals TBB::tbb)

sightline_test_suite(visibility
  SOURCES
    visibility/svg_writer_test.cpp
    visibility/curve_plot_test.cpp
    visibility/camera_test.cpp
    visibility/hlr_test.cpp
    visibility/contour_lines_test.cpp
    visibility/intersection_lines_test.cpp
    visibility/hatching_test.cpp
    visibility/hillshade_test.cpp
    visibility/line_output_test.cpp
    visibility/hidden_surface_test.cpp
    visibility/shading_test.cpp
    visibility/a_buffer_test.cpp
    visibility/face_table_test.cpp
  LIBRARIES sightline::visibility)

sightline_test_suite(scene
  SOURCES scene/scene_test.cpp
  LIBRARIES sightline::scene)
target_compile_definitions(sightline_scene_tests PRIVATE
  SIGHTLINE_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  SIGHTLINE_TEST_DATA="${CMAKE_CURRENT_SOURCE_DIR}/data")

# The program itself, run as a user runs it, on tests/data.
sightline_test_suite(apps
  SOURCES apps/cli_test.cpp
  LIBRARIES sightline::curves sightline::meshing nlohmann_json::nlohmann_json)
target_compile_definitions(sightline_apps_tests PRIVATE
  SIGHTLINE_BINARY="$<TARGET_FILE:sightline>"
  SIGHTLINE_TEST_DATA="${CMAKE_CURRENT_SOURCE_DIR}/data")
add_dependencies(sightline_apps_tests sightline)
# The bad-input table's rows are tests: a new row rebuilds the binary, which
# lists them again.
set_property(SOURCE apps/cli_test.cpp APPEND PROPERTY OBJECT_DEPENDS
             ${CMAKE_CURRENT_SOURCE_DIR}/data/bad_inputs.tsv)

if(SIGHTLINE_BENCHMARKS)
  find_package(benchmark REQUIRED)
  foreach(folder curves meshing fractals visibility)
    add_executable(sightline_${folder}_bench bench/${folder}_bench.cpp)
    target_include_directories(sightline_${folder}_bench PRIVATE ${PROJECT_SOURCE_DIR})
    target_link_libraries(sightline_${folder}_bench PRIVATE sightline::${folder}
                                                            benchmark::benchmark TBB::tbb sightline_warnings)
  endforeach()
  add_executable(sightline_scene_bench bench/scene_bench.cpp)
  target_include_directories(sightline_scene_bench PRIVATE ${PROJECT_SOURCE_DIR})
  target_link_libraries(sightline_scene_bench PRIVATE sightline::scene benchmark::benchmark
                        sightline_warnings)
  # The hidden-line benchmarks run on fractal terrain.
  target_link_libraries(sightline_visibility_bench PRIVATE sightline::fractals)
  add_executable(sightline_hidden_surface_bench bench/hidden_surface_bench.cpp)
  target_include_directories(sightline_hidden_surface_bench PRIVATE ${PROJECT_SOURCE_DIR})
  target_link_libraries(sightline_hidden_surface_bench PRIVATE sightline::visibility
                        sightline::fractals benchmark::benchmark sightline_warnings)
  # The peers of the hidden-surface solvers: Mesa's llvmpipe (OSMesa) and
  # Embree 3, on the same terrain (libosmesa6-dev, libembree-dev).
  find_package(embree 3 QUIET)
  pkg_check_modules(OSMESA QUIET IMPORTED_TARGET osmesa)
  if(embree_FOUND AND OSMESA_FOUND)
    add_executable(sightline_peers_bench bench/peers_bench.cpp)
    target_include_directories(sightline_peers_bench PRIVATE ${PROJECT_SOURCE_DIR})
    target_link_libraries(sightline_peers_bench PRIVATE sightline::visibility sightline::fractals
                          embree PkgConfig::OSMESA TBB::tbb benchmark::benchmark sightline_warnings)
  else()
    message(STATUS "sightline_peers_bench needs libosmesa6-dev and libembree-dev; skipped")
  endif()
endif()
