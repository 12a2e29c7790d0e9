#pragma once
// One process at a time per output folder (docs/reliability.md): an exclusive
// advisory lock (flock) on DIR/.fracdem.lock, held for the whole run or
// ensemble. The file names its holder (process id, what it runs, since when),
// so a second process is refused at once with a message that says who has
// the folder; the kernel frees the lock when the process ends, however it ends.

#include <string>

namespace fracdem {

class FolderLock {
 public:
  FolderLock() = default;
  // Locks `dir` (made if missing) for `what` ("run", "ensemble"), holding back
  // `reserve` bytes of disk space in the lock file (output_file.hpp); throws an
  // OutputError naming the folder and the holder when another process has it.
  static FolderLock acquire(const std::string& dir, const std::string& what, long long reserve = 0);
  FolderLock(FolderLock&& o) noexcept : fd_(o.fd_) { o.fd_ = -1; }
  FolderLock& operator=(FolderLock&& o) noexcept;
  FolderLock(const FolderLock&) = delete;
  FolderLock& operator=(const FolderLock&) = delete;
  ~FolderLock() { release(); }
  void release() noexcept;
  bool held() const { return fd_ >= 0; }

  static constexpr const char* kFileName = ".fracdem.lock";

 private:
  explicit FolderLock(int fd) : fd_(fd) {}
  int fd_ = -1;
};

}  // namespace fracdem
