#include "fracdem/folder_lock.hpp"

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "fracdem/output_file.hpp"
#include "fracdem/run_log.hpp"  // utc_now()

namespace fracdem {

namespace {

// "process 1234 (fracdem run, since 2026-12-17T20:41:07Z)" from the holder's lock file.
std::string holder_of(const std::string& file) {
  std::ifstream in(file);
  std::string pid, what, since;
  std::getline(in, pid);
  std::getline(in, what);
  std::getline(in, since);
  if (pid.empty()) return "another process (it has not written its id yet)";
  return "process " + pid + " (fracdem " + what + ", since " + since + ")";
}

}  // namespace

FolderLock FolderLock::acquire(const std::string& dir, const std::string& what, long long reserve) {
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  const std::string file = dir + "/" + kFileName;
  // Not O_TRUNC: the file of a holder names it until we have the lock.
  const int fd = ::open(file.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
  if (fd < 0)
    throw OutputError("cannot use the output folder " + dir + ": cannot open " + file + ": " + std::strerror(errno));
  if (::flock(fd, LOCK_EX | LOCK_NB) != 0) {
    const int err = errno;
    ::close(fd);
    if (err == EWOULDBLOCK)
      throw OutputError("the output folder " + dir + " is in use by " + holder_of(file) +
                        "; wait for it to end or give another --out");
    throw OutputError("cannot lock the output folder " + dir + ": " + std::strerror(err));
  }
  std::ostringstream s;
  s << ::getpid() << "\n" << what << "\n" << utc_now() << "\n";
  const std::string text = s.str();
  if (::ftruncate(fd, 0) != 0 || ::pwrite(fd, text.data(), text.size(), 0) != static_cast<ssize_t>(text.size())) {
    const int err = errno;
    ::close(fd);
    throw OutputError("cannot write " + file + ": " + std::strerror(err));
  }
  if (reserve > 0) hold_space_reserve(fd, reserve);
  return FolderLock(fd);
}

FolderLock& FolderLock::operator=(FolderLock&& o) noexcept {
  if (this != &o) {
    release();
    fd_ = o.fd_;
    o.fd_ = -1;
  }
  return *this;
}

void FolderLock::release() noexcept {
  if (fd_ < 0) return;
  forget_space_reserve(fd_);
  [[maybe_unused]] const int rc = ::ftruncate(fd_, 0);  // no holder named any more
  ::close(fd_);  // closing drops the flock
  fd_ = -1;
}

}  // namespace fracdem
