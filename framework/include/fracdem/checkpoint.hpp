#pragma once
// Checkpoints (docs/reliability.md): a checkpoint is a list of named, typed
// arrays. The kernel writes its own (particles, bond and contact tables, the
// break record, the drivers' counters); a plugin whose state changes during a
// run (slip history, an integrator's higher derivatives, a loading's own
// degrees of freedom, an output's position in its files) adds its own in
// Plugin::save() and reads them back in Plugin::restore(). Names a plugin
// gives are its own: the kernel prefixes them with the plugin's place in the
// scene, so two blocks of one plugin never collide.

#include <cstdint>
#include <cstring>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <vector>

namespace fracdem {

// A checkpoint that cannot be used: truncated, corrupted, from a newer format,
// or not matching the scene. The message says which and where.
class CheckpointError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Element types of a section, as stored in the file.
enum class CheckpointType : std::uint8_t { F64 = 1, U8 = 2, U32 = 3, I64 = 4, U64 = 5, Text = 6, I32 = 7, U16 = 8 };

template <class T>
constexpr CheckpointType checkpoint_type_of() {
  if constexpr (std::is_same_v<T, double>) return CheckpointType::F64;
  else if constexpr (std::is_same_v<T, std::uint8_t>) return CheckpointType::U8;
  else if constexpr (std::is_same_v<T, std::uint16_t>) return CheckpointType::U16;
  else if constexpr (std::is_same_v<T, std::uint32_t>) return CheckpointType::U32;
  else if constexpr (std::is_same_v<T, std::int32_t>) return CheckpointType::I32;
  else if constexpr (std::is_same_v<T, std::int64_t>) return CheckpointType::I64;
  else if constexpr (std::is_same_v<T, std::uint64_t>) return CheckpointType::U64;
  else static_assert(sizeof(T) == 0, "checkpoint arrays hold double, (u)int8/16/32/64 or text");
}

struct CheckpointSection {
  std::string name;
  CheckpointType type;
  std::uint64_t count;  // elements (bytes for Text)
  std::string bytes;    // count elements, little-endian, as in memory
};

const char* to_string(CheckpointType t);

class CheckpointWriter {
 public:
  template <class T>
  void put(const std::string& name, const std::vector<T>& v) {
    put_raw(name, checkpoint_type_of<T>(), v.size(), v.data(), v.size() * sizeof(T));
  }
  template <class T, class = std::enable_if_t<std::is_arithmetic_v<T>>>
  void put(const std::string& name, T value) {
    using S = std::conditional_t<std::is_same_v<T, bool>, std::uint8_t,
              std::conditional_t<std::is_floating_point_v<T>, double, T>>;
    const S v = static_cast<S>(value);
    put_raw(name, checkpoint_type_of<S>(), 1, &v, sizeof v);
  }
  void put_text(const std::string& name, const std::string& text) {
    put_raw(name, CheckpointType::Text, text.size(), text.data(), text.size());
  }

  // Set by the kernel around each plugin's save(): "bond[1]/fiber_pullout/".
  std::string prefix;
  std::vector<CheckpointSection> sections;

 private:
  void put_raw(const std::string& name, CheckpointType t, std::uint64_t count, const void* data, std::size_t n) {
    CheckpointSection s{prefix + name, t, count, std::string(n, '\0')};
    if (n) std::memcpy(s.bytes.data(), data, n);
    sections.push_back(std::move(s));
  }
};

class CheckpointReader {
 public:
  explicit CheckpointReader(const std::vector<CheckpointSection>& sections, std::string file = "checkpoint")
      : sections_(sections), file_(std::move(file)) {}

  bool has(const std::string& name) const { return find(prefix + name) != nullptr; }

  // The array `name`; with `expect` >= 0 it must have exactly that many
  // elements (a column of the scene's particles, bonds, ...).
  template <class T>
  void get(const std::string& name, std::vector<T>& v, long long expect = -1) const {
    const CheckpointSection& s = need(prefix + name, checkpoint_type_of<T>());
    if (expect >= 0 && s.count != static_cast<std::uint64_t>(expect))
      throw CheckpointError(file_ + ": section '" + s.name + "' has " + std::to_string(s.count) +
                            " elements, the scene has " + std::to_string(expect) +
                            " (the checkpoint belongs to another model)");
    v.resize(s.count);
    if (s.count) std::memcpy(v.data(), s.bytes.data(), s.count * sizeof(T));
  }
  template <class T>
  T scalar(const std::string& name) const {
    using S = std::conditional_t<std::is_same_v<T, bool>, std::uint8_t,
              std::conditional_t<std::is_floating_point_v<T>, double, T>>;
    std::vector<S> v;
    get(name, v, 1);
    return static_cast<T>(v[0]);
  }
  std::string text(const std::string& name) const {
    const CheckpointSection& s = need(prefix + name, CheckpointType::Text);
    return s.bytes;
  }

  std::string prefix;  // as in CheckpointWriter
  const std::string& file() const { return file_; }

 private:
  const CheckpointSection* find(const std::string& full) const {
    for (const auto& s : sections_)
      if (s.name == full) return &s;
    return nullptr;
  }
  const CheckpointSection& need(const std::string& full, CheckpointType t) const {
    const CheckpointSection* s = find(full);
    if (!s) throw CheckpointError(file_ + ": no section '" + full + "' (written by another version of the plugin?)");
    if (s->type != t)
      throw CheckpointError(file_ + ": section '" + full + "' holds " + to_string(s->type) + ", expected " +
                            to_string(t));
    return *s;
  }
  const std::vector<CheckpointSection>& sections_;
  std::string file_;
};

}  // namespace fracdem
