#pragma once
// Registration of plugins compiled into the kernel itself (loadings, damping):
// they are listed, described and validated exactly like library plugins.

#include "../plugin_catalog.hpp"

#define FRACDEM_BUILTIN(FAMILY, NAME, VERSION, CLASS, SUMMARY)                                     \
  namespace {                                                                                       \
  const ::fracdem::PluginDescriptor CLASS##_descriptor{                                            \
      ::fracdem::kAbiVersion, FAMILY, NAME, VERSION, SUMMARY, &CLASS::describe,                    \
      [](const ::fracdem::Params& p) -> ::fracdem::Plugin* { return new CLASS(p); }};              \
  const bool CLASS##_registered = (::fracdem::register_builtin(&CLASS##_descriptor), true);        \
  }
