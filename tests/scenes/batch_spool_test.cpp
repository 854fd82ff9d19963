// The stores on disk that keep a batch's memory flat: records by index, and the table of scene names.
#include <catch2/catch.hpp>

#include <string>
#include <thread>
#include <vector>

#include "scenes/batch_spool.h"

TEST_CASE("records put from several threads in any order read back whole, and missing ones empty",
          "[scenes][batch]") {
  scenes::RecordSpool spool;
  std::vector<std::thread> threads;
  for (int t = 0; t < 4; ++t)
    threads.emplace_back([&spool, t] {
      for (std::size_t i = static_cast<std::size_t>(t); i < 2000; i += 4)
        if (i != 1234) spool.put(1999 - i, std::string(i % 50, static_cast<char>('a' + i % 26)) + std::to_string(i));
    });
  for (std::thread& t : threads) t.join();
  CHECK(spool.size() == 2000);
  for (std::size_t i = 0; i < 2000; ++i) {
    if (i == 1234) continue;
    const std::size_t j = 1999 - i;
    REQUIRE(spool.get(j) == std::string(i % 50, static_cast<char>('a' + i % 26)) + std::to_string(i));
  }
  CHECK_FALSE(spool.has(1999 - 1234));
  CHECK(spool.get(1999 - 1234).empty());
  CHECK(spool.get(5000).empty());
  spool.put(3, "");
  CHECK(spool.has(3));
  CHECK(spool.get(3).empty());
}

TEST_CASE("the name table gives each name to the first scene that claims it", "[scenes][batch]") {
  scenes::NameTable names(1000);
  for (std::size_t i = 0; i < 1000; ++i) CHECK(names.claim("scene_" + std::to_string(i), i) == i);
  CHECK(names.claim("scene_7", 1000) == 7);
  CHECK(names.claim("scene_999", 1001) == 999);
  CHECK(names.claim("", 1002) == 1002);
  CHECK(names.claim("", 1003) == 1002);
}
