// `run` given folders and scene lists: the same batch as the files given one by one, in path order, with shards
// and resumed runs unchanged, and bad input refused before anything is written.
#include <catch2/catch.hpp>

#include <algorithm>
#include <filesystem>
#include <map>
#include <regex>
#include <string>
#include <vector>

#include "cli_runner.h"

namespace fs = std::filesystem;
using Catch::Matchers::Contains;
using tools_test::runCli;
using tools_test::TempDir;

namespace {

// a one-case toy-arm scene: one kinematic step, nothing drawn
std::string tinyScene(const std::string& name, double q1) {
  return (name.empty() ? "" : "name: " + name + "\n") + "robot:\n  urdf: toy_arm\ncases:\n  - {name: c, set: [" +
         std::to_string(q1) + ", 0, 0], steps: 1}\n";
}

void writeAt(const TempDir& dir, const std::string& name, const std::string& text) {
  fs::create_directories(fs::path(dir.path() + "/" + name).parent_path());
  dir.write(name, text);
}

// the batch's printout without its timings: the wall-time column of the table and the progress lines' seconds
std::string withoutTimes(const std::string& text) {
  static const std::regex table(R"( +[0-9]+\.[0-9]{2}  (PASS|FAIL|ERROR|SKIPPED|STOPPED)\n)");
  static const std::regex progress(R"(, [0-9]+\.[0-9]{2} s\))");
  return std::regex_replace(std::regex_replace(text, table, " T  $1\n"), progress, ", T s)");
}

// every file under `folder` by its path relative to it, with its bytes
std::map<std::string, std::string> filesUnder(const std::string& folder) {
  std::map<std::string, std::string> out;
  for (const auto& e : fs::recursive_directory_iterator(folder))
    if (e.is_regular_file())
      out[fs::relative(e.path(), folder).string()] = tools_test::readFile(e.path().string());
  return out;
}

// the names of the scene folders written under `folder`, sorted
std::vector<std::string> sceneFolders(const std::string& folder) {
  std::vector<std::string> out;
  if (!fs::exists(folder)) return out;
  for (const auto& e : fs::directory_iterator(folder)) out.push_back(e.path().filename().string());
  std::sort(out.begin(), out.end());
  return out;
}

// a bad-input refusal: exit 2, nothing on stdout, one line on stderr containing `what`
void requireRefusal(const tools_test::CliResult& r, const std::string& what) {
  INFO("stderr: " << r.err);
  CHECK(r.exit_code == 2);
  CHECK(r.out.empty());
  CHECK(std::count(r.err.begin(), r.err.end(), '\n') == 1);
  CHECK_THAT(r.err, Contains(what));
}

}  // namespace

TEST_CASE("run DIR runs every scene file under it in path order, as the same files given one by one",
          "[tools][cli][batch]") {
  TempDir dir;
  writeAt(dir, "sets/b.yaml", tinyScene("", 0.2));
  writeAt(dir, "sets/a.yaml", tinyScene("", 0.1));
  writeAt(dir, "sets/sub/c.yml", tinyScene("", 0.3));
  writeAt(dir, "sets/notes.txt", "not a scene");
  const auto by_folder = runCli({"run", "sets", "--out", "by_folder", "-j", "1"}, dir.path());
  const auto by_file =
      runCli({"run", "sets/a.yaml", "sets/b.yaml", "sets/sub/c.yml", "--out", "by_file", "-j", "1"}, dir.path());
  INFO(by_folder.err);
  REQUIRE(by_folder.exit_code == 0);
  REQUIRE(by_file.exit_code == 0);
  const std::string table = withoutTimes(by_folder.out);
  CHECK(table.find("\na ") < table.find("\nb "));
  CHECK(table.find("\nb ") < table.find("\nc "));
  CHECK_THAT(table, Contains("PASS: 3 of 3 scenes passed"));
  // byte for byte the same printout (but the times), progress and files
  std::string expected = withoutTimes(by_file.out);
  expected.replace(expected.find("outputs in by_file/"), 19, "outputs in by_folder/");
  CHECK(table == expected);
  CHECK(withoutTimes(by_folder.err) == withoutTimes(by_file.err));
  const auto folder_files = filesUnder(dir.path() + "/by_folder"), file_files = filesUnder(dir.path() + "/by_file");
  CHECK(folder_files.size() == 3 * 4);
  CHECK(folder_files == file_files);
}

