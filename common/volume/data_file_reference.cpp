#include "common/volume/data_file_reference.h"

#include <cctype>
#include <cstdio>
#include <string_view>
#include <system_error>

#include "common/base/regular_file.h"
#include "common/base/volume_error.h"

namespace volpaint {

namespace fs = std::filesystem;

namespace {

bool lies_within(const fs::path& inner, const fs::path& folder) {
    const fs::path relative = inner.lexically_relative(folder);
    return !relative.empty() && *relative.begin() != "..";
}

}  // namespace

fs::path confined_data_file(const std::string& header_path, const std::string& reference,
                            bool allow_outside, const std::string& role) {
    const fs::path folder = fs::absolute(header_path).parent_path();
    const fs::path named =
        fs::path(reference).is_absolute() ? fs::path(reference) : folder / reference;
    if (allow_outside) return named;
    std::error_code error;
    const fs::path real_folder = fs::weakly_canonical(folder, error);
    const fs::path real_file = error ? fs::path{} : fs::weakly_canonical(named, error);
    if (error || !lies_within(real_file, real_folder))
        throw VolumeError(header_path, role + " '" + reference +
                                           "' lies outside the header's folder (" +
                                           real_folder.string() +
                                           "); --allow-outside-data-files reads it anyway");
    return named;
}

fs::path resolve_data_file(const std::string& header_path, const std::string& reference,
                           bool allow_outside, const std::string& role) {
    const fs::path file = confined_data_file(header_path, reference, allow_outside, role);
    if (const auto why = not_a_regular_file(file.string()))
        throw VolumeError(header_path,
                          role + " '" + reference + "' (" + file.string() + ") " +
                              (*why == "cannot open: no such file" ? "is missing" : *why));
    return file;
}

namespace {

// One conversion "%[flags][width]d" (d, i, u, x, X or o); "%%" is a literal percent sign.
int integer_conversions(const std::string& pattern) {
    int conversions = 0;
    for (std::size_t at = 0; at < pattern.size(); ++at) {
        if (pattern[at] != '%') continue;
        if (at + 1 < pattern.size() && pattern[at + 1] == '%') {
            ++at;
            continue;
        }
        std::size_t end = at + 1;
        while (end < pattern.size() &&
               std::string_view("-+ 0#").find(pattern[end]) != std::string_view::npos)
            ++end;
        const std::size_t digits_from = end;
        while (end < pattern.size() && std::isdigit(static_cast<unsigned char>(pattern[end])))
            ++end;
        if (end >= pattern.size() || end - digits_from > 2 ||
            std::string_view("diuxXo").find(pattern[end]) == std::string_view::npos)
            return -1;
        ++conversions;
        at = end;
    }
    return conversions;
}

}  // namespace

std::string numbered_name(const std::string& pattern, std::int64_t index,
                          const std::string& header_path) {
    if (integer_conversions(pattern) != 1)
        throw VolumeError(header_path,
                          "data file pattern '" + pattern +
                              "' must hold exactly one integer conversion such as %03d");
    if (index < INT32_MIN || index > INT32_MAX)
        throw VolumeError(header_path, "data file pattern '" + pattern + "': index " +
                                           std::to_string(index) + " is out of range");
    char name[4096];
    const int n = std::snprintf(name, sizeof name, pattern.c_str(), static_cast<int>(index));
    if (n < 0 || static_cast<std::size_t>(n) >= sizeof name)
        throw VolumeError(header_path, "data file pattern '" + pattern + "' makes too long a name");
    return std::string(name, static_cast<std::size_t>(n));
}

}  // namespace volpaint
