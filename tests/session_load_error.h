#pragma once
// What load_session says of a file it refuses ("" when it loads), for tests of refusals.
#include <string>

#include "common/session/session.h"

namespace volpaint::testing {

inline std::string session_load_error(const std::string& path) {
    try {
        load_session(path);
    } catch (const SessionError& e) {
        return e.what();
    }
    return "";
}

}  // namespace volpaint::testing
