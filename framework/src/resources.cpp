#include "resources.hpp"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <limits>
#include <sstream>
#include <stdexcept>

namespace fracdem {

namespace {

// Per particle: 12 state columns and the group (100 B), rotations (48 B), the
// Gear values and their copy for rejected steps (up to 200 B), the broad
// phase and the step-start copy (64 B), the generated model while it is moved
// into the world (100 B). Per bond: the table with its rotation columns and
// gather lists (140 B), the generated bond (32 B), thresholds (16 B). Per
// contact candidate (three per particle): 80 B. Per polygon vertex: its body
// coordinates and the contact law's world-frame copy and clipping buffers
// (80 B). Measured maximum resident size against this estimate (one million
// particles of lattice_tension and beam_lattice_tension, 200 000 polygons of
// polygons_settling): 848 / 944 MiB, 804 / 896 MiB, 263 / 275 MiB.
constexpr double kParticle = 420, kRotations = 140, kBond = 190, kContacts = 3 * 80, kVertex = 80;

// "8G", "512M", "64k" or a number of bytes; -1 for anything else.
double parse_size(const std::string& text) {
  char* end = nullptr;
  double v = std::strtod(text.c_str(), &end);
  if (end == text.c_str() || !(v >= 0) || !std::isfinite(v)) return -1;
  switch (*end) {
    case 'k': case 'K': v *= 1024, ++end; break;
    case 'm': case 'M': v *= 1024.0 * 1024, ++end; break;
    case 'g': case 'G': v *= 1024.0 * 1024 * 1024, ++end; break;
    default: break;
  }
  if (*end == 'i' || *end == 'B') ++end;  // "8GiB", "8GB"
  if (*end == 'B') ++end;
  return *end == '\0' ? v : -1;
}

double read_number(const char* path) {
  std::ifstream in(path);
  std::string s;
  if (!(in >> s) || s == "max") return -1;
  return std::strtod(s.c_str(), nullptr);
}

std::string human(double bytes) {
  char b[48];
  if (bytes >= 1024.0 * 1024 * 1024) std::snprintf(b, sizeof b, "%.3g GiB", bytes / (1024.0 * 1024 * 1024));
  else std::snprintf(b, sizeof b, "%.3g MiB", bytes / (1024.0 * 1024));
  return b;
}

}  // namespace

double estimated_bytes(const Generator::Size& s, const ModelFootprint& f) {
  return s.particles * (kParticle + (f.rotations ? kRotations : 0) + (f.contacts ? kContacts : 0)) + s.bonds * kBond +
         s.vertices * kVertex;
}

double available_bytes(std::string& source) {
  double best = -1;
  auto take = [&](double v, const char* what) {
    if (v >= 0 && (best < 0 || v < best)) best = v, source = what;
  };
  if (const char* env = std::getenv("FRACDEM_MEMORY_LIMIT"); env && *env) {
    const double limit = parse_size(env);
    // A limit the user set and we cannot read must not be ignored in silence.
    if (limit < 0)
      throw std::runtime_error(std::string("FRACDEM_MEMORY_LIMIT=") + env +
                               ": expected a size such as 8G, 512M, 64k or a number of bytes");
    take(limit, "FRACDEM_MEMORY_LIMIT");
  }
  const double max = read_number("/sys/fs/cgroup/memory.max"), used = read_number("/sys/fs/cgroup/memory.current");
  if (max >= 0) take(max - std::max(0.0, used), "the cgroup's memory.max");
  std::ifstream mi("/proc/meminfo");
  for (std::string line; std::getline(mi, line);)
    if (line.rfind("MemAvailable:", 0) == 0) take(std::strtod(line.c_str() + 13, nullptr) * 1024, "MemAvailable");
  return best;
}

std::string check_model_size(const Generator::Size& s, const ModelFootprint& f) {
  std::ostringstream os;
  // Particle and bond indices are 32-bit (bond ends, gather lists of 2 × bonds).
  const double index_limit = static_cast<double>(std::numeric_limits<std::uint32_t>::max());
  // Written so that a non-finite estimate (a length of 1e300 over a size of
  // 1e-300) is refused too.
  if (!(s.particles < index_limit) || !(2 * s.bonds < index_limit) || !(s.vertices < index_limit)) {
    os << "the scene asks for about " << s.particles << " particles and " << s.bonds
       << " bonds; fracdem indexes particles and bond ends with 32 bits (at most " << index_limit
       << "): make the model smaller";
    return os.str();
  }
  std::string source;
  const double need = estimated_bytes(s, f), have = available_bytes(source);
  if (have < 0 || need <= have) return "";
  os << "the scene asks for about " << std::llround(s.particles) << " particles and " << std::llround(s.bonds)
     << " bonds, an estimated " << human(need) << " of memory; " << source << " leaves " << human(have)
     << ": make the model smaller (fewer sites or cells) or run it on a larger machine";
  return os.str();
}

}  // namespace fracdem
