// tinygltf's implementation (Debian's libtinygltf-dev ships the header),
// compiled here without its image decoders and without reading external
// images: sightline reads geometry only. Third-party code, built without the
// project's warnings (scene/CMakeLists.txt).
// (TINYGLTF_NO_STB_IMAGE and the others are set for every source of
// sightline_scene, so that all see one TinyGLTF class.)
#define TINYGLTF_IMPLEMENTATION
#include <tiny_gltf.h>
