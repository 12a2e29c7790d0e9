#include "checkpoint_file.hpp"

#include <cerrno>
#include <cstring>
#include <fstream>
#include <sstream>

#include "fracdem/output_file.hpp"

namespace fracdem {

const char* to_string(CheckpointType t) {
  switch (t) {
    case CheckpointType::F64: return "f64";
    case CheckpointType::U8: return "u8";
    case CheckpointType::U16: return "u16";
    case CheckpointType::U32: return "u32";
    case CheckpointType::I32: return "i32";
    case CheckpointType::I64: return "i64";
    case CheckpointType::U64: return "u64";
    case CheckpointType::Text: return "text";
  }
  return "unknown";
}

namespace {

constexpr char kMagic[8] = {'F', 'R', 'A', 'C', 'D', 'E', 'M', 'C'};
constexpr char kEnd[8] = {'F', 'R', 'A', 'C', 'D', 'E', 'M', 'E'};

// Bytes per element of a type; 0 for a code no format knows.
std::size_t element_size(std::uint8_t t) {
  switch (static_cast<CheckpointType>(t)) {
    case CheckpointType::F64: case CheckpointType::I64: case CheckpointType::U64: return 8;
    case CheckpointType::U32: case CheckpointType::I32: return 4;
    case CheckpointType::U16: return 2;
    case CheckpointType::U8: case CheckpointType::Text: return 1;
  }
  return 0;
}

// FNV-1a, 64 bit, from its offset basis 14695981039346656037. Format 1 files
// were written from 1469598103934665603 (the basis with its last digit lost);
// they are still read, checked with the basis they were written with.
constexpr std::uint64_t kFnvBasis = 14695981039346656037ull, kFormat1Basis = 1469598103934665603ull;

std::uint64_t fnv1a(const char* p, std::size_t n, std::uint64_t basis = kFnvBasis) {
  std::uint64_t h = basis;
  for (std::size_t k = 0; k < n; ++k) h = (h ^ static_cast<unsigned char>(p[k])) * 1099511628211ull;
  return h;
}

template <class T>
void append(std::string& out, T v) {
  out.append(reinterpret_cast<const char*>(&v), sizeof v);
}

// Reads from the bytes with every length checked against what is left.
class Cursor {
 public:
  Cursor(const std::string& b, std::size_t end, const std::string& name) : b_(b), end_(end), name_(name) {}
  template <class T>
  T take(const char* what) {
    need(sizeof(T), what);
    T v;
    std::memcpy(&v, b_.data() + at_, sizeof v);
    at_ += sizeof v;
    return v;
  }
  std::string take_bytes(std::size_t n, const std::string& what) {
    need(n, what);
    std::string s = b_.substr(at_, n);
    at_ += n;
    return s;
  }
  std::size_t at() const { return at_; }
  std::size_t left() const { return end_ - at_; }
  void need(std::size_t n, const std::string& what) const {
    if (n > left())
      throw CheckpointError(name_ + ": truncated or corrupted: " + what + " needs " + std::to_string(n) +
                            " bytes at byte " + std::to_string(at_) + ", only " + std::to_string(left()) + " remain");
  }

