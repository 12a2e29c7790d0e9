#include "child_process.hpp"

#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <sys/prctl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <filesystem>

extern char** environ;

namespace fracdem::runner {

pid_t spawn_logged(const std::vector<std::string>& argv, const std::string& log_file, std::string& err) {
  std::vector<char*> args;
  for (const auto& a : argv) args.push_back(const_cast<char*>(a.c_str()));
  args.push_back(nullptr);
  posix_spawn_file_actions_t fa;
  posix_spawn_file_actions_init(&fa);
  posix_spawn_file_actions_addopen(&fa, 0, "/dev/null", O_RDONLY, 0);
  posix_spawn_file_actions_addopen(&fa, 1, log_file.c_str(), O_WRONLY | O_CREAT | O_APPEND, 0644);
  posix_spawn_file_actions_adddup2(&fa, 1, 2);
  // A process group of its own: the terminal's Ctrl-C reaches the ensemble
  // alone, which passes it on exactly once (a second signal kills a run
  // before its checkpoint is written).
  posix_spawnattr_t attr;
  posix_spawnattr_init(&attr);
  posix_spawnattr_setflags(&attr, POSIX_SPAWN_SETPGROUP);
  posix_spawnattr_setpgroup(&attr, 0);
  // The child's environment: ours, and the driver's process id, so that a
  // fracdem run child stops (SIGTERM: with a checkpoint) when the driver dies,
  // even by SIGKILL, instead of running on as an orphan (main.cpp).
  std::vector<std::string> env_text = {std::string(kStopWithParentVariable) + "=" + std::to_string(::getpid())};
  for (char** e = environ; *e; ++e)
    if (std::strncmp(*e, kStopWithParentVariable, std::strlen(kStopWithParentVariable)) != 0) env_text.emplace_back(*e);
  std::vector<char*> env;
  for (auto& e : env_text) env.push_back(e.data());
  env.push_back(nullptr);
  pid_t pid = -1;
  const int rc = posix_spawn(&pid, args[0], &fa, &attr, args.data(), env.data());
  posix_spawnattr_destroy(&attr);
  posix_spawn_file_actions_destroy(&fa);
  if (rc != 0) {
    err = "cannot start " + argv[0] + ": " + std::strerror(rc);
    return -1;
  }
  return pid;
}

bool stop_with_parent() {
  const char* v = std::getenv(kStopWithParentVariable);
  if (!v || !*v) return true;
  const long parent = std::strtol(v, nullptr, 10);
  ::prctl(PR_SET_PDEATHSIG, SIGTERM);
  // The parent may have died before prctl: then nobody would send the signal.
  return ::getppid() == static_cast<pid_t>(parent);
}

std::string ChildExit::describe() const {
  if (exited) return "exit " + std::to_string(code);
  const char* name = strsignal(signal);
  return "killed by signal " + std::to_string(signal) + (name ? std::string(" (") + name + ")" : "");
}

ChildExit decode_wait_status(int status) {
  ChildExit e;
  if (WIFEXITED(status)) {
    e.exited = true;
    e.code = WEXITSTATUS(status);
  } else if (WIFSIGNALED(status)) {
    e.signal = WTERMSIG(status);
  }
  return e;
}

std::string self_executable() {
  std::error_code ec;
  const auto p = std::filesystem::read_symlink("/proc/self/exe", ec);
  return ec ? std::string() : p.string();
}

}  // namespace fracdem::runner
