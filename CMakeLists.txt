cmake_minimum_required(VERSION 3.25)
project(sightline VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release)
endif()

include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

option(SIGHTLINE_WERROR "Treat compiler warnings as errors" OFF)
# Tests and benchmarks only when sightline is the project being built, not
# when another project adds it as a subdirectory.
option(SIGHTLINE_TESTS "Build the GoogleTest suites" ${PROJECT_IS_TOP_LEVEL})
option(SIGHTLINE_BENCHMARKS "Build the Google Benchmark targets" ${PROJECT_IS_TOP_LEVEL})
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

# Where the image codec module is installed (meshing loads it from there when
# it is not beside the executable).
set(SIGHTLINE_CODEC_DIR ${CMAKE_INSTALL_LIBDIR}/sightline)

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

# A library of the package: includes from the source tree when building, from
# include/sightline (headers include one another as "curves/x.h") and include
# (<sightline/curves/x.h>) when installed; exported as sightline::FOLDER.
function(sightline_public_library target folder)
  get_target_property(type ${target} TYPE)
  set(scope PUBLIC)
  if(type STREQUAL "INTERFACE_LIBRARY")
    set(scope INTERFACE)
  endif()
  target_include_directories(${target} ${scope}
    $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>
    $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}/sightline>
    $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
  set_target_properties(${target} PROPERTIES EXPORT_NAME ${folder})
  set_property(GLOBAL APPEND PROPERTY SIGHTLINE_LIBRARIES ${target})
endfunction()

add_subdirectory(core)
add_subdirectory(curves)
add_subdirectory(meshing)
add_subdirectory(fractals)
add_subdirectory(visibility)
add_subdirectory(scene)
add_subdirectory(apps)

# --- the installed package: find_package(sightline) ---------------------------
# sightline::sightline is every library together.
get_property(SIGHTLINE_LIBRARIES GLOBAL PROPERTY SIGHTLINE_LIBRARIES)
add_library(sightline_all INTERFACE)
add_library(sightline::sightline ALIAS sightline_all)
target_link_libraries(sightline_all INTERFACE ${SIGHTLINE_LIBRARIES})
set_target_properties(sightline_all PROPERTIES EXPORT_NAME sightline)
install(TARGETS ${SIGHTLINE_LIBRARIES} sightline_all EXPORT sightlineTargets
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
        LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
        INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(TARGETS sightline_raster_codec LIBRARY DESTINATION ${SIGHTLINE_CODEC_DIR})
install(TARGETS sightline RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
# The public headers; the readers' JSON helpers and the image codec's
# interface stay private.
foreach(folder core curves meshing fractals visibility scene)
  install(DIRECTORY ${folder}/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/sightline/${folder}
          FILES_MATCHING PATTERN "*.h"
          PATTERN "json_fields.h" EXCLUDE PATTERN "documents.h" EXCLUDE)
endforeach()
set(SIGHTLINE_CMAKE_DIR ${CMAKE_INSTALL_LIBDIR}/cmake/sightline)
install(EXPORT sightlineTargets NAMESPACE sightline:: DESTINATION ${SIGHTLINE_CMAKE_DIR})
configure_package_config_file(cmake/sightlineConfig.cmake.in
  ${CMAKE_CURRENT_BINARY_DIR}/sightlineConfig.cmake INSTALL_DESTINATION ${SIGHTLINE_CMAKE_DIR})
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/sightlineConfigVersion.cmake
  COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/sightlineConfig.cmake
              ${CMAKE_CURRENT_BINARY_DIR}/sightlineConfigVersion.cmake
        DESTINATION ${SIGHTLINE_CMAKE_DIR})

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
