// The raster codec module: the only source that includes OpenImageIO (see
// raster_codec.h for why it is loaded on demand). Reading decodes bytes held
// in memory through an IOMemReader, so a file is read once with the size
// limit of every input and the fuzz target drives the same code.
#include "meshing/raster_codec.h"

#include <fcntl.h>
#include <unistd.h>

#include <algorithm>
#include <cctype>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <limits>
#include <memory>
#include <new>
#include <optional>
#include <stdexcept>
#include <utility>
#include <vector>

#include <OpenImageIO/filesystem.h>
#include <OpenImageIO/imageio.h>

namespace sightline::meshing {

namespace {

// OpenImageIO's message on one line.
std::string one_line(std::string text) {
  for (char& ch : text)
    if (ch == '\n' || ch == '\r') ch = ' ';
  while (!text.empty() && text.back() == ' ') text.pop_back();
  return text;
}

// While alive, file descriptor 2 goes to /dev/null: OpenImageIO's PNG reader
// lets libpng print its own "libpng error: ..." line on stderr, and sightline
// reports every bad input itself, in one line.
class QuietStderr {
 public:
  QuietStderr() : saved_(dup(2)) {
    const int null = open("/dev/null", O_WRONLY);
    if (saved_ >= 0 && null >= 0) dup2(null, 2);
    if (null >= 0) close(null);
  }
  ~QuietStderr() {
    if (saved_ >= 0) {
      dup2(saved_, 2);
      close(saved_);
    }
  }
  QuietStderr(const QuietStderr&) = delete;
  QuietStderr& operator=(const QuietStderr&) = delete;

