#pragma once

#include <string>
#include <string_view>

namespace sightline::meshing {

// Checks what an image file's container claims before any decoder sees the
// file, where a decoder trusts it: the length of each chunk of a PNG and of
// each header attribute of an OpenEXR file (every part's header, for a
// multi-part file) against the bytes that follow (libpng and OpenEXR allocate
// what these lengths claim before they read, so a few hundred bytes could
// claim gigabytes); the length of EXR attribute and type names (31 characters,
// or 255 when the file sets its long-names flag); and the pixel type of each
// channel of an EXR channel list (0 uint, 1 half, 2 float: OpenImageIO aborts
// the process on any other); and the size of each EXR data window, against
// the limits of raster.h (OpenEXR sizes its line buffers by it). `format` is "png", "openexr" or
// another format (nothing checked); a file without its format's magic number is left to the
// decoder. Throws curves::InputError naming `where`, the part, its byte
// offset and what it claims.
void check_image_container(std::string_view bytes, std::string_view format,
                           const std::string& where);

}  // namespace sightline::meshing
