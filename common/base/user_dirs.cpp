#include "common/base/user_dirs.h"

#include <cstdlib>
#include <stdexcept>
#include <string>

namespace volpaint {

namespace {
// $variable/volpaint, else $HOME/fallback/volpaint, by the XDG base-directory rules.
std::filesystem::path xdg_dir(const char* variable, const char* fallback) {
    if (const char* xdg = std::getenv(variable); xdg && *xdg)
        return std::filesystem::path(xdg) / "volpaint";
    if (const char* home = std::getenv("HOME"); home && *home)
        return std::filesystem::path(home) / fallback / "volpaint";
    throw std::runtime_error(std::string("neither ") + variable +
                             " nor HOME is set: no folder for volpaint's own files; give the "
                             "path by flag");
}
}  // namespace

std::filesystem::path user_config_dir() {
    return xdg_dir("XDG_CONFIG_HOME", ".config");
}

std::filesystem::path user_data_dir() {
    return xdg_dir("XDG_DATA_HOME", ".local/share");
}

void make_private_dir(const std::filesystem::path& dir) {
    std::error_code ec;
    if (std::filesystem::is_directory(dir, ec)) return;
    std::filesystem::create_directories(dir, ec);
    if (ec)
        throw std::runtime_error("cannot create folder '" + dir.string() + "': " + ec.message());
    std::filesystem::permissions(dir, std::filesystem::perms::owner_all,
                                 std::filesystem::perm_options::replace, ec);
    if (ec)
        throw std::runtime_error("cannot make folder '" + dir.string() +
                                 "' private: " + ec.message());
}

}  // namespace volpaint
