#include "common/volume/nrrd_header.h"

#include <algorithm>
#include <cctype>
#include <string_view>

#include "common/base/volume_error.h"

namespace volpaint {

namespace {

constexpr std::uint64_t kMaxDeflateRatio = 1032;  // deflate's best: 258 bytes from 2 bits

std::string_view trimmed(std::string_view text) {
    while (!text.empty() && std::isspace(static_cast<unsigned char>(text.front())))
        text.remove_prefix(1);
    while (!text.empty() && std::isspace(static_cast<unsigned char>(text.back())))
        text.remove_suffix(1);
    return text;
}

std::string canonical_encoding(std::string_view value, const std::string& name) {
    std::string v(value);
    std::transform(v.begin(), v.end(), v.begin(),
                   [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
    if (v == "raw") return "raw";
    if (v == "gzip" || v == "gz") return "gzip";
    if (v == "bzip2" || v == "bz2") return "bzip2";
    if (v == "ascii" || v == "text" || v == "txt") return "ascii";
    if (v == "hex") return "hex";
    throw VolumeError(name, "unknown NRRD encoding \"" + v + "\"");
}

std::int64_t byte_skip_of(std::string_view value, const std::string& name) {
    const std::string v(value);
    try {
        std::size_t used = 0;
        const long long skip = std::stoll(v, &used);
        if (used == v.size() && skip >= -1) return skip;
    } catch (const std::exception&) {
    }
    throw VolumeError(name, "invalid NRRD byte skip \"" + v + "\"");
}

// "data file: NAME" names one file; "LIST" or "FORMAT MIN MAX STEP [DIM]" name several.
void read_data_file(std::string_view value, NrrdLayout& layout) {
    layout.data_file = std::string(value);
    layout.several_files = value.starts_with("LIST") || value.find(' ') != std::string_view::npos;
}

void read_field(std::string_view key, std::string_view value, NrrdLayout& layout,
                const std::string& name) {
    if (key == "encoding") layout.encoding = canonical_encoding(value, name);
    if (key == "byte skip" || key == "byteskip") layout.byte_skip = byte_skip_of(value, name);
    if (key == "data file" || key == "datafile") read_data_file(value, layout);
}

}  // namespace

NrrdLayout parse_nrrd_layout(std::span<const std::uint8_t> head, const std::string& name) {
    const std::string_view text(reinterpret_cast<const char*>(head.data()), head.size());
    if (!text.starts_with("NRRD00")) throw VolumeError(name, "not a NRRD file (no NRRD000n magic)");
    NrrdLayout layout;
    std::size_t at = 0;
    bool ended = false;
    while (at < text.size()) {
        const std::size_t eol = text.find('\n', at);
        if (eol == std::string_view::npos) break;  // a last line cut by the probe's end
        const std::string_view line = trimmed(text.substr(at, eol - at));
        at = eol + 1;
        if (line.empty()) {
            ended = true;
            break;
        }
        const std::size_t colon = line.find(": ");
        if (line.front() == '#' || colon == std::string_view::npos) continue;  // comment, magic
        read_field(trimmed(line.substr(0, colon)), trimmed(line.substr(colon + 2)), layout, name);
    }
    if (!ended && layout.data_file.empty())
        throw VolumeError(name, "the NRRD header does not end (no blank line) within its first " +
                                    std::to_string(head.size()) + " bytes");
    layout.header_bytes = ended ? at : text.size();
    return layout;
}

std::optional<std::string> nrrd_shortfall(const NrrdLayout& layout, std::uint64_t stored_bytes,
                                          std::size_t value_bytes, std::uint64_t data_bytes) {
    if (layout.several_files) return std::nullopt;  // each slab's file is read on its own
    std::uint64_t held = data_bytes;
    if (layout.data_file.empty()) held -= std::min(held, layout.header_bytes);
    if (layout.byte_skip > 0) held -= std::min<std::uint64_t>(held, layout.byte_skip);
    const std::string declared = "the header declares " + std::to_string(stored_bytes) +
                                 " bytes of " + layout.encoding + " voxel data, ";
    const std::string holds = std::to_string(held) + " bytes";
    if (layout.encoding == "raw" && held < stored_bytes)
        return "truncated: " + declared + "the file holds " + holds;
    if (layout.encoding == "gzip" && held < stored_bytes / kMaxDeflateRatio)
        return "truncated: " + declared + "more than gzip can inflate from the " + holds + " held";
    if (layout.encoding == "hex" && held / 2 < stored_bytes)
        return "truncated: " + declared + "the " + holds + " held spell at most " +
               std::to_string(held / 2);
    const std::uint64_t values = stored_bytes / std::max<std::size_t>(value_bytes, 1);
    if (layout.encoding == "ascii" && (held + 1) / 2 < values)
        return "truncated: " + declared + "the " + holds + " held spell at most " +
               std::to_string((held + 1) / 2) + " values, " + std::to_string(values) + " needed";
    return std::nullopt;
}

}  // namespace volpaint
