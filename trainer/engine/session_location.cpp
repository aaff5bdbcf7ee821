#include "trainer/engine/session_location.h"

#include <algorithm>

#include "common/base/user_dirs.h"

namespace volpaint {

std::string default_session_path(const std::string& volume_hash) {
    const auto folder = user_data_dir() / "sessions";
    make_private_dir(folder);  // sessions name the scans a user opened
    std::string name = volume_hash;
    std::replace_if(
        name.begin(), name.end(), [](char c) { return c == ':' || c == '/'; }, '_');
    return (folder / (name + ".vps")).string();
}

}  // namespace volpaint
