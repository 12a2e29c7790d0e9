#pragma once
// The source revision this fracdem was built from: git's HEAD (12 hex digits,
// "-modified" when the work tree differed from it), or "unknown" when built
// outside a git checkout. Written at build time (cmake/revision.cmake).

namespace fracdem {
const char* source_revision();
}  // namespace fracdem
