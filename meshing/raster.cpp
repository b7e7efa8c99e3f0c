// Raster files through OpenImageIO: the only source that includes it. Writing
// goes through atomic_write; reading decodes bytes held in memory (so a file
// is read once, with the size limit of every input, and the fuzz target drives
// the same code), checking the header before any pixel is decoded.
#include "meshing/raster.h"

#include <algorithm>
#include <cmath>
#include <memory>

#include <OpenImageIO/filesystem.h>
#include <OpenImageIO/imageio.h>

#include "curves/input_error.h"
#include "meshing/atomic_write.h"
#include "meshing/input_file.h"

namespace sightline::meshing {

namespace {

using curves::InputError;

// The OpenImageIO format name for an extension, or nullptr.
const char* format_name(std::string_view extension) {
  if (extension == ".png") return "png";
  if (extension == ".exr") return "openexr";
  if (extension == ".tif" || extension == ".tiff") return "tiff";
  return nullptr;
}

OIIO::TypeDesc stored_type(SampleFormat format, std::string_view extension,
                           const std::string& path) {
  const bool exr = extension == ".exr";
  switch (format) {
    case SampleFormat::automatic:
      return exr ? OIIO::TypeDesc::HALF : OIIO::TypeDesc::UINT8;
    case SampleFormat::uint8:
      if (exr) break;
      return OIIO::TypeDesc::UINT8;
    case SampleFormat::uint16:
      return exr ? OIIO::TypeDesc::HALF : OIIO::TypeDesc::UINT16;
    case SampleFormat::float32:
      if (extension == ".png") break;
      return OIIO::TypeDesc::FLOAT;
  }
  throw InputError(path + ": this image format cannot store the requested sample type" +
                   std::string(exr ? " (EXR holds half or float samples)"
                                   : " (PNG holds 8- or 16-bit samples)"));
}

// OpenImageIO's message on one line, without the name it gave the file.
std::string one_line(std::string text) {
  for (char& ch : text)
    if (ch == '\n' || ch == '\r') ch = ' ';
  while (!text.empty() && text.back() == ' ') text.pop_back();
  return text;
}

}  // namespace

void check_raster_path(const std::filesystem::path& path) {
  if (!format_name(lower_extension(path))) {
    throw InputError(path.string() + ": unknown image format '" + path.extension().string() +
                     "'; use .png, .exr, .tif or .tiff");
  }
}

void write_raster(const Raster& raster, const std::filesystem::path& path,
                  const RasterWriteOptions& options) {
  check_raster_path(path);
  const std::string extension = lower_extension(path);
  const OIIO::TypeDesc type = stored_type(options.format, extension, path.string());
  OIIO::ImageSpec spec(raster.width, raster.height, raster.channels, type);
  if (!options.description.empty()) spec.attribute("ImageDescription", options.description);
  if (raster.channels == 4) spec.alpha_channel = 3;
  // Integer formats hold [0, 1]; clamp here so that out-of-range values do not wrap.
  std::vector<float> clamped;
  const float* pixels = raster.values.data();
  if (type.basetype == OIIO::TypeDesc::UINT8 || type.basetype == OIIO::TypeDesc::UINT16) {
    const bool srgb = options.encode_srgb && raster.channels >= 3;
    if (srgb) spec.attribute("oiio:ColorSpace", "sRGB");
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
  atomic_write(path, [&](const std::filesystem::path& temporary) {
    auto out = OIIO::ImageOutput::create(format_name(extension));
    if (!out || !out->open(temporary.string(), spec) ||
        !out->write_image(OIIO::TypeDesc::FLOAT, pixels) || !out->close()) {
      const std::string why = one_line(out ? out->geterror() : OIIO::geterror());
      throw InputError(path.string() + ": cannot write the image" +
                       (why.empty() ? "" : ": " + why));
    }
  });
}

RasterFile raster_from_bytes(std::string_view bytes, std::string_view extension,
                             std::string_view source) {
  const std::string where(source);
  const char* format = format_name(extension);
  if (!format) {
    throw InputError(where + ": unknown image format '" + std::string(extension) +
                     "'; use .png, .exr, .tif or .tiff");
  }
  OIIO::Filesystem::IOMemReader proxy(bytes.data(), bytes.size());
  OIIO::ImageSpec config;
  auto in = OIIO::ImageInput::create(format, false, &config, &proxy);
  if (!in) throw InputError(where + ": cannot decode " + std::string(format) + " images");
  in->set_ioproxy(&proxy);
  OIIO::ImageSpec spec;
  // OpenImageIO names the file in its message; sightline names it itself.
  const std::string name = std::string("image") + std::string(extension);
  if (!in->open(name, spec)) {
    std::string why = one_line(in->geterror());
    if (why.empty()) why = "not a valid " + std::string(extension.substr(1)) + " file";
    throw InputError(where + ": " + why);
  }
  if (spec.width < 1 || spec.height < 1 || spec.width > kMaxRasterSide ||
      spec.height > kMaxRasterSide ||
      std::size_t(spec.width) * std::size_t(spec.height) > kMaxRasterPixels) {
    throw InputError(where + ": image size " + std::to_string(spec.width) + "x" +
                     std::to_string(spec.height) + " is outside 1..65536 per side or over " +
                     std::to_string(kMaxRasterPixels) + " pixels");
  }
  if (spec.nchannels < 1 || spec.nchannels > 4 || spec.depth != 1) {
    throw InputError(where + ": " + std::to_string(spec.nchannels) +
                     " channels; an image must have 1 to 4 channels (and one depth slice)");
  }
  RasterFile file;
  file.raster = Raster(spec.width, spec.height, spec.nchannels);
  file.description = spec.get_string_attribute("ImageDescription");
  file.bits = int(spec.format.size()) * 8;
  if (!in->read_image(0, 0, 0, spec.nchannels, OIIO::TypeDesc::FLOAT, file.raster.values.data())) {
    const std::string why = one_line(in->geterror());
    throw InputError(where + ": truncated or corrupt image data" +
                     (why.empty() ? std::string() : ": " + why));
  }
  in->close();
  return file;
}

RasterFile read_raster(const std::filesystem::path& path) {
  const std::string extension = lower_extension(path);
  if (!format_name(extension)) check_raster_path(path);
  return raster_from_bytes(read_input_file(path, "image"), extension, path.string());
}

}  // namespace sightline::meshing
