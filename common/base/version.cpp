#include "common/base/version.h"

// Generated at build time (cmake/write_version.cmake); only this file includes it, so a new
// commit recompiles one file.
#include "volpaint_version.h"

namespace volpaint {

std::string version_text() {
    return VOLPAINT_VERSION " (git " VOLPAINT_GIT_REVISION ")";
}

}  // namespace volpaint
