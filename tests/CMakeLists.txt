include(GoogleTest)
find_package(PkgConfig REQUIRED)
pkg_check_modules(GMPXX REQUIRED IMPORTED_TARGET gmpxx)

add_executable(sightline_curves_tests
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
  curves/surface_test.cpp)
target_include_directories(sightline_curves_tests PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(sightline_curves_tests PRIVATE sightline::curves PkgConfig::GMPXX
                                                     GTest::gtest_main sightline_warnings)
gtest_discover_tests(sightline_curves_tests DISCOVERY_TIMEOUT 60)

add_executable(sightline_visibility_tests
  visibility/svg_writer_test.cpp
  visibility/curve_plot_test.cpp)
target_include_directories(sightline_visibility_tests PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(sightline_visibility_tests PRIVATE sightline::visibility GTest::gtest_main
                                                         sightline_warnings)
gtest_discover_tests(sightline_visibility_tests DISCOVERY_TIMEOUT 60)

add_executable(sightline_apps_tests apps/cli_test.cpp)
target_include_directories(sightline_apps_tests PRIVATE ${PROJECT_SOURCE_DIR})
target_compile_definitions(sightline_apps_tests PRIVATE
  SIGHTLINE_BINARY="$<TARGET_FILE:sightline>"
  SIGHTLINE_TEST_DATA="${CMAKE_CURRENT_SOURCE_DIR}/data")
target_link_libraries(sightline_apps_tests PRIVATE sightline::curves nlohmann_json::nlohmann_json
                                                   GTest::gtest_main sightline_warnings)
add_dependencies(sightline_apps_tests sightline)
gtest_discover_tests(sightline_apps_tests DISCOVERY_TIMEOUT 60)

if(SIGHTLINE_BENCHMARKS)
  find_package(benchmark REQUIRED)
  add_executable(sightline_curves_bench bench/curves_bench.cpp)
  target_include_directories(sightline_curves_bench PRIVATE ${PROJECT_SOURCE_DIR})
  target_link_libraries(sightline_curves_bench PRIVATE sightline::curves benchmark::benchmark
                                                       sightline_warnings)
  add_executable(sightline_meshing_bench bench/meshing_bench.cpp)
  target_include_directories(sightline_meshing_bench PRIVATE ${PROJECT_SOURCE_DIR})
  target_link_libraries(sightline_meshing_bench PRIVATE sightline::meshing benchmark::benchmark
                                                        sightline_warnings)
endif()

add_executable(sightline_meshing_tests
  meshing/teapot_test.cpp
  meshing/tessellate_test.cpp
  meshing/plane_equation_test.cpp
  meshing/mesh_file_test.cpp)
target_include_directories(sightline_meshing_tests PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(sightline_meshing_tests PRIVATE sightline::meshing GTest::gtest_main
                                                      sightline_warnings)
gtest_discover_tests(sightline_meshing_tests DISCOVERY_TIMEOUT 60)
