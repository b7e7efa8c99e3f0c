#pragma once

#include <string>
#include <string_view>

namespace sightline::meshing {

// Checks what an image file's container claims before any decoder sees the
// file, where a decoder would trust it. PNG: each chunk's length against the
// bytes that follow (libpng allocates what a text chunk claims). OpenEXR, in
// every part's header: each attribute's size against the bytes that follow
// (OpenEXR allocates what an attribute of unknown type claims); names no
// longer than 31 characters (255 with the long-names flag); values of the
// types OpenEXR reads by their own layout (fixed-size types, channel lists,
// string vectors, previews) exactly as long as their size, since OpenEXR reads
// on from where the layout ends; channel pixel types 0 (uint), 1 (half) or
// 2 (float) (OpenImageIO aborts the process on any other); and each data
// window within the limits of raster.h and each tile at most 65536 a side
// and 2^22 pixels (OpenEXR and OpenImageIO size their buffers by them).
// `format` is "png", "openexr" or another format (nothing checked); a file
// without its format's magic number is left to the decoder. Throws
// core::InputError naming `where`, the part, its byte offset and what is wrong.
void check_image_container(std::string_view bytes, std::string_view format,
                           const std::string& where);

}  // namespace sightline::meshing
