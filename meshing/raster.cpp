// Raster files: paths, sample types, clamping and sRGB encoding, atomic
// writes and the size limit of every input, here; the OpenImageIO calls in the
// raster codec module, loaded on first use (raster_codec.h).
#include "meshing/raster.h"

#include <dlfcn.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <mutex>
#include <stdexcept>
#include <string>

#include "core/atomic_write.h"
#include "core/input_error.h"
#include "core/input_file.h"
#include "core/progress.h"
#include "meshing/image_container.h"
#include "meshing/raster_codec.h"

namespace sightline::meshing {

namespace {

using core::InputError;

// The OpenImageIO format name for an extension, or nullptr.
const char* format_name(std::string_view extension) {
  if (extension == ".png") return "png";
  if (extension == ".exr") return "openexr";
  if (extension == ".tif" || extension == ".tiff") return "tiff";
  return nullptr;
}

StoredType stored_type(SampleFormat format, std::string_view extension, const std::string& path) {
  const bool exr = extension == ".exr";
  switch (format) {
    case SampleFormat::automatic:
      return exr ? StoredType::half : StoredType::uint8;
    case SampleFormat::uint8:
      if (exr) break;
      return StoredType::uint8;
    case SampleFormat::uint16:
      return exr ? StoredType::half : StoredType::uint16;
    case SampleFormat::float32:
      if (extension == ".png") break;
      return StoredType::float32;
  }
  throw core::InputError(path + ": this image format cannot store the requested sample type" +
                         std::string(exr ? " (EXR holds half or float samples)"
                                         : " (PNG holds 8- or 16-bit samples)"));
}

core::InputError unknown_format(const std::string& where, const std::string& extension) {
  return core::InputError(where + ": unknown image format '" + extension +
                          "'; use .png, .exr, .tif or .tiff");
}

// The module named by $SIGHTLINE_RASTER_CODEC (an installation moved
// elsewhere); else beside the executable, or in lib/sightline one or two
// folders above it (an installed bin/, and every program of the build tree);
// else where it is installed.
const RasterCodec* load_codec() {
  const std::string name = "libsightline_raster_codec.so";
  std::vector<std::string> candidates;
  if (const char* given = std::getenv("SIGHTLINE_RASTER_CODEC")) candidates.push_back(given);
  std::error_code error;
  const auto self = std::filesystem::read_symlink("/proc/self/exe", error);
  if (!error) {
    const auto dir = self.parent_path();
    candidates.push_back((dir / name).string());
    candidates.push_back((dir.parent_path() / SIGHTLINE_RASTER_CODEC_DIR / name).string());
    candidates.push_back(
        (dir.parent_path().parent_path() / SIGHTLINE_RASTER_CODEC_DIR / name).string());
  }
  candidates.push_back(std::string(SIGHTLINE_RASTER_CODEC_INSTALLED) + "/" + name);
  std::string why;
  for (const auto& path : candidates) {
    if (void* module = dlopen(path.c_str(), RTLD_NOW | RTLD_LOCAL)) {
      using Entry = const RasterCodec* (*)();
      if (auto entry = reinterpret_cast<Entry>(dlsym(module, "sightline_raster_codec")))
        return entry();
    }
    const char* message = dlerror();
    if (message) why = message;
  }
  throw std::runtime_error("cannot load the image codec module " + candidates.back() + ": " + why);
}

}  // namespace

const RasterCodec& raster_codec() {
  static std::once_flag once;
  static const RasterCodec* codec = nullptr;
  std::call_once(once, [] { codec = load_codec(); });
  return *codec;
}

void check_raster_path(const std::filesystem::path& path) {
  if (!is_raster_path(path)) throw unknown_format(path.string(), path.extension().string());
}

bool is_raster_path(const std::filesystem::path& path) {
  return format_name(core::lower_extension(path)) != nullptr;
}

void write_raster(const Raster& raster, const std::filesystem::path& path,
                  const RasterWriteOptions& options) {
  check_raster_path(path);
  const std::string extension = core::lower_extension(path);
  const StoredType type = stored_type(options.format, extension, path.string());
  // Integer formats hold [0, 1]; clamp here so that out-of-range values do not wrap.
  std::vector<float> clamped;
  const float* pixels = raster.values.data();
  const bool integer = type == StoredType::uint8 || type == StoredType::uint16;
  const bool srgb = integer && options.encode_srgb && raster.channels >= 3;
  if (integer) {
    clamped.resize(raster.values.size());
    for (std::size_t i = 0; i < clamped.size(); ++i) {
      const float v = raster.values[i];
      const float unit = std::isnan(v) ? 0.0f : std::clamp(v, 0.0f, 1.0f);
      const bool colour = srgb && int(i % std::size_t(raster.channels)) < 3;
      clamped[i] = colour ? (unit <= 0.0031308f ? 12.92f * unit
                                                : 1.055f * std::pow(unit, 1.0f / 2.4f) - 0.055f)
                          : unit;
    }
    pixels = clamped.data();
  }
  const RasterCodec& codec = raster_codec();
  struct Written {
    core::ProgressTask task;
    float portion = 0.0f;
  } written{core::ProgressTask("writing " + path.filename().string(), 1.0)};
  const WriteProgress progress = [](void* context, float portion) {
    auto* w = static_cast<Written*>(context);
    w->task.advance(portion - w->portion);
    w->portion = portion;
  };
  core::atomic_write(path, [&](const std::filesystem::path& temporary) {
    const std::string why =
        codec.write(raster, pixels, format_name(extension), type, options.description, srgb,
                    temporary.string(), progress, &written);
    if (!why.empty()) throw core::InputError(path.string() + ": " + why);
  });
}

RasterFile raster_from_bytes(std::string_view bytes, std::string_view extension,
                             std::string_view source) {
  const std::string where(source);
  const char* format = format_name(extension);
  if (!format) throw unknown_format(where, std::string(extension));
  check_image_container(bytes, format, where);
  RasterFile file;
  const std::string ext(extension);
  const std::string why = raster_codec().read(bytes, format, ext.c_str(), file);
  if (!why.empty()) throw core::InputError(where + ": " + why);
  return file;
}

RasterFile read_raster(const std::filesystem::path& path) {
  check_raster_path(path);
  return raster_from_bytes(core::read_input_file(path, "image"), core::lower_extension(path),
                           path.string());
}

}  // namespace sightline::meshing
