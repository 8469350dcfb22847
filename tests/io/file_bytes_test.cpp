// Only regular files are read: a FIFO, a device (also through a symbolic link) or a folder is
// refused at once, never waited on or read forever; and a file's name cannot break the
// one-line message.
#include "io/input/file_bytes.h"

#include <sys/stat.h>

#include <catch2/catch.hpp>

#include "io/input/read_error.h"
#include "io/io_test_helpers.h"
#include "io/mesh_io.h"

using namespace sdm;
using namespace sdm::test;

TEST_CASE("files: a regular file is read whole, through a symbolic link too", "[io][files]") {
  const auto dir = scratchDir("files-regular");
  std::string bytes(200000, 'x');
  bytes[123456] = '\0';
  const auto path = writeScratchFile(dir, "data.bin", bytes);
  CHECK(readFileBytes(path) == bytes);
  std::filesystem::create_symlink(path, dir / "link.bin");
  CHECK(readFileBytes(dir / "link.bin") == bytes);
  CHECK(readFileBytes(writeScratchFile(dir, "empty.bin", "")).empty());
}

TEST_CASE("files: a FIFO, a device and a folder are refused without reading", "[io][files][errors]") {
  const auto dir = scratchDir("files-special");
  const auto fifo = dir / "pipe.obj";
  REQUIRE(::mkfifo(fifo.c_str(), 0600) == 0);  // no writer: a blocking open would wait for ever
  CHECK_THAT(
      inputErrorOf([&] { readFileBytes(fifo); }),
      Catch::Equals(fifo.string() +
                    ": is not a regular file (a device, FIFO or socket); sdm reads only regular files"));
  CHECK_THAT(inputErrorOf([&] { readMesh(fifo); }), Catch::Contains("is not a regular file"));

  // /dev/zero never ends: reading it would fill memory.
  std::filesystem::create_symlink("/dev/zero", dir / "zero.off");
  CHECK_THAT(inputErrorOf([&] { readMesh(dir / "zero.off"); }),
             Catch::Contains("zero.off: is not a regular file"));
  std::filesystem::create_symlink(fifo, dir / "pipe-link.ply");
  CHECK_THAT(inputErrorOf([&] { readMesh(dir / "pipe-link.ply"); }),
             Catch::Contains("is not a regular file"));
  std::filesystem::create_symlink("/dev/zero", dir / "zero.glb");
  CHECK_THAT(inputErrorOf([&] { readMesh(dir / "zero.glb"); }),
             Catch::Contains("zero.glb: is not a regular file"));

  std::filesystem::create_directory(dir / "folder.stl");
  CHECK_THAT(inputErrorOf([&] { readFileBytes(dir / "folder.stl"); }),
             Catch::EndsWith("folder.stl: is a folder, not a file"));
  CHECK_THAT(inputErrorOf([&] { readFileBytes(dir / "missing.obj"); }),
             Catch::Contains("cannot open (No such file or directory)"));
}

TEST_CASE("files: control characters in a file name are escaped in messages", "[io][files][errors]") {
  CHECK(displayPath("plain/ünïcode name.obj") == "plain/ünïcode name.obj");
  CHECK(displayPath("two\nlines\t\x1b[31m\x7f.obj") == "two\\nlines\\t\\x1b[31m\\x7f.obj");

  const auto dir = scratchDir("files-names");
  const auto path = writeScratchFile(dir, "bad\nname\r.obj", "v 0 0 0\nf 1 2 3\n");
  const std::string message = inputErrorOf([&] { readMesh(path); });
  CHECK(message.find('\n') == std::string::npos);
  CHECK(message.find('\r') == std::string::npos);
  CHECK_THAT(message, Catch::Contains("bad\\nname\\r.obj: face 0 uses vertex 2"));
}
