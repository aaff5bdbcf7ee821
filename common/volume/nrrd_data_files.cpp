#include "common/volume/nrrd_data_files.h"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cstdint>

#include "common/base/volume_error.h"
#include "common/volume/data_file_reference.h"
#include "common/volume/header_words.h"

namespace volpaint {

namespace {

constexpr std::size_t kMaxHeaderBytes = 16 << 20;

std::int64_t number(std::string_view word, const std::string& name) {
    std::int64_t value = 0;
    const auto [end, error] = std::from_chars(word.data(), word.data() + word.size(), value);
    if (error != std::errc{} || end != word.data() + word.size() || value < INT32_MIN ||
        value > INT32_MAX)
        throw VolumeError(name, "data file pattern: '" + std::string(word) + "' is not an integer");
    return value;
}

// Teem's "FORMAT MIN MAX STEP [SUBDIM]": MIN to MAX inclusive, STEP may be negative.
std::vector<std::string> pattern_names(const std::vector<std::string_view>& words,
                                       const std::string& name) {
    if (words.size() < 4)
        throw VolumeError(name, "data file pattern '" + std::string(words.front()) +
                                    "' needs MIN MAX STEP after it");
    const std::int64_t first = number(words[1], name), last = number(words[2], name),
                       step = number(words[3], name);
    if (step == 0 || (last - first) / step < 0)
        throw VolumeError(name, "data file pattern from " + std::string(words[1]) + " to " +
                                    std::string(words[2]) + " by " + std::string(words[3]) +
                                    " names no files");
    if ((last - first) / step >= kMaxDataFiles)
        throw VolumeError(
            name, "data file pattern names more than " + std::to_string(kMaxDataFiles) + " files");
    std::vector<std::string> names;
    for (std::int64_t i = first; step > 0 ? i <= last : i >= last; i += step)
        names.push_back(numbered_name(std::string(words.front()), i, name));
    return names;
}

std::vector<std::string> list_names(std::string_view rest, const std::string& name) {
    std::vector<std::string> names;
    while (!rest.empty()) {
        if (static_cast<std::int64_t>(names.size()) == kMaxDataFiles)
            throw VolumeError(
                name, "data file LIST of more than " + std::to_string(kMaxDataFiles) + " files");
        const std::size_t end = rest.find('\n');
        const std::string_view line = trimmed_text(rest.substr(0, end));
        rest = end == std::string_view::npos ? std::string_view{} : rest.substr(end + 1);
        if (!line.empty()) names.emplace_back(line);
    }
    return names;
}

}  // namespace

std::vector<std::string> nrrd_data_file_names(std::string_view header, const std::string& name) {
    std::size_t at = 0;
    while (at < header.size()) {
        const std::size_t end = std::min(header.find('\n', at), header.size());
        const std::string_view line = header.substr(at, end - at);
        at = std::min(end + 1, header.size());
        if (trimmed_text(line).empty()) break;  // the header ends; attached data follows
        if (line.starts_with('#') || line.find(":=") != std::string_view::npos) continue;
        const std::size_t colon = line.find(':');
        if (colon == std::string_view::npos) continue;
        const std::string_view key = trimmed_text(line.substr(0, colon));
        if (key != "data file" && key != "datafile") continue;
        const std::string_view value = trimmed_text(line.substr(colon + 1));
        const std::vector<std::string_view> words = words_of(value);
        if (words.empty()) throw VolumeError(name, "an empty \"data file:\" field");
        if (words.front() == "LIST") return list_names(header.substr(at), name);
        if (words.front().find('%') != std::string_view::npos) return pattern_names(words, name);
        return {std::string(value)};
    }
    return {};
}

void check_nrrd_data_files(const std::string& path, bool allow_outside_data_files) {
    const std::vector<std::string> names =
        nrrd_data_file_names(header_prefix(path, kMaxHeaderBytes), path);
    for (std::size_t i = 0; i < names.size(); ++i)
        resolve_data_file(path, names[i], allow_outside_data_files,
                          names.size() == 1 ? std::string("its data file")
                                            : "slice " + std::to_string(i) + "'s data file");
}

}  // namespace volpaint
