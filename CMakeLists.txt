cmake_minimum_required(VERSION 3.25)
project(sightline VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release)
endif()

option(SIGHTLINE_WERROR "Treat compiler warnings as errors" OFF)
option(SIGHTLINE_TESTS "Build the GoogleTest suites" ON)
option(SIGHTLINE_BENCHMARKS "Build the Google Benchmark targets" ON)
option(SIGHTLINE_FUZZ "Build the libFuzzer targets (clang only)" OFF)

add_library(sightline_warnings INTERFACE)
target_compile_options(sightline_warnings INTERFACE -Wall -Wextra -Wpedantic -Wshadow
                                                    -Wnon-virtual-dtor)
# GCC 12 reports fixed-size scratch arrays that are filled before use (de
# Casteljau, de Boor) as maybe-uninitialized, and at -O3 flags std::string
# concatenation under -Wrestrict (GCC bug 105329); both are known to misfire.
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
  target_compile_options(sightline_warnings INTERFACE -Wno-maybe-uninitialized -Wno-restrict)
endif()
if(SIGHTLINE_WERROR)
  target_compile_options(sightline_warnings INTERFACE -Werror)
endif()

# Each dependency is found once, here, from its Debian package.
find_package(glm REQUIRED)
find_package(OpenMesh REQUIRED)
find_package(CGAL REQUIRED)
find_package(OpenImageIO REQUIRED)
find_package(CLI11 REQUIRED)
find_package(nlohmann_json REQUIRED)
find_package(TBB REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(CAIRO REQUIRED IMPORTED_TARGET cairo)

# Debian 12's OpenImageIO target names an opencv4 include directory that exists
# only with libopencv-dev; drop it so configuration does not fail without it.
get_target_property(_oiio_inc OpenImageIO::OpenImageIO INTERFACE_INCLUDE_DIRECTORIES)
list(FILTER _oiio_inc EXCLUDE REGEX "opencv4")
set_target_properties(OpenImageIO::OpenImageIO PROPERTIES INTERFACE_INCLUDE_DIRECTORIES
                                                          "${_oiio_inc}")

add_subdirectory(core)
add_subdirectory(curves)
add_subdirectory(meshing)
add_subdirectory(fractals)
add_subdirectory(visibility)
add_subdirectory(scene)
add_subdirectory(apps)

if(SIGHTLINE_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "SIGHTLINE_FUZZ needs clang (libFuzzer); use the fuzz preset")
  endif()
  add_subdirectory(tests/fuzz)
endif()

if(SIGHTLINE_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  add_subdirectory(tests)
endif()
