// tinygltf's implementation, compiled from Debian's tiny_gltf.h into the fuzz build so that the
// fuzzer's coverage and the sanitizers reach inside it (the product links Debian's libtinygltf).
#define TINYGLTF_IMPLEMENTATION
#define STB_IMAGE_IMPLEMENTATION
#define STB_IMAGE_WRITE_IMPLEMENTATION
#include <tiny_gltf.h>
