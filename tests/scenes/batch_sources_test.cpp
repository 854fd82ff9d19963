// A batch's scenes as given: folders searched in path order, scene list files and shards.
#include <catch2/catch.hpp>

#include <algorithm>
#include <filesystem>
#include <string>
#include <vector>

#include "scene_test_util.h"
#include "scenes/batch_plan.h"
#include "scenes/batch_sources.h"

namespace fs = std::filesystem;
using Catch::Matchers::Contains;
using Catch::Matchers::StartsWith;
using scene_test::ScratchDir;

namespace {

// the paths forEachSceneFile gives for `folder`, relative to it
std::vector<std::string> sceneFiles(const fs::path& folder) {
  std::vector<std::string> out;
  scenes::forEachSceneFile(folder.string(), [&](const std::string& path) {
    out.push_back(fs::path(path).lexically_relative(folder).string());
  });
  return out;
}

std::vector<std::string> listed(const scenes::SceneList& list) {
  std::vector<std::string> out;
  for (std::size_t i = 0; i < list.size(); ++i) out.push_back(list.at(i).path);
  return out;
}

// the message of the SceneListError `f` throws, or a note that it threw none
template <typename F>
std::string listError(F f) {
  try {
    f();
    return "no error";
  } catch (const scenes::SceneListError& e) {
    return e.what();
  }
}

}  // namespace

TEST_CASE("a folder's scene files come sorted by path, name by name in byte order, subfolders in place",
          "[scenes][batch]") {
  const ScratchDir dir("sorted");
  for (const char* name : {"b.yaml", "a.yml", "B.yaml", "10.yaml", "9.yaml", "sub-x.yaml", "sub/z.yaml",
                           "sub/deeper/a.yaml", "notes.txt", "scene.yaml.bak", ".hidden.yaml", ".git/x.yaml",
                           "out/s/summary.json"}) {
    fs::create_directories((dir.path() / name).parent_path());
    dir.write(name, "");
  }
  fs::create_directory(dir.path() / "folder.yaml");  // a folder, whatever its name: searched, not run
  dir.write("folder.yaml/inside.yaml", "");
  fs::create_directory_symlink(dir.path() / "sub", dir.path() / "linked");  // not followed
  fs::create_symlink(dir.path() / "b.yaml", dir.path() / "c.yaml");        // a link to a file is a scene file
  // "sub" < "sub-x.yaml" name by name, although '/' > '-' in the whole path's bytes
  CHECK(sceneFiles(dir.path()) == std::vector<std::string>{"10.yaml", "9.yaml", "B.yaml", "a.yml", "b.yaml",
                                                           "c.yaml", "folder.yaml/inside.yaml", "sub/deeper/a.yaml",
                                                           "sub/z.yaml", "sub-x.yaml"});
}

TEST_CASE("a folder of more files than are sorted in memory at once gives them in the same order",
          "[scenes][batch]") {
  const ScratchDir dir("many");
  std::vector<std::string> names;
  for (int i = 0; i < 40000; ++i) {  // more than two runs of names sorted on disk and merged
    // a spread of names so that the runs, in the folder's own order, interleave
    names.push_back("s" + std::to_string((i * 7919) % 40000) + (i % 3 ? ".yaml" : ".yml"));
    std::ofstream(dir.path() / names.back());
  }
  std::sort(names.begin(), names.end());
  CHECK(sceneFiles(dir.path()) == names);
}

TEST_CASE("a folder without a scene file is an error naming the folder", "[scenes][batch]") {
  const ScratchDir dir("empty");
  fs::create_directories(dir.path() / "sub");
  dir.write("notes.txt", "");
  dir.write(".hidden.yaml", "");
  CHECK(listError([&] { sceneFiles(dir.path()); }) ==
        dir.path().string() + ": no scene file (*.yaml, *.yml) in the folder or its subfolders");
  scenes::SceneList list;
  CHECK_THAT(listError([&] { scenes::addSceneArgument(list, dir.path().string()); }),
             StartsWith(dir.path().string() + ": no scene file"));
  CHECK(list.size() == 0);
}

TEST_CASE("a scene argument is a folder's scene files or, else, the file itself, even one not there",
          "[scenes][batch]") {
  const ScratchDir dir("arguments");
  fs::create_directories(dir.path() / "set");
  dir.write("set/b.yaml", "");
  dir.write("set/a.yaml", "");
  scenes::SceneList list;
  scenes::addSceneArgument(list, (dir.path() / "missing.yaml").string());  // the batch says it is missing
  scenes::addSceneArgument(list, (dir.path() / "set").string());
  scenes::addSceneArgument(list, (dir.path() / "set/a.yaml").string());
  CHECK(listed(list) == std::vector<std::string>{(dir.path() / "missing.yaml").string(),
                                                 (dir.path() / "set/a.yaml").string(),
                                                 (dir.path() / "set/b.yaml").string(),
                                                 (dir.path() / "set/a.yaml").string()});
  CHECK(list.at(0).text.empty());
}

