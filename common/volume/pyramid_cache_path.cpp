#include "common/volume/pyramid_cache_path.h"

#include <unistd.h>

#include <algorithm>
#include <cctype>
#include <chrono>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <sstream>
#include <utility>

#include "common/base/volume_error.h"
#include "common/volume/nifti_pair.h"

namespace volpaint {

namespace {

namespace fs = std::filesystem;

// FNV-1a: the same name on every build (std::hash promises no such thing).
std::uint64_t stable_hash(const std::string& text) {
    std::uint64_t h = 14695981039346656037ull;
    for (const unsigned char c : text) h = (h ^ c) * 1099511628211ull;
    return h;
}

std::int64_t mtime_ns(const fs::path& path) {
    const auto t = fs::last_write_time(path).time_since_epoch();
    return std::chrono::duration_cast<std::chrono::nanoseconds>(t).count();
}

std::string identity_of_file(const std::string& path) {
    try {
        return std::to_string(fs::file_size(path)) + " " + std::to_string(mtime_ns(path));
    } catch (const fs::filesystem_error& e) {
        throw VolumeError(path, std::string("cannot examine it: ") + e.code().message());
    }
}

// "/raw/data" as "-raw_data": a file name's part.
std::string volume_suffix(const std::string& volume) {
    std::string out;
    for (const char c : volume) {
        const bool plain = std::isalnum(static_cast<unsigned char>(c)) || c == '-' || c == '_';
        if (out.empty() && !plain) continue;
        out += plain ? c : '_';
    }
    return out.empty() ? "" : "-" + out;
}

bool writable_folder(const fs::path& dir) {
    return ::access(dir.empty() ? "." : dir.c_str(), W_OK) == 0;
}

}  // namespace

fs::path user_pyramid_cache_dir(const std::string& input) {
    const char* xdg = std::getenv("XDG_CACHE_HOME");
    if (xdg && *xdg) return fs::path(xdg) / "volpaint" / "pyramids";
    const char* home = std::getenv("HOME");
    if (home && *home) return fs::path(home) / ".cache" / "volpaint" / "pyramids";
    throw VolumeError(input,
                      "its folder is not writable and neither XDG_CACHE_HOME nor HOME is set: "
                      "nowhere to keep its pyramid");
}

std::string pyramid_cache_xml_in(const fs::path& cache_dir, const std::string& input,
                                 const std::string& volume) {
    const fs::path absolute = fs::absolute(input).lexically_normal();
    char hash[17];
    std::snprintf(hash, sizeof hash, "%016llx",
                  static_cast<unsigned long long>(stable_hash(absolute.string())));
    std::string name = absolute.filename().string();
    if (name.empty()) name = absolute.parent_path().filename().string();  // "folder/"
    return (cache_dir / (name + volume_suffix(volume) + "-" + hash + ".pyramid.xml")).string();
}

std::string pyramid_cache_xml(const std::string& input, const std::string& volume) {
    fs::path absolute = fs::absolute(input).lexically_normal();
    if (!absolute.has_filename()) absolute = absolute.parent_path();
    if (writable_folder(absolute.parent_path()))
        return (absolute.parent_path() /
                (absolute.filename().string() + volume_suffix(volume) + ".pyramid.xml"))
            .string();
    return pyramid_cache_xml_in(user_pyramid_cache_dir(input), input, volume);
}

std::optional<std::string> pyramid_lock_path(const std::string& cache_xml) {
    try {
        std::string path =
            pyramid_cache_xml_in(user_pyramid_cache_dir(cache_xml) / "locks", cache_xml);
        path.replace(path.size() - std::string(".pyramid.xml").size(), std::string::npos, ".lock");
        return path;
    } catch (const VolumeError&) {
        return std::nullopt;
    }
}

std::string input_identity(const std::string& input) {
    std::error_code error;
    const fs::path absolute = fs::absolute(input, error).lexically_normal();
    std::uintmax_t size = 0;
    std::int64_t mtime = 0;
    try {
        mtime = mtime_ns(absolute);
        if (fs::is_directory(absolute)) {
            for (const auto& entry : fs::directory_iterator(absolute)) {
                if (!entry.is_regular_file()) continue;
                size += entry.file_size();
                mtime = std::max(mtime, mtime_ns(entry.path()));
            }
        } else {
            size = fs::file_size(absolute);
        }
    } catch (const fs::filesystem_error& e) {
        throw VolumeError(input, std::string("cannot examine it: ") + e.code().message());
    }
    std::ostringstream out;
    out << "path " << absolute.string() << " size " << size << " mtime " << mtime;
    // A pair's voxels are in its other half: a rewritten .img changes the identity too.
    const std::string name = absolute.string();
    for (const auto& [from, to] : {std::pair{".hdr", ".img"}, std::pair{".img", ".hdr"}})
        if (name.ends_with(from) || name.ends_with(std::string(from) + ".gz")) {
            const std::string partner = nifti_pair_partner(name, from, to);
            out << " pair " << identity_of_file(partner);
        }
    return out.str();
}

}  // namespace volpaint
