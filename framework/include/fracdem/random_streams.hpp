#pragma once
// The registry of random-number streams of a scene (World::random_streams).
// A counter-based draw (fracdem/random.hpp) is keyed on (seed, element id,
// stream): two plugins drawing for the same element id on the same stream get
// the same numbers, correlated thresholds nobody asked for. So every plugin
// claims its streams in init(), by name, and the registry refuses a stream
// that another name already holds:
//
//   void init(fracdem::World& w) override {
//     stream_ = w.random_streams.claim("my_law/threshold", "fracture/my_law");
//   }
//   ... fracdem::draw(threshold_, w.seed, element_id, stream_);
//
// A stream claimed by name is a 64-bit hash of the name with the top bit set,
// far from the small numbers below kModelStreams, which belong to the scene's
// generator and the kernel (a generator draws per particle or site on streams
// 0, 1, 2, ...). The shipped laws claim the numbers they have always used
// (claim_number), so their draws, and the runs built on them, do not change.

#include <cstdint>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

namespace fracdem {

class RandomStreams {
 public:
  // Streams below this belong to the generator of the scene and to the kernel.
  static constexpr std::uint64_t kModelStreams = std::uint64_t{1} << 20;

  // The stream of `name` ("owner/purpose"): the same name gives the same
  // stream in every run; `owner` names the plugin for the error of a clash.
  std::uint64_t claim(std::string_view name, std::string_view owner) {
    return claim_number(hash(name) | (std::uint64_t{1} << 63), name, owner);
  }

  // A fixed stream number (the shipped laws' historic ASCII tags). Claiming
  // the same number under the same name again is fine (two blocks of one
  // law); under another name it is an error naming both.
  std::uint64_t claim_number(std::uint64_t number, std::string_view name, std::string_view owner) {
    if (number < kModelStreams)
      throw std::invalid_argument(std::string(owner) + ": random stream " + std::to_string(number) + " ('" +
                                  std::string(name) + "') is below " + std::to_string(kModelStreams) +
                                  ", the streams of the generator and the kernel");
    for (const auto& c : claims_) {
      if (c.number != number) continue;
      if (c.name == name) return number;
      throw std::invalid_argument(std::string(owner) + ": random stream " + std::to_string(number) + " ('" +
                                  std::string(name) + "') is already claimed as '" + c.name + "' by " + c.owner +
                                  ": their draws for the same element would be the same numbers");
    }
    claims_.push_back({number, std::string(name), std::string(owner)});
    return number;
  }

  struct Claim {
    std::uint64_t number;
    std::string name, owner;
  };
  const std::vector<Claim>& claims() const { return claims_; }

 private:
  // FNV-1a, 64 bit: stable across platforms and releases (a stream is part of
  // what makes a run reproducible).
  static std::uint64_t hash(std::string_view s) {
    std::uint64_t h = 0xcbf29ce484222325ULL;
    for (unsigned char c : s) h = (h ^ c) * 0x100000001b3ULL;
    return h;
  }
  std::vector<Claim> claims_;
};

}  // namespace fracdem
