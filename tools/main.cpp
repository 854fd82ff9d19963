// robosandbox: the command-line front end. Parses arguments, runs one subcommand, maps errors to exit codes:
// 0 success, 1 a failed comparison, 2 bad input (arguments, robot files, configurations) or an I/O error.
#include <poll.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <csignal>
#include <cstdio>
#include <cstring>
#include <iostream>
#include <new>
#include <string>

#include "robot/model/model.h"
#include "image/image.h"
#include "io/atomic_file.h"
#include "io/located_error.h"
#include "render/render_error.h"
#include "sim/world.h"
#include "tools/cli_values.h"
#include "tools/commands.h"

namespace {

// true when the standard output is a pipe or FIFO whose reader has gone: the stream may have failed at any earlier
// write (errno long since overwritten), but poll() still reports the closed pipe as an error
bool readerGone() {
  struct stat st {};
  if (::fstat(STDOUT_FILENO, &st) != 0 || !S_ISFIFO(st.st_mode)) return false;
  pollfd p{STDOUT_FILENO, POLLOUT, 0};
  return ::poll(&p, 1, 0) == 1 && (p.revents & POLLERR) != 0;
}

// the subcommand given, for messages
std::string commandName(const CLI::App& app) {
  for (const CLI::App* sub : app.get_subcommands()) return sub->get_name();
  return "robosandbox";
}

// `code`, unless what was printed could not all be written: a reader that went away (`| head`) ends the run
// quietly with 141, as SIGPIPE would have; anything else (a full disk) is an error, 2
int checkedStdout(int code) {
  errno = 0;
  std::cout.flush();
  if (!std::cout || std::fflush(stdout) != 0 || std::ferror(stdout)) {
    if (errno == EPIPE || readerGone()) return 141;
    std::cerr << "robosandbox: error: cannot write the standard output" << (errno ? ": " : "")
              << (errno ? std::strerror(errno) : "") << "\n";
    return 2;
  }
  return code;
}

}  // namespace

int main(int argc, char** argv) {
  // a reader that goes away (a FIFO, a pipe) makes writes fail with EPIPE, reported, instead of killing the process
  std::signal(SIGPIPE, SIG_IGN);
  CLI::App app{"robosandbox: describe, simulate and check robots headlessly", "robosandbox"};
  app.require_subcommand(1);
  app.set_version_flag("--version", "robosandbox 0.1.0");
  std::vector<std::pair<std::string, tools::CommandAction>> actions = {
      {"urdf", tools::addUrdfCommand(app)}, {"check", tools::addCheckCommand(app)},
      {"fk", tools::addFkCommand(app)},     {"ik", tools::addIkCommand(app)},
      {"sim", tools::addSimCommand(app)},   {"collide", tools::addCollideCommand(app)},
      {"plan", tools::addPlanCommand(app)},
      {"task", tools::addTaskCommand(app)},
      {"run", tools::addRunCommand(app)},
      {"render", tools::addRenderCommand(app)},
      {"so3", tools::addSo3Command(app)},
      {"jacobian", tools::addJacobianCommand(app)},
      {"velocity", tools::addVelocityCommand(app)},
      {"dynamics", tools::addDynamicsCommand(app)},
      {"workspace", tools::addWorkspaceCommand(app)},
      {"replay", tools::addReplayCommand(app)},
      {"gltf", tools::addGltfCommand(app)},
      {"view", tools::addViewCommand(app)},
  };
  // a first word that names no command (CLI11 would only say that one is required)
  if (argc > 1 && argv[1][0] != '-') {
    bool known = false;
    std::string names;
    for (const auto& [name, action] : actions) {
      known = known || name == argv[1];
      names += (names.empty() ? "" : ", ") + name;
    }
    if (!known) {
      std::cerr << "robosandbox: error: unknown command '" << argv[1] << "' (commands: " << names << ")\n";
      return 2;
    }
  }
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return checkedStdout(app.exit(e));
  } catch (const CLI::CallForAllHelp& e) {
    return checkedStdout(app.exit(e));
  } catch (const CLI::CallForVersion& e) {
    return checkedStdout(app.exit(e));
  } catch (const CLI::ParseError& e) {
    std::cerr << "robosandbox: error: " << e.what() << " (see robosandbox --help)\n";
    return 2;
  }
  try {
    for (auto& [name, action] : actions)
      if (app.got_subcommand(name)) return checkedStdout(action());
  } catch (const tools::UsageError& e) {
    std::cerr << "robosandbox: error: " << e.what() << "\n";
    return 2;
  } catch (const io::LocatedError& e) {
    // a robot file, scene, pose log or mesh at fault (robot::ModelError, scenes::SceneError, ...)
    std::cerr << "robosandbox: error: " << e.what() << "\n";
    return 2;
  } catch (const image::ImageError& e) {
    std::cerr << "robosandbox: error: " << e.what() << "\n";
    return 2;
  } catch (const sim::SimError& e) {
    std::cerr << "robosandbox: error: " << e.what() << "\n";
    return 2;
  } catch (const io::OutputError& e) {
    std::cerr << "robosandbox: error: " << e.what() << "\n";
    return 2;
  } catch (const render::RenderError& e) {
    std::cerr << "robosandbox: error: " << e.what() << "\n";
    return 2;
  } catch (const std::domain_error& e) {
    // the math's refusal of a value it was given (a zero quaternion): bad input
    std::cerr << "robosandbox: error: " << e.what() << "\n";
    return 2;
  } catch (const std::bad_alloc&) {
    // out of memory is a limit of the machine met by this input: bad input, named, as the issue of any other
    std::cerr << "robosandbox: error: out of memory while running '" << commandName(app) << "' (a smaller input, "
              << "fewer bodies or a shorter log needs less)\n";
    return 2;
  } catch (const std::exception& e) {
    // anything else (out of memory, a library's own error) is a failure of the run: 1, as the documented codes
    std::cerr << "robosandbox: error: " << e.what() << "\n";
    return 1;
  }
  return 2;
}