TEST_CASE("run --scene-list runs the scenes it names, after the ones given directly and with folders mixed in",
          "[tools][cli][batch]") {
  TempDir dir;
  writeAt(dir, "extra.yaml", tinyScene("extra", 0.4));
  writeAt(dir, "lists/scenes/b.yaml", tinyScene("", 0.2));
  writeAt(dir, "lists/scenes/a.yaml", tinyScene("", 0.1));
  writeAt(dir, "lists/more/d.yaml", tinyScene("", 0.5));
  // relative to the list's own folder, in the list's order, a folder expanded in place
  writeAt(dir, "lists/batch.txt", "# b before a\nscenes/b.yaml\n\nscenes/a.yaml\nmore\n");
  const auto r = runCli({"run", "--scene-list", "lists/batch.txt", "extra.yaml", "-j", "2"}, dir.path());
  INFO(r.err);
  REQUIRE(r.exit_code == 0);
  const std::string& out = r.out;
  CHECK(out.find("\nextra ") < out.find("\nb "));
  CHECK(out.find("\nb ") < out.find("\na "));
  CHECK(out.find("\na ") < out.find("\nd "));
  CHECK_THAT(out, Contains("PASS: 4 of 4 scenes passed"));
  CHECK(sceneFolders(dir.path() + "/out") == std::vector<std::string>{"a", "b", "d", "extra"});
}

TEST_CASE("run refuses a folder without scene files and a scene list naming a missing file, writing nothing",
          "[tools][cli][batch]") {
  TempDir dir;
  writeAt(dir, "good.yaml", tinyScene("good", 0.1));
  writeAt(dir, "empty/notes.txt", "");
  requireRefusal(runCli({"run", "good.yaml", "empty"}, dir.path()),
                 "robosandbox: error: empty: no scene file (*.yaml, *.yml) in the folder or its subfolders");
  writeAt(dir, "list.txt", "good.yaml\n\n# a comment\nmissing.yaml\n");
  requireRefusal(runCli({"run", "--scene-list", "list.txt"}, dir.path()),
                 "robosandbox: error: list.txt:4: no scene file 'missing.yaml'");
  requireRefusal(runCli({"run", "--scene-list", "absent.txt"}, dir.path()),
                 "robosandbox: error: absent.txt: cannot read the scene list");
  requireRefusal(runCli({"run", "--scene-list", ""}, dir.path()), "--scene-list");
  CHECK_FALSE(fs::exists(dir.path() + "/out"));
}

TEST_CASE("run --shard over a folder or a list picks the scenes its files would, and --resume leaves every byte",
          "[tools][cli][batch]") {
  TempDir dir;
  std::vector<std::string> files = {"run", "--shard", "2/3", "--out", "by_file"};
  std::string list;
  for (int i = 0; i < 12; ++i) {
    const std::string name = "s" + std::to_string(i) + ".yaml";
    writeAt(dir, "set/" + name, tinyScene("", 0.05 * i));
    files.push_back("set/" + name);
    list += "set/" + name + "\n";
  }
  writeAt(dir, "list.txt", list);
  const auto by_file = runCli(files, dir.path());
  const auto by_folder = runCli({"run", "set", "--shard", "2/3", "--out", "by_folder"}, dir.path());
  const auto by_list = runCli({"run", "--scene-list", "list.txt", "--shard", "2/3", "--out", "by_list"}, dir.path());
  REQUIRE(by_file.exit_code == 0);
  REQUIRE(by_folder.exit_code == 0);
  REQUIRE(by_list.exit_code == 0);
  // pinned: shard 2 of 3 is the files whose name hashes there, s6.yaml alone of s0 ... s11
  CHECK(sceneFolders(dir.path() + "/by_file") == std::vector<std::string>{"s6"});
  CHECK(sceneFolders(dir.path() + "/by_folder") == sceneFolders(dir.path() + "/by_file"));
  CHECK(sceneFolders(dir.path() + "/by_list") == sceneFolders(dir.path() + "/by_file"));

  // the whole set, then resumed from a list: nothing runs again and every output keeps its bytes
  const auto all = runCli({"run", "set", "--out", "all", "-j", "2"}, dir.path());
  REQUIRE(all.exit_code == 0);
  const auto before = filesUnder(dir.path() + "/all");
  REQUIRE(before.size() == 12 * 4);
  const auto resumed = runCli({"run", "--scene-list", "list.txt", "--out", "all", "--resume"}, dir.path());
  INFO(resumed.err);
  REQUIRE(resumed.exit_code == 0);
  CHECK_THAT(resumed.out, Contains("PASS: 12 of 12 scenes passed, 0 failed, 0 could not run, 12 already complete"));
  CHECK(filesUnder(dir.path() + "/all") == before);
}
