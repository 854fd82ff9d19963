#include "cli_runner.h"

#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>

extern char** environ;

namespace tools_test {

std::string readFile(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error("cannot read " + path);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

TempDir::TempDir() {
  std::string pattern = (std::filesystem::temp_directory_path() / "robosandbox_test_XXXXXX").string();
  if (!mkdtemp(pattern.data())) throw std::runtime_error("mkdtemp failed");
  path_ = pattern;
}

TempDir::~TempDir() {
  std::error_code ec;
  std::filesystem::remove_all(path_, ec);
}

std::string TempDir::write(const std::string& name, const std::string& text) const {
  const std::string p = path_ + "/" + name;
  std::ofstream(p, std::ios::binary) << text;
  return p;
}

namespace {

// The argument vector: the executable `exe`, then `args`; pointers into `storage`.
std::vector<char*> argvOf(const std::string& exe, const std::vector<std::string>& args,
                          std::vector<std::string>& storage) {
  storage = {exe};
  storage.insert(storage.end(), args.begin(), args.end());
  std::vector<char*> argv;
  for (std::string& a : storage) argv.push_back(a.data());
  argv.push_back(nullptr);
  return argv;
}

// Waits for the child `pid` and collects its exit code and the captured output.
CliResult collect(pid_t pid, const std::string& out_path, const std::string& err_path) {
  int status = 0;
  while (waitpid(pid, &status, 0) < 0) {
  }
  CliResult r;
  r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  r.out = readFile(out_path);
  r.err = readFile(err_path);
  return r;
}

}  // namespace

CliResult runCli(const std::vector<std::string>& args, const std::string& cwd) {
  return runProgram(ROBOSANDBOX_CLI, args, cwd);
}

CliResult runProgram(const std::string& exe, const std::vector<std::string>& args, const std::string& cwd) {
  TempDir capture;
  const std::string out_path = capture.path() + "/stdout", err_path = capture.path() + "/stderr";
  // stdin from /dev/null, stdout and stderr to files, and the working directory set in the child
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, 0, "/dev/null", O_RDONLY, 0);
  posix_spawn_file_actions_addopen(&actions, 1, out_path.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  posix_spawn_file_actions_addopen(&actions, 2, err_path.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  if (!cwd.empty()) posix_spawn_file_actions_addchdir_np(&actions, cwd.c_str());
  std::vector<std::string> storage;
  std::vector<char*> argv = argvOf(exe, args, storage);
  pid_t pid = 0;
  const int rc = posix_spawn(&pid, exe.c_str(), &actions, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  if (rc != 0) throw std::runtime_error("cannot start " + exe);
  return collect(pid, out_path, err_path);
}

CliResult runCliWithFileLimit(const std::vector<std::string>& args, std::size_t max_file_bytes) {
  TempDir capture;
  const std::string out_path = capture.path() + "/stdout", err_path = capture.path() + "/stderr";
  std::vector<std::string> storage;
  std::vector<char*> argv = argvOf(ROBOSANDBOX_CLI, args, storage);
  // the limit applies to every write of the child, the captures' included: they hold a few lines
  const int in = open("/dev/null", O_RDONLY), out = open(out_path.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644),
            err = open(err_path.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  if (in < 0 || out < 0 || err < 0) throw std::runtime_error("cannot open the captures");
  const pid_t pid = fork();
  if (pid == 0) {  // only async-signal-safe calls until exec
    dup2(in, 0);
    dup2(out, 1);
    dup2(err, 2);
    signal(SIGXFSZ, SIG_IGN);
    const rlimit limit{static_cast<rlim_t>(max_file_bytes), static_cast<rlim_t>(max_file_bytes)};
    setrlimit(RLIMIT_FSIZE, &limit);
    execve(ROBOSANDBOX_CLI, argv.data(), environ);
    _exit(127);
  }
  close(in);
  close(out);
  close(err);
  if (pid < 0) throw std::runtime_error("cannot start " ROBOSANDBOX_CLI);
  return collect(pid, out_path, err_path);
}

}  // namespace tools_test
