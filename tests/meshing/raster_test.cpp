// Raster and heightfield files through OpenImageIO: round trips of 8- and
// 16-bit PNG, EXR and TIFF, the recorded height range, and clear errors for
// bad files.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <vector>

#include <gtest/gtest.h>

#include "core/input_error.h"
#include "meshing/heightfield.h"
#include "meshing/raster.h"
#include "meshing/raster_crop.h"

namespace sightline::meshing {
namespace {

std::filesystem::path temp(const std::string& name) {
  const auto dir = std::filesystem::temp_directory_path() / "sightline_raster_test";
  std::filesystem::create_directories(dir);
  return dir / name;
}

// A file of tests/data/images.
std::filesystem::path test_image(const std::string& name) {
  return std::filesystem::path(SIGHTLINE_TEST_DATA) / "images" / name;
}

Raster ramp(int w, int h, float lo, float hi) {
  Raster r(w, h, 1);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) r.at(x, y) = lo + (hi - lo) * float(x + y * w) / float(w * h - 1);
  return r;
}

// A TIFF field: tag, type (3 SHORT, 4 LONG) and values.
struct TiffField {
  std::uint16_t tag;
  std::uint16_t type;
  std::vector<std::uint32_t> values;
};

// A little-endian TIFF (TIFF 6.0, sections 2 and 3) with `samples` as one
// uncompressed strip after the header, then the image file directory with
// `fields` and the strip's offset and byte count, then the values that do not
// fit in a field's 4 bytes.
std::string tiff_file(std::vector<TiffField> fields, const std::string& samples) {
  const auto u16 = [](std::string& out, std::uint32_t v) {
    out += char(v & 0xff);
    out += char(v >> 8 & 0xff);
  };
  const auto u32 = [&](std::string& out, std::uint32_t v) {
    u16(out, v & 0xffff);
    u16(out, v >> 16);
  };
  fields.push_back({273, 4, {8}});
  fields.push_back({279, 4, {std::uint32_t(samples.size())}});
  std::sort(fields.begin(), fields.end(), [](auto& a, auto& b) { return a.tag < b.tag; });
  std::string out = "II*";
  out += '\0';
  const std::uint32_t ifd = std::uint32_t(8 + samples.size() + samples.size() % 2);
  u32(out, ifd);
  out += samples;
  out.resize(ifd, '\0');
  const std::uint32_t extra = ifd + 2 + 12 * std::uint32_t(fields.size()) + 4;
  std::string values;
  u16(out, std::uint32_t(fields.size()));
  for (const TiffField& field : fields) {
    u16(out, field.tag);
    u16(out, field.type);
    u32(out, std::uint32_t(field.values.size()));
    std::string data;
    for (std::uint32_t v : field.values) field.type == 3 ? u16(data, v) : u32(data, v);
    if (data.size() > 4) {
      u32(out, extra + std::uint32_t(values.size()));
      values += data;
    } else {
      data.resize(4, '\0');
      out += data;
    }
  }
  u32(out, 0);  // no next directory
  return out + values;
}

// `file` is a width x height RGB raster whose sample (x, y, channel) is
// expected(x, y, channel) within `tolerance`.
template <class Expected>
void expect_rgb(const RasterFile& file, int width, int height, Expected expected, float tolerance) {
  ASSERT_EQ(file.raster.channels, 3);
  ASSERT_EQ(file.raster.width, width);
  ASSERT_EQ(file.raster.height, height);
  for (int y = 0; y < height; ++y)
    for (int x = 0; x < width; ++x)
      for (int c = 0; c < 3; ++c)
        ASSERT_NEAR(file.raster.values[(y * width + x) * 3 + c], expected(x, y, c), tolerance)
            << x << "," << y << " channel " << c;
}

TEST(HeightfieldFile, SixteenBitPngRestoresHeightsWithinOneStep) {
  const Raster heights = ramp(33, 17, -0.75f, 1.5f);
  const auto path = temp("heights.png");
  write_heightfield(heights, path);
  const RasterFile file = read_raster(path);
  EXPECT_EQ(file.bits, 16);
  const Raster back = read_heightfield(path);
  ASSERT_EQ(back.width, 33);
  ASSERT_EQ(back.height, 17);
  for (std::size_t i = 0; i < heights.values.size(); ++i)
    EXPECT_NEAR(back.values[i], heights.values[i], 2.25 / 65535 * 0.5 + 1e-6);
}

TEST(HeightfieldFile, ExrAndFloatTiffAreExact) {
  const Raster heights = ramp(9, 7, -3.0f, 1000.0f);
  for (const char* name : {"heights.exr"}) {
    const auto path = temp(name);
    write_heightfield(heights, path);
    EXPECT_EQ(read_heightfield(path).values, heights.values);
  }
  RasterWriteOptions options;
  options.format = SampleFormat::float32;
  write_raster(heights, temp("heights.tif"), options);
  EXPECT_EQ(read_heightfield(temp("heights.tif")).values, heights.values);
}

TEST(RasterFile, ChannelsOfDifferentTypesAreEachConvertedInPlace) {
  // Given an EXR whose channels are half, float and half, and the same image
  // converted to float by oiiotool (tests/data/images, made by OpenImageIO 2.4)
  const RasterFile mixed = read_raster(test_image("mixed_channels.exr"));
  const RasterFile floats = read_raster(test_image("mixed_channels_float.exr"));
  // Then every sample is the one oiiotool wrote, in its channel
  ASSERT_EQ(mixed.raster.channels, 3);
  ASSERT_EQ(mixed.raster.width, 5);
  ASSERT_EQ(mixed.raster.height, 4);
  EXPECT_EQ(mixed.raster.values, floats.raster.values);
  // and the channels differ, so a channel read from the wrong offset would show
  EXPECT_NE(mixed.raster.values[0], mixed.raster.values[1]);
  EXPECT_NE(mixed.raster.values[1], mixed.raster.values[2]);
}

TEST(RasterFile, ATiledImageReadsAsItsScanlineCopy) {
  // A 20x18 half EXR in 8x8 tiles (partial tiles at the right and bottom) and
  // its scanline copy by oiiotool.
  const RasterFile tiled = read_raster(test_image("tiled_half.exr"));
  const RasterFile scanlines = read_raster(test_image("scanline_half.exr"));
  ASSERT_EQ(tiled.raster.width, 20);
  ASSERT_EQ(tiled.raster.height, 18);
  EXPECT_EQ(tiled.raster.values, scanlines.raster.values);
}

TEST(RasterFile, AMultiPartExrReadsAsItsFirstPart) {
  // Two parts (half, then float): every part's header is walked before
  // decoding, and the image read is the first part.
  const RasterFile both = read_raster(test_image("multipart.exr"));
  const RasterFile first = read_raster(test_image("multipart_first.exr"));
  EXPECT_EQ(both.bits, 16);
  EXPECT_EQ(both.raster.values, first.raster.values);
}

TEST(RasterFile, LongAttributeNamesAreReadWhenTheFileSetsTheirFlag) {
  // multipart_first.exr with a 49-character attribute: OpenEXR sets the
  // long-names flag, and names up to 255 characters pass the header walk.
  const RasterFile named = read_raster(test_image("long_names.exr"));
  EXPECT_EQ(named.raster.values, read_raster(test_image("multipart_first.exr")).raster.values);
}

TEST(RasterFile, ATiffInStripsReadsAsItsFloatCopy) {
  // Zip-compressed 16-bit strips of 5 rows, and one LZW strip whose
  // RowsPerStrip is 2^32 - 1, each against oiiotool's float EXR copy (read
  // whole through OpenEXR, not scanline by scanline).
  for (const char* name : {"strips16", "one_strip8"}) {
    SCOPED_TRACE(name);
    const RasterFile strips = read_raster(test_image(std::string(name) + ".tif"));
    const RasterFile copy = read_raster(test_image(std::string(name) + "_float.exr"));
    ASSERT_EQ(strips.raster.width, copy.raster.width);
    ASSERT_EQ(strips.raster.height, copy.raster.height);
    EXPECT_EQ(strips.raster.values, copy.raster.values);
  }
}

TEST(RasterFile, AFloatVectorAttributeOfWholeFloatsPasses) {
  // multipart_first.exr with a floatvector of 5 floats (20 bytes): the header
  // walk refuses only sizes that are not whole floats.
  const RasterFile file = read_raster(test_image("float_vector.exr"));
  EXPECT_EQ(file.raster.values, read_raster(test_image("multipart_first.exr")).raster.values);
}

TEST(RasterFile, AnUncompressedPaletteTiffReadsAsItsColours) {
  // Given 40x30 palette TIFFs of 4 and 8 bits per index, uncompressed: one
  // index per pixel, far fewer bytes than the RGB image they are read as
  for (const int bits : {4, 8}) {
    SCOPED_TRACE(bits);
    const int width = 40, height = 30, entries = 1 << bits;
    const auto index = [&](int x, int y) { return (x * 5 + y * 11) % entries; };
    std::string samples;
    for (int y = 0; y < height; ++y)
      for (int x = 0; x < width; x += 8 / bits) {
        int byte = 0;
        for (int k = 0; k < 8 / bits; ++k) byte = byte << bits | index(x + k, y);
        samples += char(byte);
      }
    std::vector<std::uint32_t> colours(3 * entries);  // red, then green, then blue
    for (int i = 0; i < entries; ++i) {
      colours[i] = std::uint32_t(i * 65535 / (entries - 1));
      colours[entries + i] = 65535 - colours[i];
      colours[2 * entries + i] = std::uint32_t((i * 7 % entries) * 65535 / (entries - 1));
    }
    const std::string bytes = tiff_file({{256, 4, {std::uint32_t(width)}},
                                         {257, 4, {std::uint32_t(height)}},
                                         {258, 3, {std::uint32_t(bits)}},
                                         {259, 3, {1}},  // no compression
                                         {262, 3, {3}},  // palette colour
                                         {277, 3, {1}},
                                         {278, 4, {std::uint32_t(height)}},
                                         {320, 3, colours}},
                                        samples);
    ASSERT_LT(bytes.size(), std::size_t(width * height * 3));
    // When it is read
    const RasterFile file = raster_from_bytes(bytes, ".tif", "palette.tif");
    // Then each pixel is its index's colour, to 8 bits (OpenImageIO reads
    // palette images as 8-bit RGB)
    expect_rgb(
        file, width, height,
        [&](int x, int y, int c) {
          return float(colours[c * entries + index(x, y)] / 257) / 255.0f;
        },
        1e-6f);
  }
}

TEST(RasterFile, AnUncompressedSubsampledYCbCrTiffReadsAsItsLuma) {
  // Given a 40x30 YCbCr TIFF with 2x2 chroma subsampling, uncompressed (six
  // bytes per 2x2 block: four lumas, Cb, Cr; TIFF 6.0 section 21) and neutral
  // chroma, so that every pixel is grey at its luma
  const int width = 40, height = 30;
  const auto luma = [](int x, int y) { return (x * 6 + y * 3) % 256; };
  std::string samples;
  for (int by = 0; by < height; by += 2)
    for (int bx = 0; bx < width; bx += 2) {
      for (int j = 0; j < 2; ++j)
        for (int i = 0; i < 2; ++i) samples += char(luma(bx + i, by + j));
      samples += char(128);
      samples += char(128);
    }
  const std::string bytes = tiff_file({{256, 4, {std::uint32_t(width)}},
                                       {257, 4, {std::uint32_t(height)}},
                                       {258, 3, {8, 8, 8}},
                                       {259, 3, {1}},
                                       {262, 3, {6}},  // YCbCr
                                       {277, 3, {3}},
                                       {278, 4, {std::uint32_t(height)}},
                                       {284, 3, {1}},
                                       {530, 3, {2, 2}}},  // YCbCrSubSampling
                                      samples);
  ASSERT_LT(bytes.size(), std::size_t(width * height * 3));
  // When it is read
  const RasterFile file = raster_from_bytes(bytes, ".tif", "ycbcr.tif");
  // Then red, green and blue are the luma, within one 8-bit step
  expect_rgb(
      file, width, height, [&](int x, int y, int) { return luma(x, y) / 255.0f; },
      1.0f / 255 + 1e-6f);
}

TEST(HeightfieldFile, AnEightBitImageGivesHeightsInTheUnitInterval) {
  Raster grey(4, 3, 3);
  for (std::size_t i = 0; i < grey.values.size(); ++i) grey.values[i] = float(i % 3) * 0.5f;
  RasterWriteOptions options;
  options.encode_srgb = false;
  write_raster(grey, temp("grey.png"), options);
  const Raster heights = read_heightfield(temp("grey.png"));
  ASSERT_EQ(heights.channels, 1);
  // The mean of the colour channels: (0 + 0.5 + 1) / 3, to 8 bits.
  for (float v : heights.values) EXPECT_NEAR(v, 0.5f, 1.0f / 255);
}

TEST(RasterFile, ColourIsEncodedToSrgbInEightBitFiles) {
  Raster colour(1, 1, 3);
  colour.values = {0.0f, 0.5f, 1.0f};
  write_raster(colour, temp("colour.png"));
  const RasterFile file = read_raster(temp("colour.png"));
  EXPECT_NEAR(file.raster.values[0], 0.0f, 1e-6);
  EXPECT_NEAR(file.raster.values[1], 0.7354f, 1.0f / 255);  // sRGB of linear 0.5
  EXPECT_NEAR(file.raster.values[2], 1.0f, 1e-6);
}

TEST(RasterFile, RefusesBadFilesNamingThem) {
  EXPECT_THROW(raster_from_bytes("not a png at all", ".png", "x.png"), core::InputError);
  EXPECT_THROW(raster_from_bytes("", ".exr", "x.exr"), core::InputError);
  EXPECT_THROW(raster_from_bytes("II*\0garbage", ".tif", "x.tif"), core::InputError);
  EXPECT_THROW(raster_from_bytes("\x89PNG", ".bmp", "x.bmp"), core::InputError);
  // A PNG cut short inside its pixels.
  write_heightfield(ramp(64, 64, 0, 1), temp("whole.png"));
  std::ifstream in(temp("whole.png"), std::ios::binary);
  std::string bytes((std::istreambuf_iterator<char>(in)), {});
  try {
    raster_from_bytes(std::string_view(bytes).substr(0, bytes.size() / 2), ".png", "cut.png");
    FAIL();
  } catch (const core::InputError& error) {
    EXPECT_EQ(std::string(error.what()).rfind("cut.png: ", 0), 0u) << error.what();
  }
  EXPECT_THROW(write_raster(Raster(2, 2, 1), temp("x.bmp")), core::InputError);
}

TEST(HeightfieldFile, RefusesTooSmallAndNonFiniteHeights) {
  Raster tiny(1, 5, 1);
  RasterWriteOptions options;
  options.format = SampleFormat::float32;
  write_raster(tiny, temp("tiny.exr"), options);
  EXPECT_THROW(read_heightfield(temp("tiny.exr")), core::InputError);
  Raster nan(3, 3, 1);
  nan.at(1, 2) = NAN;
  write_raster(nan, temp("nan.exr"), options);
  try {
    read_heightfield(temp("nan.exr"));
    FAIL();
  } catch (const core::InputError& error) {
    EXPECT_NE(std::string(error.what()).find("column 1, row 2 is nan"), std::string::npos)
        << error.what();
  }
  EXPECT_THROW(write_heightfield(nan, temp("nan.png")), core::InputError);
  EXPECT_FALSE(std::filesystem::exists(temp("nan.png")));
}

// Given a 7 x 5 raster of two channels whose values name their pixel,
// Then a crop holds exactly its window, each pixel repeated zoom x zoom
// times, and windows outside the raster or zooms out of range are refused.
TEST(RasterCrop, AWindowZoomedRepeatsEachPixel) {
  Raster r(7, 5, 2);
  for (int y = 0; y < 5; ++y)
    for (int x = 0; x < 7; ++x) {
      r.at(x, y, 0) = float(x);
      r.at(x, y, 1) = float(y);
    }
  const Raster c = crop(r, {2, 1, 4, 3}, 3);
  ASSERT_EQ(c.width, 12);
  ASSERT_EQ(c.height, 9);
  for (int y = 0; y < 9; ++y)
    for (int x = 0; x < 12; ++x) {
      EXPECT_EQ(c.at(x, y, 0), float(2 + x / 3));
      EXPECT_EQ(c.at(x, y, 1), float(1 + y / 3));
    }
  EXPECT_EQ(crop(r, {0, 0, 7, 5}).values, r.values);
  EXPECT_THROW(crop(r, {4, 0, 4, 1}), core::InputError);
  EXPECT_THROW(crop(r, {-1, 0, 2, 2}), core::InputError);
  EXPECT_THROW(crop(r, {0, 0, 0, 2}), core::InputError);
  EXPECT_THROW(crop(r, {0, 0, 2, 2}, 0), core::InputError);
  EXPECT_THROW(crop(r, {0, 0, 2, 2}, kMaxZoom + 1), core::InputError);
}

}  // namespace
}  // namespace sightline::meshing
