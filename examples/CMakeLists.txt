# Programs a new user copies, built against the installed package:
#   cmake -S examples -B build-examples -DCMAKE_PREFIX_PATH=/where/sightline/is
#   cmake --build build-examples
# Each writes its output into the current folder.
cmake_minimum_required(VERSION 3.25)
project(sightline_examples LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)

find_package(sightline 0.1 REQUIRED)

add_executable(teapot_hidden_lines teapot_hidden_lines.cpp)
target_link_libraries(teapot_hidden_lines PRIVATE sightline::visibility)

add_executable(scene_in_code scene_in_code.cpp)
target_link_libraries(scene_in_code PRIVATE sightline::scene)

add_executable(terrain terrain.cpp)
target_link_libraries(terrain PRIVATE sightline::sightline)
