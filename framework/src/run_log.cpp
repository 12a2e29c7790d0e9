#include "fracdem/run_log.hpp"

#include <unistd.h>

#include <cstdio>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <iterator>

namespace fracdem {

namespace {

std::string shell_quoted(const std::string& a) {
  if (!a.empty() && a.find_first_not_of("abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ0123456789-_./=:,+@%") ==
                        std::string::npos)
    return a;
  std::string q = "'";
  for (char c : a) {
    if (c == '\'') q.append("'\\''");
    else q += c;
  }
  q += '\'';
  return q;
}

}  // namespace

std::string utc_now() {
  const std::time_t t = std::time(nullptr);
  std::tm tm{};
  gmtime_r(&t, &tm);
  char b[32];
  std::strftime(b, sizeof b, "%Y-%m-%dT%H:%M:%SZ", &tm);
  return b;
}

std::string host_name() {
  char b[256] = {};
  if (::gethostname(b, sizeof b - 1) != 0) return "unknown";
  return b;
}

std::string process_command_line() {
  std::ifstream in("/proc/self/cmdline", std::ios::binary);
  const std::string raw((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  std::string out;
  std::size_t start = 0;
  for (std::size_t k = 0; k < raw.size(); ++k) {
    if (raw[k] != '\0') continue;
    std::string arg = raw.substr(start, k - start);
    // The program as its name, not the path it was started by: the log reads as a command to type.
    if (start == 0) arg = std::filesystem::path(arg).filename().string();
    if (!out.empty()) out += ' ';
    out += shell_quoted(arg);
    start = k + 1;
  }
  return out;
}

RunLog::RunLog() : command_line_(process_command_line()), started_(utc_now()) {
  pending_.append("$ ").append(command_line_).append("\n# started ").append(started_).append(" on ");
  pending_.append(host_name()).append("\n");
}

void RunLog::say(const std::string& line, bool on_terminal) {
  if (on_terminal) std::fprintf(stderr, "%s\n", line.c_str());
  write(line + "\n");
}

void RunLog::warn(const std::string& line) {
  warnings_.push_back(line);
  say(line, true);
}

void RunLog::open(const std::string& out_dir, bool continue_existing) {
  const std::string path = out_dir + "/run.log";
  std::error_code ec;
  const auto size = std::filesystem::file_size(path, ec);
  try {
    file_.open(path, continue_existing && !ec ? static_cast<long long>(size) : 0);
  } catch (const std::exception& e) {
    failed_ = true;
    warnings_.push_back(std::string("fracdem: warning: ") + e.what() + "; the run goes on without run.log");
    std::fprintf(stderr, "%s\n", warnings_.back().c_str());
    return;
  }
  std::string text;
  text.swap(pending_);
  write(text);
}

void RunLog::write(const std::string& text) {
  if (failed_) return;
  if (!file_.is_open()) {
    pending_ += text;
    return;
  }
  try {
    file_.append(text);
  } catch (const std::exception& e) {
    failed_ = true;
    file_.close();
    warnings_.push_back(std::string("fracdem: warning: ") + e.what() + "; the run goes on, run.log ends here");
    std::fprintf(stderr, "%s\n", warnings_.back().c_str());
  }
}

}  // namespace fracdem
