#pragma once
// The checkpoint file format (docs/reliability.md): a list of named, typed
// sections between a magic number with the format version and a trailing
// checksum. Reading checks everything before it believes a length, so a
// truncated, corrupted or newer file is refused with a message, never read
// past its end (tests/input/test_checkpoint_file.cpp, the checkpoint_reader
// fuzz target).
//
//   "FRACDEMC"  u32 format  u64 section count
//   per section: u32 name length, name, u8 type, u64 count, count × size bytes
//   u64 FNV-1a of everything before   "FRACDEME"
// Format 2 (since kernel ABI 9) starts FNV-1a from its true offset basis;
// format 1 files, whose basis lost a digit, are still read.
// Numbers are little-endian, as in memory on the machines fracdem runs on.

#include <cstdint>
#include <string>
#include <vector>

#include "fracdem/checkpoint.hpp"

namespace fracdem {

inline constexpr std::uint32_t kCheckpointFormat = 2;

std::string serialize_checkpoint(const std::vector<CheckpointSection>& sections);
// The checksum stored before the end marker: FNV-1a (64 bit) of the n bytes.
std::uint64_t checkpoint_checksum(const char* bytes, std::size_t n);
// `name` is the file, for messages.
std::vector<CheckpointSection> parse_checkpoint(const std::string& bytes, const std::string& name);

// Atomic: the previous file of that name stays intact until the new one is
// complete on disk (temporary file, fsync, rename).
void write_checkpoint_file(const std::string& path, const std::vector<CheckpointSection>& sections);
std::vector<CheckpointSection> read_checkpoint_file(const std::string& path);

}  // namespace fracdem
