#pragma once
// write_file_atomic moved to the file layer, fracdem/output_file.hpp; this
// header stays for plugins written against it.
#include "fracdem/output_file.hpp"
