#pragma once
// Internal: strict checks of PCD and PLY headers against the file's size, run before PCL's
// readers, which trust headers and can crash on corrupt or truncated files.

#include <string>

namespace pe_rrtstar::detail {

/// \throws InputError naming the file and the first inconsistency found.
void checkPcdFile(const std::string& path);

/// \throws InputError naming the file and the first inconsistency found.
void checkPlyFile(const std::string& path);

}  // namespace pe_rrtstar::detail
