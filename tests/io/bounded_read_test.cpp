// The bounded reader: whole regular files within the limit, every other kind of path refused with its reason.
#include <catch2/catch.hpp>
#include <sys/stat.h>

#include <fstream>

#include "io/bounded_read.h"
#include "io_test_util.h"

TEST_CASE("bounded reader returns a regular file's bytes, NUL bytes included", "[io][read]") {
  const io_test::ScratchDir dir("read");
  const std::string path = (dir.path() / "a.bin").string();
  const std::string bytes("ab\0cd", 5);
  std::ofstream(path, std::ios::binary) << bytes;
  CHECK(io::readBoundedFile(path, 5, "robot file") == bytes);
}

TEST_CASE("bounded reader refuses a missing path, a folder, a FIFO and a file over the limit with the reason",
          "[io][read]") {
  const io_test::ScratchDir dir("refuse");
  CHECK_THROWS_WITH(io::readBoundedFile((dir.path() / "none").string(), 10, "scene file"), "no such file");
  CHECK_THROWS_WITH(io::readBoundedFile(dir.path().string(), 10, "scene file"), "is a directory, not a scene file");
  const std::string fifo = (dir.path() / "pipe").string();
  REQUIRE(::mkfifo(fifo.c_str(), 0600) == 0);
  CHECK_THROWS_WITH(io::readBoundedFile(fifo, 10, "robot file"), "is a FIFO, not a robot file");  // must not block
  const std::string big = (dir.path() / "big").string();
  std::ofstream(big) << "0123456789x";
  CHECK_THROWS_WITH(io::readBoundedFile(big, 10, "robot file"), "file is 11 bytes, larger than the limit of 10 bytes");
}
