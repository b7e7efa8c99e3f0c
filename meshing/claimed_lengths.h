#pragma once

#include <string>
#include <string_view>

namespace sightline::meshing {

// Checks the lengths an image file's container claims for its parts against
// the bytes that follow them, before any decoder sees the file: each chunk of
// a PNG, each header attribute of an OpenEXR file (every part's header, for a
// multi-part file). Decoders allocate what these lengths claim before they
// read (libpng for text chunks, OpenEXR for attributes of unknown types), so a
// few hundred bytes could claim gigabytes. `format` is "png", "openexr" or
// another format (which has nothing checked here); a file without its format's
// magic number is left to the decoder. An EXR attribute or type name longer
// than the file's flags allow (31 or 255 characters) is refused too. Throws
// curves::InputError naming `where`, the part, its offset and both lengths.
void check_claimed_lengths(std::string_view bytes, std::string_view format,
                           const std::string& where);

}  // namespace sightline::meshing
