#pragma once

#include <string>
#include <string_view>

#include "meshing/raster.h"

namespace sightline::meshing {

// The OpenImageIO side of raster files. Debian's OpenImageIO pulls in some 250
// libraries (OpenCV, GDAL, FFmpeg, ...) whose start-up costs 0.4 s, so it lives
// in a module, libsightline_raster_codec.so, that raster.cpp loads the first
// time an image is read or written: commands that touch no image start at once.
enum class StoredType { uint8, uint16, half, float32 };

// Told the portion of an image written so far (0..1), with its context.
using WriteProgress = void (*)(void* context, float portion);

struct RasterCodec {
  // Writes `pixels` (the raster's values, ready to store) to `path` as
  // `format` ("png", "openexr", "tiff"), telling `progress` (if any) how far
  // it got. Returns "" or what went wrong.
  std::string (*write)(const Raster& raster, const float* pixels, const char* format,
                       StoredType type, const std::string& description, bool srgb,
                       const std::string& path, WriteProgress progress, void* progress_context);
  // Decodes an image's bytes, checking the header against the limits of
  // raster.h before any pixel is decoded. Returns "" or what went wrong.
  std::string (*read)(std::string_view bytes, const char* format, const char* extension,
                      RasterFile& file);
};

// The module's table; loaded once. Throws std::runtime_error (an internal
// error) when the module cannot be loaded.
const RasterCodec& raster_codec();

}  // namespace sightline::meshing

// The one symbol the module exports.
extern "C" const sightline::meshing::RasterCodec* sightline_raster_codec();
