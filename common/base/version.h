#pragma once
// What every program prints for --version: the CMake project version and the git revision the
// binary was built from ("0.1 (git 2e48a62f1c)"; "-dirty" when the tree had uncommitted edits).
#include <string>

namespace volpaint {

std::string version_text();

}  // namespace volpaint
