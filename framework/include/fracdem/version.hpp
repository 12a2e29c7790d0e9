#pragma once
// Version of the kernel and of the binary interface plugins are built against.
// Bump kAbiVersion whenever a public header changes the layout of a class or
// struct a plugin sees (state, tables, plugin base classes, descriptor).

namespace fracdem {
inline constexpr int kAbiVersion = 11;
inline constexpr const char* kVersion = "0.1.0";
}  // namespace fracdem
