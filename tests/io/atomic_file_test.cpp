// Atomic output files: written through symbolic links to their targets, straight into FIFOs (and devices), never
// renamed over anything that is not a regular file.
#include <catch2/catch.hpp>
#include <sys/stat.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <thread>

#include "io_test_util.h"
#include "io/atomic_file.h"
#include "io/folder_lock.h"

namespace fs = std::filesystem;

using io_test::readText;
using io_test::ScratchDir;

TEST_CASE("an atomic write through a symbolic link replaces its target and keeps the link", "[io][output]") {
  const ScratchDir scratch("link");
  const fs::path& d = scratch.path();
  std::ofstream(d / "target.txt") << "old";
  fs::create_symlink("target.txt", d / "link.txt");
  io::writeFileAtomically((d / "link.txt").string(), "new");
  CHECK(fs::is_symlink(d / "link.txt"));
  CHECK(readText((d / "target.txt").string()) == "new");
  // a dangling link: the file it names is made
  fs::create_symlink("later.txt", d / "dangling.txt");
  io::writeFileAtomically((d / "dangling.txt").string(), "made");
  CHECK(fs::is_symlink(d / "dangling.txt"));
  CHECK(readText((d / "later.txt").string()) == "made");
  for (const auto& e : fs::directory_iterator(d)) CHECK(e.path().filename().string().find(".tmp.") == std::string::npos);
}

TEST_CASE("an atomic write into a FIFO goes straight to its reader and leaves the FIFO in place", "[io][output]") {
  const ScratchDir scratch("fifo");
  const fs::path& d = scratch.path();
  const fs::path fifo = d / "pipe";
  REQUIRE(::mkfifo(fifo.c_str(), 0600) == 0);
  SECTION("with a reader") {
    std::string got;
    std::thread reader([&] { got = readText(fifo.string()); });
    // the reader's open may come after ours is tried: try until it is there
    bool written = false;
    for (int attempt = 0; attempt < 500 && !written; ++attempt) {
      try {
        io::writeFileAtomically(fifo.string(), "through the pipe");
        written = true;
      } catch (const io::OutputError&) {
        std::this_thread::sleep_for(std::chrono::milliseconds(10));
      }
    }
    REQUIRE(written);
    reader.join();
    CHECK(got == "through the pipe");
  }
  SECTION("without a reader: an error naming the FIFO, not a wait") {
    try {
      io::writeFileAtomically(fifo.string(), "nobody");
      FAIL("no error");
    } catch (const io::OutputError& e) {
      CHECK(std::string(e.what()) == fifo.string() + ": cannot write: no process reads the FIFO");
    }
  }
  struct stat st {};
  REQUIRE(::stat(fifo.c_str(), &st) == 0);
  CHECK(S_ISFIFO(st.st_mode));
}

TEST_CASE("an atomic write to an empty path is refused", "[io][output]") {
  CHECK_THROWS_WITH(io::writeFileAtomically("", "x"), "output path: expected a file name, got an empty one");
}

TEST_CASE("an atomic write keeps the permissions of the file it replaces, and a new file follows the umask",
          "[io][output]") {
  const ScratchDir scratch("mode");
  const std::string old_file = (scratch.path() / "old.txt").string(), new_file = (scratch.path() / "new.txt").string();
  io::writeFileAtomically(old_file, "a");
  fs::permissions(old_file, fs::perms::owner_read | fs::perms::owner_write | fs::perms::group_read);
  io::writeFileAtomically(old_file, "b");
  CHECK(fs::status(old_file).permissions() == (fs::perms::owner_read | fs::perms::owner_write | fs::perms::group_read));
  const mode_t mask = ::umask(022);
  ::umask(mask);
  io::writeFileAtomically(new_file, "c");
  CHECK(static_cast<mode_t>(fs::status(new_file).permissions()) == (0666 & ~mask));
}

TEST_CASE("an atomic write through a chain of dangling links makes the file at its end", "[io][output]") {
  const ScratchDir scratch("chain");
  const fs::path& d = scratch.path();
  fs::create_directories(d / "sub");
  fs::create_symlink("l2", d / "l1");
  fs::create_symlink("sub/target.txt", d / "l2");
  io::writeFileAtomically((d / "l1").string(), "end");
  CHECK(fs::is_symlink(d / "l1"));
  CHECK(fs::is_symlink(d / "l2"));
  CHECK(readText((d / "sub" / "target.txt").string()) == "end");
}

TEST_CASE("a folder lock is exclusive while held and free once released", "[io][lock]") {
  const io_test::ScratchDir dir("folder_lock");
  const std::string folder = (dir.path() / "scene").string();
  {
    const io::FolderLock first(folder);
    CHECK(std::filesystem::is_directory(folder));
    CHECK_THROWS_WITH(io::FolderLock(folder), folder + ": another run is writing this folder");
  }
  CHECK_NOTHROW(io::FolderLock(folder));
}

TEST_CASE("an output path that names a folder is refused before anything is made", "[io][atomic]") {
  io_test::ScratchDir dir("atomic_folder_name");
  for (const std::string name : {"nodir/", "nodir/.", "nodir/.."}) {
    const std::string path = (dir.path() / name).string();
    CHECK_THROWS_WITH(io::writeFileAtomically(path, "x"), Catch::Contains(path + ": names a folder"));
  }
  CHECK(std::filesystem::is_empty(dir.path()));  // no folder made for it
}
