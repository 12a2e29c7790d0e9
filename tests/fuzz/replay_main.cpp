// Replays inputs through a fuzz target without libFuzzer (docs/fuzzing.md):
//   replay_<target> PATH...
// feeds every regular file of each folder (not recursive; names starting with
// '.' skipped), or the file itself, to LLVMFuzzerTestOneInput, in sorted order,
// naming each file before it runs so a crash or sanitizer report points at it.
// Exit status 0 when every input ran (the target returning is all it checks),
// 1 on a usage error or an unreadable path, 2 when one input runs longer than
// FRACDEM_REPLAY_TIMEOUT seconds (default 20: a hang, as libFuzzer's -timeout).

#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <csignal>
#include <cstdlib>
#include <cstring>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size);

namespace fs = std::filesystem;

namespace {
char g_current[4096] = "";  // the input being run, for the timeout message

extern "C" void on_alarm(int) {
  const char* a = "replay: TIMEOUT: ";
  const char* b = " runs longer than FRACDEM_REPLAY_TIMEOUT (a hang)\n";
  ssize_t r = write(2, a, std::strlen(a));
  r = write(2, g_current, std::strlen(g_current));
  r = write(2, b, std::strlen(b));
  (void)r;
  _exit(2);
}
}  // namespace

int main(int argc, char** argv) {
  if (argc < 2) {
    std::fprintf(stderr, "usage: %s FOLDER_OR_FILE...\n", argv[0]);
    return 1;
  }
  std::vector<fs::path> files;
  int bad = 0;
  for (int a = 1; a < argc; ++a) {
    const fs::path p = argv[a];
    std::error_code ec;
    if (fs::is_directory(p, ec)) {
      std::vector<fs::path> here;
      for (fs::directory_iterator it(p, ec), end; !ec && it != end; it.increment(ec)) {
        const std::string name = it->path().filename().string();
        if (!name.empty() && name[0] != '.' && it->is_regular_file()) here.push_back(it->path());
      }
      if (ec) {
        std::fprintf(stderr, "replay: cannot list %s: %s\n", p.c_str(), ec.message().c_str());
        ++bad;
      }
      std::sort(here.begin(), here.end());
      files.insert(files.end(), here.begin(), here.end());
    } else if (fs::is_regular_file(p, ec)) {
      files.push_back(p);
    } else {
      std::fprintf(stderr, "replay: no such file or folder: %s\n", p.c_str());
      ++bad;
    }
  }
  unsigned timeout = 20;
  if (const char* t = std::getenv("FRACDEM_REPLAY_TIMEOUT")) timeout = static_cast<unsigned>(std::strtoul(t, nullptr, 10));
  std::signal(SIGALRM, on_alarm);
  const auto start = std::chrono::steady_clock::now();
  std::size_t ran = 0;
  for (auto& f : files) {
    std::ifstream in(f, std::ios::binary);
    if (!in) {
      std::fprintf(stderr, "replay: cannot read %s\n", f.c_str());
      ++bad;
      continue;
    }
    const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    std::fprintf(stderr, "replay: %s (%zu bytes)\n", f.c_str(), bytes.size());
    std::fflush(stderr);
    std::strncpy(g_current, f.c_str(), sizeof g_current - 1);
    const auto t0 = std::chrono::steady_clock::now();
    alarm(timeout);
    LLVMFuzzerTestOneInput(reinterpret_cast<const std::uint8_t*>(bytes.data()), bytes.size());
    alarm(0);
    const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    if (s > 1.0) std::fprintf(stderr, "replay:   slow: %.2f s\n", s);
    ++ran;
  }
  const double total = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  std::printf("replay: %zu inputs ran in %.2f s, %d unreadable\n", ran, total, bad);
  return bad == 0 ? 0 : 1;
}
