#pragma once
// JSON text for the reports fracdem writes (run.json, ensemble.json): strings
// escaped, numbers written so that they read back exactly.

#include <string>

namespace fracdem {
std::string json_string(const std::string& s);
std::string json_number(double v);  // NaN and infinities as null
}  // namespace fracdem
