#pragma once
// Writes a whole file so that readers see the old or the new content, never a
// torn one: temporary file, fsync, rename. Output plugins use it for index files.

#include <string>

namespace fracdem {
void write_file_atomic(const std::string& path, const std::string& content);
}
