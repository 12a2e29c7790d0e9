#include "fracdem/output_file.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <mutex>
#include <vector>

namespace fracdem {

namespace {

// FRACDEM_FAULT_WRITE, read once: the write to fail (0: none), whether every
// later one fails too, whether to print the count at exit.
struct FaultPlan {
  long long target = 0;
  bool persistent = false, count = false;
};

std::atomic<long long> g_writes{0};
std::atomic<bool> g_space_freed{false};

void print_write_count() { std::fprintf(stderr, "fracdem: FRACDEM_FAULT_WRITE: %lld writes\n", g_writes.load()); }

const FaultPlan& fault_plan() {
  static const FaultPlan plan = [] {
    FaultPlan p;
    const char* v = std::getenv("FRACDEM_FAULT_WRITE");
    if (!v || !*v) return p;
    if (std::strcmp(v, "count") == 0) {
      p.count = true;
      std::atexit(print_write_count);
      return p;
    }
    char* end = nullptr;
    p.target = std::strtoll(v, &end, 10);
    p.persistent = end && *end == '+';
    if (p.target < 1 || !end || (*end != '\0' && std::strcmp(end, "+") != 0)) {
      std::fprintf(stderr, "fracdem: FRACDEM_FAULT_WRITE=%s: expected N, N+ or count (N >= 1); ignored\n", v);
      p = FaultPlan{};
    }
    return p;
  }();
  return plan;
}

struct Reserve {
  int fd;
  long long keep;  // the bytes of real content before the reserve
};
std::mutex g_reserve_mutex;
std::vector<Reserve> g_reserves;

[[noreturn]] void fail(const std::string& what, const std::string& path, int err) {
  throw OutputError("cannot " + what + " " + path + ": " + std::strerror(err));
}

// Writes all of data to fd (EINTR retried); 0 or the errno of the failure.
// An injected fault writes the first half and then reports ENOSPC, as a disk
// that fills up in the middle of a write.
int write_all(int fd, std::string_view data) {
  const bool fault = injected_write_fault();
  const std::size_t limit = fault ? data.size() / 2 : data.size();
  std::size_t done = 0;
  while (done < limit) {
    const ssize_t w = ::write(fd, data.data() + done, limit - done);
    if (w < 0) {
      if (errno == EINTR) continue;
      return errno;
    }
    done += static_cast<std::size_t>(w);
  }
  return fault ? ENOSPC : 0;
}

void sync_folder_of(const std::string& path) {
  const auto slash = path.find_last_of('/');
  const std::string dir = slash == std::string::npos ? "." : path.substr(0, slash + 1);
  const int dfd = ::open(dir.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (dfd >= 0) ::fsync(dfd), ::close(dfd);
}

}  // namespace

bool injected_write_fault() {
  const FaultPlan& p = fault_plan();
  const long long n = ++g_writes;
  if (p.target == 0) return false;
  if (p.persistent) return n >= p.target && !g_space_freed.load();
  return n == p.target;
}

void write_file_atomic(const std::string& path, const std::string& content, bool durable) {
  const std::string tmp = path + ".tmp";
  const int fd = ::open(tmp.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (fd < 0) fail("write", path, errno);
  int err = write_all(fd, content);
  if (err == 0 && durable && ::fsync(fd) != 0) err = errno;
  if (::close(fd) != 0 && err == 0) err = errno;
  if (err != 0) {
    ::unlink(tmp.c_str());  // the old file stays as it was
    fail("write", path, err);
  }
  if (std::rename(tmp.c_str(), path.c_str()) != 0) {
    err = errno;
    ::unlink(tmp.c_str());
    fail("replace", path, err);
  }
  // The rename itself is durable only once the folder is synced too.
  if (durable) sync_folder_of(path);
}

void AppendFile::check_resumable(const std::string& path, long long keep) {
  if (keep <= 0) return;
  struct stat st {};
  const long long have = ::stat(path.c_str(), &st) == 0 ? static_cast<long long>(st.st_size) : -1;
  if (have < keep)
    throw OutputError("cannot continue " + path + ": the checkpoint was written when it had " + std::to_string(keep) +
                      " bytes, it has " + (have < 0 ? std::string("none (missing)") : std::to_string(have)) +
                      "; restart into the output folder of the run that wrote the checkpoint (or a copy of it)");
}

void AppendFile::open(const std::string& path, long long keep) {
  close();
  check_resumable(path, keep);
  path_ = path;
  fd_ = ::open(path.c_str(), O_WRONLY | O_CREAT | O_CLOEXEC | (keep > 0 ? 0 : O_TRUNC), 0644);
  if (fd_ < 0) fail("write", path, errno);
  size_ = keep > 0 ? keep : 0;
  if ((keep > 0 && ::ftruncate(fd_, keep) != 0) || ::lseek(fd_, size_, SEEK_SET) < 0) {
    const int err = errno;
    close();
    fail("cut back to its checkpoint", path, err);
  }
}

void AppendFile::append(std::string_view rows) {
  if (fd_ < 0) throw OutputError("cannot write " + path_ + ": the file is not open");
  const int err = write_all(fd_, rows);
  if (err != 0) {
    // Whole rows or none: cutting back needs no space, so it works on a full disk.
    if (::ftruncate(fd_, size_) == 0) ::lseek(fd_, size_, SEEK_SET);
    fail("write", path_, err);
  }
  size_ += static_cast<long long>(rows.size());
}

void AppendFile::insert_before_tail(std::string_view tail, std::string_view rows) {
  if (fd_ < 0) throw OutputError("cannot write " + path_ + ": the file is not open");
  const long long at = size_ - static_cast<long long>(tail.size());
  if (at < 0) throw OutputError("cannot write " + path_ + ": it is shorter than its closing lines");
  std::string data;
  data.reserve(rows.size() + tail.size());
  data.append(rows).append(tail);
  int err = ::lseek(fd_, at, SEEK_SET) < 0 ? errno : write_all(fd_, data);
  if (err != 0) {
    // The old length and tail again: the bytes were the file's before, so no new space is needed.
    if (::ftruncate(fd_, at) == 0 && ::lseek(fd_, at, SEEK_SET) >= 0) {
      std::size_t done = 0;
      while (done < tail.size()) {
        const ssize_t w = ::write(fd_, tail.data() + done, tail.size() - done);
        if (w < 0 && errno == EINTR) continue;
        if (w <= 0) break;
        done += static_cast<std::size_t>(w);
      }
    }
    ::lseek(fd_, size_, SEEK_SET);
    fail("write", path_, err);
  }
  size_ = at + static_cast<long long>(data.size());
}

void AppendFile::sync() const {
  if (fd_ >= 0) ::fsync(fd_);
}

void AppendFile::close() noexcept {
  if (fd_ >= 0) ::close(fd_), fd_ = -1;
}

void hold_space_reserve(int fd, long long bytes) {
  struct stat st {};
  if (::fstat(fd, &st) != 0) return;
  const long long keep = static_cast<long long>(st.st_size);
  // Best effort: a file system without fallocate just holds no reserve.
  if (::posix_fallocate(fd, 0, static_cast<off_t>(keep + bytes)) != 0) return;
  const std::lock_guard<std::mutex> lock(g_reserve_mutex);
  g_reserves.push_back({fd, keep});
}

void release_space_reserve() noexcept {
  const std::lock_guard<std::mutex> lock(g_reserve_mutex);
  for (const Reserve& r : g_reserves) [[maybe_unused]] const int rc = ::ftruncate(r.fd, r.keep);
  g_reserves.clear();
  g_space_freed = true;
}

void forget_space_reserve(int fd) noexcept {
  const std::lock_guard<std::mutex> lock(g_reserve_mutex);
  for (std::size_t k = 0; k < g_reserves.size(); ++k)
    if (g_reserves[k].fd == fd) {
      [[maybe_unused]] const int rc = ::ftruncate(fd, g_reserves[k].keep);
      g_reserves.erase(g_reserves.begin() + static_cast<std::ptrdiff_t>(k));
      return;
    }
}

}  // namespace fracdem