TEST_CASE("a scene list skips blank lines and comments and takes relative paths from its own folder",
          "[scenes][batch]") {
  const ScratchDir dir("list");
  fs::create_directories(dir.path() / "lists/scenes/more");
  const std::string elsewhere = dir.write("elsewhere.yaml", "");
  dir.write("lists/scenes/a.yaml", "");
  dir.write("lists/scenes/more/z.yaml", "");
  dir.write("lists/scenes/more/y.yml", "");
  dir.write("lists/spaced name.yaml", "");
  const std::string list_file = dir.write("lists/batch.txt",
                                          "# the scenes of a sweep\n"
                                          "\n"
                                          "scenes/a.yaml\n"
                                          "   \t\n"
                                          "  # an indented comment\n"
                                          "  spaced name.yaml \r\n" +
                                              elsewhere + "\n"
                                              "scenes/more\n"
                                              "scenes/a.yaml");  // no newline at the end; twice is allowed here
  scenes::SceneList list;
  scenes::addSceneListFile(list, list_file);
  const std::string base = (dir.path() / "lists").string();
  CHECK(listed(list) == std::vector<std::string>{base + "/scenes/a.yaml", base + "/spaced name.yaml", elsewhere,
                                                 base + "/scenes/more/y.yml", base + "/scenes/more/z.yaml",
                                                 base + "/scenes/a.yaml"});
}

TEST_CASE("a scene list naming a missing file, or a folder without scenes, is an error naming the list's line",
          "[scenes][batch]") {
  const ScratchDir dir("list_errors");
  dir.write("a.yaml", "");
  fs::create_directories(dir.path() / "empty");
  const std::string list_file = dir.write("list.txt", "a.yaml\n# b.yaml is next\nb.yaml\n");
  scenes::SceneList list;
  CHECK(listError([&] { scenes::addSceneListFile(list, list_file); }) ==
        list_file + ":3: no scene file 'b.yaml' (looked for " + (dir.path() / "b.yaml").string() + ")");
  const std::string folder_list = dir.write("folders.txt", "a.yaml\nempty\n");
  CHECK(listError([&] { scenes::addSceneListFile(list, folder_list); }) ==
        folder_list + ":2: " + (dir.path() / "empty").string() +
            ": no scene file (*.yaml, *.yml) in the folder or its subfolders");
}

TEST_CASE("a scene list that cannot be read, names nothing or holds an endless line is refused, naming it",
          "[scenes][batch]") {
  const ScratchDir dir("list_refused");
  scenes::SceneList list;
  const std::string missing = (dir.path() / "missing.txt").string();
  CHECK_THAT(listError([&] { scenes::addSceneListFile(list, missing); }),
             StartsWith(missing + ": cannot read the scene list: ") && Contains("No such file"));
  const std::string comments = dir.write("comments.txt", "# nothing yet\n\n");
  CHECK(listError([&] { scenes::addSceneListFile(list, comments); }) ==
        comments + ": the scene list names no scene file");
  const std::string endless = dir.write("endless.txt", "a.yaml\n" + std::string(5000, 'x') + "\n");
  dir.write("a.yaml", "");
  CHECK(listError([&] { scenes::addSceneListFile(list, endless); }) ==
        endless + ":2: the line is longer than 4096 bytes");
  CHECK_THAT(listError([&] { scenes::addSceneListFile(list, dir.path().string()); }),
             StartsWith(dir.path().string() + ": is a folder, not a scene list"));
  CHECK(listError([&] { scenes::addSceneListFile(list, "/dev/zero"); }) ==
        "/dev/zero:1: the line is longer than 4096 bytes");
}

TEST_CASE("shards choose by the hash of the file name alone, the same scenes as before", "[scenes][batch]") {
  // pinned: a change to the choice would split a running array job differently
  const std::vector<int> shard_of = {3, 1, 3, 1, 3, 3, 2, 3, 3, 3, 1, 1};  // s0.yaml ... s11.yaml in 3 shards
  for (std::size_t i = 0; i < shard_of.size(); ++i) {
    const std::string name = "s" + std::to_string(i) + ".yaml";
    INFO(name);
    for (int k = 1; k <= 3; ++k) {
      CHECK(scenes::inShard(name, k, 3) == (k == shard_of[i]));
      CHECK(scenes::inShard("some/folder/" + name, k, 3) == (k == shard_of[i]));
    }
  }
  CHECK(scenes::inShard("<built-in>", 2, 2));
  CHECK(scenes::inShard("anything.yaml", 1, 1));
}

TEST_CASE("a scene list keeps the shard's scenes as selectShard does, from folders as from files",
          "[scenes][batch]") {
  const ScratchDir dir("shard");
  std::vector<scenes::SceneSource> files;
  for (int i = 0; i < 30; ++i) files.push_back({dir.write("s" + std::to_string(i) + ".yaml", ""), ""});
  std::sort(files.begin(), files.end(),
            [](const scenes::SceneSource& a, const scenes::SceneSource& b) { return a.path < b.path; });
  std::size_t total = 0;
  for (int k = 1; k <= 4; ++k) {
    scenes::SceneList from_folder;
    from_folder.keepShard(k, 4);
    scenes::addSceneArgument(from_folder, dir.path().string());
    std::vector<std::string> expected;
    for (const scenes::SceneSource& s : scenes::selectShard(files, k, 4)) expected.push_back(s.path);
    CHECK(listed(from_folder) == expected);
    total += from_folder.size();
  }
  CHECK(total == files.size());
}