 private:
  const std::string& b_;
  std::size_t end_;
  const std::string& name_;
  std::size_t at_ = 0;
};

}  // namespace

std::uint64_t checkpoint_checksum(const char* bytes, std::size_t n) { return fnv1a(bytes, n); }

std::string serialize_checkpoint(const std::vector<CheckpointSection>& sections) {
  std::string out(kMagic, sizeof kMagic);
  append(out, kCheckpointFormat);
  append(out, static_cast<std::uint64_t>(sections.size()));
  for (const auto& s : sections) {
    append(out, static_cast<std::uint32_t>(s.name.size()));
    out += s.name;
    append(out, static_cast<std::uint8_t>(s.type));
    append(out, s.count);
    out += s.bytes;
  }
  append(out, fnv1a(out.data(), out.size()));
  out.append(kEnd, sizeof kEnd);
  return out;
}

std::vector<CheckpointSection> parse_checkpoint(const std::string& bytes, const std::string& name) {
  constexpr std::size_t kHead = sizeof kMagic + 4 + 8, kTail = 8 + sizeof kEnd;
  if (bytes.size() < sizeof kMagic || std::memcmp(bytes.data(), kMagic, sizeof kMagic) != 0)
    throw CheckpointError(name + ": not a fracdem checkpoint (no FRACDEMC magic at the start)");
  if (bytes.size() < kHead + kTail)
    throw CheckpointError(name + ": truncated: " + std::to_string(bytes.size()) + " bytes, shorter than an empty checkpoint");
  std::uint32_t format;
  std::memcpy(&format, bytes.data() + sizeof kMagic, 4);
  if (format > kCheckpointFormat)
    throw CheckpointError(name + ": written in checkpoint format " + std::to_string(format) +
                          " by a newer fracdem; this one reads formats up to " + std::to_string(kCheckpointFormat));
  if (format == 0) throw CheckpointError(name + ": corrupted: checkpoint format 0");
  // The trailer first: a file cut short loses its end marker, a damaged one its checksum.
  const std::uint64_t basis = format == 1 ? kFormat1Basis : kFnvBasis;
  const auto checksum_at = [&](std::size_t body_end) {
    std::uint64_t stored;
    std::memcpy(&stored, bytes.data() + body_end, 8);
    return stored == fnv1a(bytes.data(), body_end, basis);
  };
  const std::size_t body = bytes.size() - kTail;
  if (std::memcmp(bytes.data() + body + 8, kEnd, sizeof kEnd) != 0) {
    // A complete checkpoint with bytes after it (appended to, or copied into a
    // larger file) is not one cut short: say which.
    const std::size_t end = bytes.rfind(std::string(kEnd, sizeof kEnd));
    if (end != std::string::npos && end >= kHead + 8 && checksum_at(end - 8))
      throw CheckpointError(name + ": corrupted: " + std::to_string(bytes.size() - end - sizeof kEnd) +
                            " bytes follow its FRACDEME end marker (something was appended to the file)");
    throw CheckpointError(name + ": truncated: no FRACDEME end marker (the file was cut short at " +
                          std::to_string(bytes.size()) + " bytes, or is damaged)");
  }
  if (!checksum_at(body)) throw CheckpointError(name + ": corrupted: the checksum does not match the content");

  Cursor c(bytes, body, name);
  c.take_bytes(sizeof kMagic + 4, "the header");
  const auto n = c.take<std::uint64_t>("the section count");
  // Every section takes at least 13 bytes: a count beyond that is damage, not a reason to allocate.
  if (n > c.left() / 13) throw CheckpointError(name + ": corrupted: " + std::to_string(n) + " sections cannot fit");
  std::vector<CheckpointSection> out;
  out.reserve(n);
  for (std::uint64_t k = 0; k < n; ++k) {
    const std::string which = "section " + std::to_string(k + 1) + " of " + std::to_string(n);
    const auto len = c.take<std::uint32_t>((which + " name length").c_str());
    CheckpointSection s;
    s.name = c.take_bytes(len, which + " name");
    const auto type = c.take<std::uint8_t>(("section '" + s.name + "' type").c_str());
    const std::size_t size = element_size(type);
    if (!size)
      throw CheckpointError(name + ": section '" + s.name + "' has element type " + std::to_string(type) +
                            ", unknown to this fracdem (corrupted, or from a newer version)");
    s.type = static_cast<CheckpointType>(type);
    s.count = c.take<std::uint64_t>(("section '" + s.name + "' count").c_str());
    if (s.count > c.left() / size)
      throw CheckpointError(name + ": truncated or corrupted: section '" + s.name + "' claims " +
                            std::to_string(s.count) + " elements, more than the " + std::to_string(c.left()) +
                            " bytes left");
    s.bytes = c.take_bytes(s.count * size, "section '" + s.name + "'");
    out.push_back(std::move(s));
  }
  if (c.left() != 0)
    throw CheckpointError(name + ": corrupted: " + std::to_string(c.left()) + " bytes after the last section");
  return out;
}

void write_checkpoint_file(const std::string& path, const std::vector<CheckpointSection>& sections) {
  write_file_atomic(path, serialize_checkpoint(sections));
}

std::vector<CheckpointSection> read_checkpoint_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw CheckpointError("cannot read checkpoint " + path + ": " + std::strerror(errno));
  std::ostringstream s;
  s << in.rdbuf();
  return parse_checkpoint(s.str(), path);
}

}  // namespace fracdem
