// The dispatcher: formats chosen by extension (any case), STL refused on output, and every
// reader's errors reaching the caller as InputError that names the file.
#include <catch2/catch.hpp>

#include "io/io_test_helpers.h"
#include "io/mesh_io.h"

using namespace sdm;
using namespace sdm::test;

TEST_CASE("Dispatch: readMesh and writeMesh pick the format by extension", "[io][dispatch]") {
  const auto dir = scratchDir("dispatch");
  const Mesh cow = readMesh(cgalMesh("cow"));
  for (const char* name : {"cow.OFF", "cow.Ply", "cow.obj"}) {
    INFO(name);
    writeMesh(cow, dir / name);
    const Mesh again = readMesh(dir / name);
    CHECK(sameBits(again.positions, cow.positions));
    CHECK(again.triangles == cow.triangles);
  }
  CHECK(readFile(dir / "cow.Ply").rfind("ply\nformat binary_little_endian 1.0\n", 0) == 0);
  CHECK(readFile(dir / "cow.obj").rfind("# written by sdm\nv ", 0) == 0);
  CHECK_THAT(inputErrorOf([&] { writeMesh(cow, dir / "cow.stl"); }), Catch::Contains("does not write it"));
  CHECK_FALSE(std::filesystem::exists(dir / "cow.stl"));

  const Mesh pig = readMesh(cgalMesh("bunny00").parent_path() / "pig.stl");
  CHECK(pig.faceCount() > 0);
}

TEST_CASE("Dispatch: a bad-input corpus, each refused with an InputError naming the file",
          "[io][dispatch][errors]") {
  const auto dir = scratchDir("dispatch-bad");
  const std::vector<std::pair<std::string, std::string>> corpus = {
      {"truncated.stl", std::string(80, ' ') + std::string("\xe8\x03\0\0", 4) + std::string(150, '\0')},
      {"truncated.ply",
       "ply\nformat binary_little_endian 1.0\nelement vertex 10\nproperty float x\nproperty float y\n"
       "property float z\nend_header\n" +
           std::string(50, '\0')},
      {"counts.off", "OFF\n8 6 0\n0 0 0\n1 0 0\n"},
      {"range.off", "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 3\n"},
      {"range.ply",
       "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\nproperty float z\n"
       "element face 1\nproperty list uchar int vertex_indices\nend_header\n0 0 0\n1 0 0\n0 1 0\n3 0 1 3\n"},
      {"range.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 5\n"},
      {"number.off", "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0x\n3 0 1 2\n"},
      {"number.obj", "v 0 0 0\nv 1 0 0\nv 0 1 -\nf 1 2 3\n"},
      {"absurd.off", "OFF\n2147483648 0 0\n" + std::string(80, ' ')},
      {"absurd.ply",
       "ply\nformat ascii 1.0\nelement vertex 2147483648\nproperty float x\nproperty float y\n"
       "property float z\nend_header\n0 0 0\n"},
      {"garbage.stl", "solid but then \x01\x02 nothing"},
      {"empty-ish.obj", "\n"},
  };
  for (const auto& [name, bytes] : corpus) {
    INFO(name);
    const auto path = writeScratchFile(dir, name, bytes);
    if (name == "empty-ish.obj") {
      CHECK(readMesh(path).vertexCount() == 0);  // valid to read; validation reports it
      continue;
    }
    const std::string message = inputErrorOf([&] { readMesh(path); });
    CHECK(message.rfind(path.string() + ": ", 0) == 0);
    CHECK(message.find('\n') == std::string::npos);
  }
  CHECK_THAT(inputErrorOf([&] { readMesh(dir / "missing.off"); }), Catch::Contains("no such file"));
}
