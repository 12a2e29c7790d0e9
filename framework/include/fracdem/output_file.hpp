#pragma once
// The file layer of everything a run writes (docs/reliability.md): whole files
// replaced atomically, and row files appended to in whole rows. A write that
// fails (a full disk, a file that cannot be replaced) throws one OutputError
// naming the file and the system's reason, and leaves nothing half-written:
// no temporary file, no half row.
//
// Fault injection, for the tests of these guarantees: FRACDEM_FAULT_WRITE=N
// makes the N-th write of the process (counting from 1 over every
// write_file_atomic, AppendFile::append and insert_before_tail) fail half-way with ENOSPC;
// "N+" makes that write and every later one fail, as a disk that stays full,
// until release_space_reserve() frees the reserve; "count" prints the number
// of writes on stderr at exit.

#include <stdexcept>
#include <string>
#include <string_view>

namespace fracdem {

class OutputError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Replaces `path` with `content`: path.tmp written, synced (when `durable`),
// renamed over path, the folder synced. Readers see the old or the new file.
void write_file_atomic(const std::string& path, const std::string& content, bool durable = true);

// A file appended to in whole rows: append() writes all of its rows or, when
// the write fails, cuts the file back to its length before and throws.
class AppendFile {
 public:
  AppendFile() = default;
  AppendFile(const AppendFile&) = delete;
  AppendFile& operator=(const AppendFile&) = delete;
  ~AppendFile() { close(); }

  // Throws unless `path` has at least `keep` bytes: a file shorter than its
  // checkpoint recorded is not the one the checkpoint was written beside.
  static void check_resumable(const std::string& path, long long keep);
  // keep = 0: a new, empty file; keep > 0: continue after its first keep bytes.
  void open(const std::string& path, long long keep);
  void append(std::string_view rows);
  // Replaces the file's last tail.size() bytes (which must be `tail`, e.g. the
  // closing tags of an XML index) by `rows` followed by `tail`, so the file
  // stays a whole document after every call. On failure the old tail is
  // written back (into space the file already had) and this throws.
  void insert_before_tail(std::string_view tail, std::string_view rows);
  void sync() const;  // on disk before a checkpoint names this length
  void close() noexcept;
  bool is_open() const { return fd_ >= 0; }
  long long size() const { return size_; }
  const std::string& path() const { return path_; }

 private:
  std::string path_;
  int fd_ = -1;
  long long size_ = 0;
};

// Space held back for the record of a failure: a run keeps `bytes` allocated
// past the end of fd (its folder's lock file); release_space_reserve() frees
// every reserve when a write has failed, so that run.json can still say why
// the run stopped on a full disk. forget_space_reserve(fd) before fd closes.
void hold_space_reserve(int fd, long long bytes);
void release_space_reserve() noexcept;
void forget_space_reserve(int fd) noexcept;

// Counts one write of the file layer; true when fault injection fails it.
bool injected_write_fault();

}  // namespace fracdem
