#pragma once
// Child processes for `fracdem ensemble`: each realisation is a `fracdem run`
// of its own, so a realisation that crashes (a signal, an abort in a plugin)
// takes only itself down, and its output folder and log are its own.
// posix_spawn, not fork: a vfork-style start copies no pages, which is what an
// MPI rank with registered memory needs, and costs the same for any parent size.

#include <sys/types.h>

#include <string>
#include <vector>

namespace fracdem::runner {

// Starts argv[0] with the arguments argv[1..], stdout and stderr both appended
// to `log_file` (created), stdin from /dev/null, in a process group of its
// own (signals are passed on by the parent). Returns the pid, or -1 with
// `err` saying why.
pid_t spawn_logged(const std::vector<std::string>& argv, const std::string& log_file, std::string& err);

// Set in each child's environment to the parent's process id; `fracdem run`
// then asks the kernel for SIGTERM when its parent dies (stop_with_parent).
inline constexpr const char* kStopWithParentVariable = "FRACDEM_STOP_WITH_PARENT";
// In the child: SIGTERM when the process named by kStopWithParentVariable
// ends; false when it has ended already.
bool stop_with_parent();

// How a child ended, from waitpid's status.
struct ChildExit {
  bool exited = false;  // by exit(): code is the status
  int code = 0;
  int signal = 0;  // killed by this signal (exited == false)
  // "exit 3", "killed by signal 11 (Segmentation fault)"
  std::string describe() const;
};
ChildExit decode_wait_status(int status);

// The absolute path of the running executable (/proc/self/exe), so children
// run the very binary of their parent.
std::string self_executable();

}  // namespace fracdem::runner