 private:
  int saved_;
};

// OpenImageIO's memory reader, its positions checked: its own seek takes any
// offset and its pread does not refuse one before the buffer, so an EXR whose
// chunk offsets point outside the file made it copy from outside the bytes
// (found by fuzz_exr under AddressSanitizer).
class CheckedMemReader final : public OIIO::Filesystem::IOMemReader {
 public:
  using IOMemReader::IOMemReader;
  bool seek(std::int64_t offset) override {
    if (offset < 0 || offset > std::int64_t(m_buf.size())) return false;
    m_pos = offset;
    return true;
  }
  std::size_t read(void* buf, std::size_t size) override {
    const std::size_t n = pread(buf, size, m_pos);
    m_pos += std::int64_t(n);
    return n;
  }
  std::size_t pread(void* buf, std::size_t size, std::int64_t offset) override {
    const auto length = std::int64_t(m_buf.size());
    if (offset < 0 || offset >= length || size == 0) return 0;
    size = std::min(size, std::size_t(length - offset));
    std::memcpy(buf, m_buf.data() + offset, size);
    return size;
  }
};

OIIO::TypeDesc type_desc(StoredType type) {
  switch (type) {
    case StoredType::uint8:
      return OIIO::TypeDesc::UINT8;
    case StoredType::uint16:
      return OIIO::TypeDesc::UINT16;
    case StoredType::half:
      return OIIO::TypeDesc::HALF;
    case StoredType::float32:
      break;
  }
  return OIIO::TypeDesc::FLOAT;
}

std::string write(const Raster& raster, const float* pixels, const char* format, StoredType type,
                  const std::string& description, bool srgb, const std::string& path,
                  WriteProgress progress, void* progress_context) {
  OIIO::ImageSpec spec(raster.width, raster.height, raster.channels, type_desc(type));
  if (!description.empty()) spec.attribute("ImageDescription", description);
  if (srgb) spec.attribute("oiio:ColorSpace", "sRGB");
  if (raster.channels == 4) spec.alpha_channel = 3;
  auto out = OIIO::ImageOutput::create(format);
  // OpenImageIO's progress callback tells the portion written; false goes on.
  struct Report {
    WriteProgress progress;
    void* context;
  } report{progress, progress_context};
  const OIIO::ProgressCallback callback = [](void* data, float portion) {
    const auto* r = static_cast<const Report*>(data);
    if (r->progress) r->progress(r->context, portion);
    return false;
  };
  if (!out || !out->open(path, spec) ||
      !out->write_image(OIIO::TypeDesc::FLOAT, pixels, OIIO::AutoStride, OIIO::AutoStride,
                        OIIO::AutoStride, callback, &report) ||
      !out->close()) {
    const std::string why = one_line(out ? out->geterror() : OIIO::geterror());
    return "cannot write the image" + (why.empty() ? std::string() : ": " + why);
  }
  return {};
}

// Converts the samples `stored` as the file holds them (interleaved, of the
// spec's format or of one format per channel) into interleaved floats.
bool convert_to_float(const OIIO::ImageSpec& spec, const std::byte* stored, float* out) {
  const int channels = spec.nchannels;
  if (spec.channelformats.empty()) {
    return OIIO::convert_pixel_values(spec.format, stored, OIIO::TypeDesc::FLOAT, out,
                                      int(std::size_t(spec.width) * spec.height * channels));
  }
  const auto pixel_bytes = OIIO::stride_t(spec.pixel_bytes(true));
  std::size_t offset = 0;
  for (int c = 0; c < channels; ++c) {
    const OIIO::TypeDesc format = spec.channelformats[std::size_t(c)];
    if (!OIIO::convert_image(1, spec.width, spec.height, 1, stored + offset, format, pixel_bytes,
                             OIIO::AutoStride, OIIO::AutoStride, out + c, OIIO::TypeDesc::FLOAT,
                             OIIO::stride_t(channels * sizeof(float)), OIIO::AutoStride,
                             OIIO::AutoStride))
      return false;
    offset += format.size();
  }
  return true;
}

// The file is decoded from memory under this stand-in name, which OpenImageIO
// quotes in some messages; the caller names the real file.
constexpr std::string_view kStandIn = "image";

// OpenImageIO's message about the image read as `stand_in`, on one line and
// without the stand-in name.
std::string read_error(std::string text, const std::string& stand_in) {
  text = one_line(std::move(text));
  const std::string quoted = '"' + stand_in + '"';
  for (const std::string& from : {" image file " + quoted, " file " + quoted}) {
    for (auto at = text.find(from); at != std::string::npos; at = text.find(from))
      text.replace(at, from.size(), " the file");
  }
  for (auto at = text.find(quoted); at != std::string::npos; at = text.find(quoted))
    text.replace(at, quoted.size(), "this file");
  return text;
}

// A tiled file has a nonzero tile size (a negative one is a large one as stored).
bool is_tiled(const OIIO::ImageSpec& spec) {
  return spec.tile_width != 0 || spec.tile_height != 0;
}

// What is wrong with the image `spec` describes, read from a file of
// `file_bytes` bytes, before any buffer is allocated for it; empty if nothing.
std::string spec_problem(const OIIO::ImageSpec& spec, std::size_t file_bytes) {
  // TIFF and EXR store image and tile sizes as unsigned 32-bit numbers, which
  // OpenImageIO keeps in ints: a width of 4026597360 arrives as -268369936, so
  // sizes are read back as stored.
  const auto as_stored = [](int size) { return std::int64_t(std::uint32_t(size)); };
  if (std::string size = raster_size_problem(as_stored(spec.width), as_stored(spec.height));
      !size.empty())
    return size;
  // OpenImageIO addresses pixels by int coordinates from the origin, so the
  // data window must end within int range (a TIFF's YPosition can put the
  // origin at 2147483520, and row 128 would then overflow).
  const std::int64_t end_x = std::int64_t(spec.x) + spec.width;
  const std::int64_t end_y = std::int64_t(spec.y) + spec.height;
  const std::int64_t end_z = std::int64_t(spec.z) + spec.depth;
  constexpr std::int64_t kLastCoordinate = std::numeric_limits<int>::max();
  if (end_x > kLastCoordinate || end_y > kLastCoordinate || end_z > kLastCoordinate) {
    return "the pixels start at (" + std::to_string(spec.x) + ", " + std::to_string(spec.y) +
           ") and would end past coordinate " + std::to_string(kLastCoordinate) +
           "; the origin plus the size must stay within it";
  }
  // Each tile of a tiled file is decoded into a buffer of its size.
  if (is_tiled(spec)) {
    const std::int64_t depth = std::max<std::int64_t>(as_stored(spec.tile_depth), 1);
    if (std::string tiles =
            tile_size_problem(as_stored(spec.tile_width), as_stored(spec.tile_height) * depth);
        !tiles.empty())
      return "the file has " + tiles;
  }
  if (spec.nchannels < 1 || spec.nchannels > 4 || spec.depth != 1) {
    return std::to_string(spec.nchannels) +
           " channels; an image must have 1 to 4 channels (and one depth slice)";
  }
  // No compression used by these formats expands data more than about 1032:1
  // (deflate); a header that claims more samples than the file can hold is
  // refused before the buffer is allocated, so a tiny file cannot claim gigabytes.
  // Uncompressed samples are all in the file, so their bits must be there: a
  // TIFF packs 1- to 16-bit samples at their own depth, stores a palette image
  // as one index per pixel (read as RGB), and YCbCr as at least its luma per
  // pixel (the chroma may be subsampled).
  const double samples = double(spec.width) * spec.height * spec.nchannels;
  const bool uncompressed = spec.get_string_attribute("compression") == "none";
  const int photometric = spec.get_int_attribute("tiff:PhotometricInterpretation", -1);
  constexpr int kPalette = 3, kYCbCr = 6;  // TIFF 6.0 PhotometricInterpretation
  const int stored_channels = photometric == kPalette || photometric == kYCbCr ? 1 : spec.nchannels;
  const int bits = spec.get_int_attribute(
      "tiff:BitsPerSample",
      spec.get_int_attribute("oiio:BitsPerSample", int(spec.format.size()) * 8));
  const double stored_bytes =
      double(spec.width) * spec.height * stored_channels * std::max(bits, 1) / 8.0;
  if (samples * 4.0 > 64.0 * (1 << 20) && samples * 4.0 > 4200.0 * double(file_bytes)) {
    return "the header claims " + std::to_string(spec.width) + "x" + std::to_string(spec.height) +
           "x" + std::to_string(spec.nchannels) + " samples, more than the file's " +
           std::to_string(file_bytes) + " bytes can hold";
  }
  if (uncompressed && stored_bytes > double(file_bytes)) {
    return "the header claims " + std::to_string(spec.width) + "x" + std::to_string(spec.height) +
           "x" + std::to_string(stored_channels) + " uncompressed samples of " +
           std::to_string(bits) + " bits, more than the file's " + std::to_string(file_bytes) +
           " bytes can hold";
  }
  return {};
}

std::string read(std::string_view bytes, const char* format, const char* extension,
                 RasterFile& file) {
  CheckedMemReader proxy(bytes.data(), bytes.size());
  std::optional<QuietStderr> quiet;  // only libpng prints; elsewhere stderr keeps sanitizer reports
  if (std::string_view(format) == "png") quiet.emplace();
  OIIO::ImageSpec config;
  auto in = OIIO::ImageInput::create(format, false, &config, &proxy);
  if (!in) return "cannot decode " + std::string(format) + " images";
  in->set_ioproxy(&proxy);
  OIIO::ImageSpec spec;
  const std::string stand_in = std::string(kStandIn) + extension;
  if (!in->open(stand_in, spec)) {
    const std::string why = read_error(in->geterror(), stand_in);
    std::string kind(extension + 1);
    for (char& ch : kind) ch = char(std::toupper(static_cast<unsigned char>(ch)));
    if (kind == "TIF") kind = "TIFF";
    return "not a readable " + kind + " image" + (why.empty() ? std::string() : ": " + why);
  }
  if (std::string problem = spec_problem(spec, bytes.size()); !problem.empty()) return problem;
  file.raster = Raster(spec.width, spec.height, spec.nchannels);
  file.description = spec.get_string_attribute("ImageDescription");
  file.bits = int(spec.format.size()) * 8;
  // The samples are read as stored, then converted: asked for floats, OpenImageIO
  // would convert through a 64 MiB buffer per read whatever the image's size.
  // A TIFF in strips is read one scanline at a time, through libtiff's own
  // strip buffer: OpenImageIO's many-scanline path sizes its buffer by the
  // RowsPerStrip tag unclamped, so a 250-byte file with 80000 rows per strip
  // made it allocate gigabytes (or overflow and throw).
  std::vector<std::byte> stored(spec.image_bytes(true));
  bool decoded = true;
  if (std::string_view(format) == "tiff" && !is_tiled(spec)) {
    const std::size_t row = spec.scanline_bytes(true);
    for (int y = 0; y < spec.height && decoded; ++y)
      decoded = in->read_scanline(spec.y + y, spec.z, OIIO::TypeDesc::UNKNOWN,
                                  stored.data() + std::size_t(y) * row);
  } else {
    decoded = in->read_image(0, 0, 0, spec.nchannels, OIIO::TypeDesc::UNKNOWN, stored.data());
  }
  if (!decoded) {
    const std::string why = read_error(in->geterror(), stand_in);
    return "truncated or corrupt image data" + (why.empty() ? std::string() : ": " + why);
  }
  in->close();
  if (!convert_to_float(spec, stored.data(), file.raster.values.data()))
    return "cannot convert " + std::string(spec.format.c_str()) + " samples to float";
  return {};
}

// read, with a failure to allocate reported as bad input: the container checks
// bound what a file can claim, and an allocation that still fails (std::bad_alloc,
// or std::length_error for a size no vector can hold) comes from sizes the file
// gave a decoder.
std::string read_guarded(std::string_view bytes, const char* format, const char* extension,
                         RasterFile& file) {
  constexpr const char* kNoMemory = "decoding the image needs more memory than is available";
  try {
    return read(bytes, format, extension, file);
  } catch (const std::bad_alloc&) {
    return kNoMemory;
  } catch (const std::length_error&) {
    return kNoMemory;
  }
}

constexpr RasterCodec kCodec{write, read_guarded};

}  // namespace

}  // namespace sightline::meshing

extern "C" __attribute__((visibility("default"))) const sightline::meshing::RasterCodec*
sightline_raster_codec() {
  return &sightline::meshing::kCodec;
}
