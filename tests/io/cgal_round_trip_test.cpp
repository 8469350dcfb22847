// Real meshes from CGAL's data set through every writable text/binary format and back: positions
// must come back bit-exact and triangles identical, in the same order.
#include <catch2/catch.hpp>

#include "io/io_test_helpers.h"
#include "io/mesh_io.h"

using namespace sdm;
using namespace sdm::test;

namespace {

void checkRoundTrips(const std::string& name) {
  const auto dir = scratchDir("cgal-round-trip-" + name);
  const Mesh original = readMesh(cgalMesh(name));
  REQUIRE(original.faceCount() > 0);
  for (const char* extension : {".off", ".ply", ".obj"}) {
    INFO(name << extension);
    // First from the OFF document (write-back for .off, generic for the others), then once more
    // from the document the new file gave (write-back in every format).
    const auto first = dir / (name + extension);
    writeMesh(original, first);
    const Mesh once = readMesh(first);
    CHECK(sameBits(once.positions, original.positions));
    CHECK(once.triangles == original.triangles);

    const auto second = dir / (name + "-again" + extension);
    writeMesh(once, second);
    const Mesh twice = readMesh(second);
    CHECK(sameBits(twice.positions, original.positions));
    CHECK(twice.triangles == original.triangles);
    CHECK(readFile(second) == readFile(first));  // write-back of an unchanged mesh changes nothing
  }
}

}  // namespace

TEST_CASE("Round trips: CGAL's cow through OFF, PLY and OBJ", "[io][round-trip]") {
  checkRoundTrips("cow");
}

TEST_CASE("Round trips: CGAL's camel through OFF, PLY and OBJ", "[io][round-trip]") {
  checkRoundTrips("camel");
}

TEST_CASE("Round trips: CGAL's bunny00 through OFF, PLY and OBJ", "[io][round-trip][slow]") {
  checkRoundTrips("bunny00");
}

TEST_CASE("Round trips: every CGAL OFF file reads, and survives OFF write-back", "[io][round-trip][slow]") {
  const auto dir = scratchDir("cgal-every-off");
  std::size_t files = 0;
  for (const auto& entry : std::filesystem::directory_iterator(cgalMesh("bunny00").parent_path())) {
    if (entry.path().extension() != ".off") continue;
    INFO(entry.path().filename().string());
    const Mesh mesh = readMesh(entry.path());
    const auto copy = dir / entry.path().filename();
    writeMesh(mesh, copy);
    const Mesh again = readMesh(copy);
    CHECK(sameBits(again.positions, mesh.positions));
    CHECK(again.triangles == mesh.triangles);
    ++files;
  }
  CHECK(files > 100);
}
