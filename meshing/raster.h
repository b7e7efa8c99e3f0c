#pragma once

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

#include "core/big_vector.h"

namespace sightline::meshing {

// The one raster type of sightline: a grid of float samples with `channels`
// values per pixel (1 grey or height, 3 RGB, 4 RGBA), stored row by row from
// the top row down, as images are. Colour values (3 or 4 channels) are linear
// light in [0, 1]; one channel holds data (heights, escape times, grey levels)
// that is stored as it is.
struct Raster {
  int width = 0;
  int height = 0;
  int channels = 1;
  core::BigVector<float> values;  // (y * width + x) * channels + c; huge pages when large

  Raster() = default;
  Raster(int width_, int height_, int channels_, float fill = 0.0f)
      : width(width_),
        height(height_),
        channels(channels_),
        values(std::size_t(width_) * std::size_t(height_) * std::size_t(channels_), fill) {}

  float& at(int x, int y, int c = 0) {
    return values[(std::size_t(y) * std::size_t(width) + std::size_t(x)) * std::size_t(channels) +
                  std::size_t(c)];
  }
  float at(int x, int y, int c = 0) const {
    return values[(std::size_t(y) * std::size_t(width) + std::size_t(x)) * std::size_t(channels) +
                  std::size_t(c)];
  }
};

// The largest raster sightline reads or writes, per side and in pixels.
constexpr int kMaxRasterSide = 65536;
constexpr std::size_t kMaxRasterPixels = std::size_t{1} << 28;  // 268M pixels

// Empty when a `width` x `height` image is within these limits, else what is wrong.
inline std::string raster_size_problem(std::int64_t width, std::int64_t height) {
  if (width >= 1 && height >= 1 && width <= kMaxRasterSide && height <= kMaxRasterSide &&
      std::uint64_t(width) * std::uint64_t(height) <= kMaxRasterPixels)
    return {};
  return "image size " + std::to_string(width) + "x" + std::to_string(height) +
         " is outside 1..65536 per side or over " + std::to_string(kMaxRasterPixels) + " pixels";
}

// The largest tile of a tiled image file, in pixels (2048 x 2048; writers
// use 16 to 512 a side): a decoder reads a tile into one buffer of its size,
// whatever the image's size.
constexpr std::uint64_t kMaxTilePixels = std::uint64_t{1} << 22;

// Empty when `width` x `height` tiles are within these limits, else what is wrong.
inline std::string tile_size_problem(std::int64_t width, std::int64_t height) {
  if (width >= 1 && height >= 1 && width <= kMaxRasterSide && height <= kMaxRasterSide &&
      std::uint64_t(width) * std::uint64_t(height) <= kMaxTilePixels)
    return {};
  return "tiles of " + std::to_string(width) + "x" + std::to_string(height) +
         " pixels; a tile must be 1..65536 a side and at most " + std::to_string(kMaxTilePixels) +
         " pixels";
}

// How samples are stored in the file. `automatic`: 8-bit PNG/TIFF, half EXR.
enum class SampleFormat { automatic, uint8, uint16, float32 };

struct RasterWriteOptions {
  SampleFormat format = SampleFormat::automatic;
  std::string description;  // stored as the file's ImageDescription
  // 3- and 4-channel rasters written to 8- or 16-bit files are encoded to sRGB
  // (alpha stays linear) and tagged so; EXR and float TIFF stay linear.
  bool encode_srgb = true;
};

// The image file formats, by extension: .png, .exr, .tif/.tiff. Throws
// core::InputError for any other extension.
void check_raster_path(const std::filesystem::path& path);

// Whether the path's extension names an image format (.png .exr .tif .tiff).
bool is_raster_path(const std::filesystem::path& path);

// Writes the raster through OpenImageIO, in the format of the path's extension
// (PNG 8 or 16 bit, EXR half or float, TIFF 8, 16 bit or float), through
// core::atomic_write. Values outside [0, 1] are clamped for the integer formats,
// and colour is encoded to sRGB for them (RasterWriteOptions::encode_srgb).
// Throws core::InputError on an unknown extension, a format the file type
// cannot hold (float PNG) or when the file cannot be written.
void write_raster(const Raster& raster, const std::filesystem::path& path,
                  const RasterWriteOptions& options = {});

// A raster read back with the file's ImageDescription.
struct RasterFile {
  Raster raster;
  std::string description;
  int bits = 0;  // bits per stored sample (8, 16, 32; 16 also for half)
};

// Decodes an image file's bytes (PNG, EXR or TIFF, chosen by `extension`,
// e.g. ".png") into float samples, integer formats scaled to [0, 1] (as stored:
// no colour-space conversion). The header is checked before any pixel is
// decoded: sides 1..kMaxRasterSide, at most kMaxRasterPixels pixels, tiles of
// at most kMaxTilePixels, 1 to 4 channels; only the first subimage is read.
// Throws core::InputError naming `source`: not an image of that format,
// truncated or corrupt data, a size over the limits.
RasterFile raster_from_bytes(std::string_view bytes, std::string_view extension,
                             std::string_view source);

// core::read_input_file, then raster_from_bytes with the path's extension.
RasterFile read_raster(const std::filesystem::path& path);

}  // namespace sightline::meshing
