#include "common/volume/metaimage_data.h"

#include <algorithm>
#include <cctype>
#include <charconv>

#include "common/base/volume_error.h"
#include "common/volume/data_file_reference.h"
#include "common/volume/header_words.h"

namespace volpaint {

namespace {

// MetaIO copies names into 1024- and 2048-byte buffers with strcpy and sprintf.
constexpr std::size_t kMaxName = 1000;

// A header line "Key = value" (MetaIO also takes ':'), or nothing when the line has neither.
struct Field {
    std::string_view key, value;
};
std::optional<Field> field_of(std::string_view line) {
    const std::size_t at = line.find_first_of("=:");
    if (at == std::string_view::npos) return std::nullopt;
    return Field{trimmed_text(line.substr(0, at)), trimmed_text(line.substr(at + 1))};
}

std::int64_t product(std::span<const std::int64_t> dims) {
    std::int64_t n = 1;
    for (std::int64_t d : dims) n *= d;  // dims passed ITK's memory check: no overflow
    return n;
}

std::int64_t integer_word(std::string_view word, const std::string& name, const char* what) {
    std::int64_t value = 0;
    const auto [end, error] = std::from_chars(word.data(), word.data() + word.size(), value);
    if (error != std::errc{} || end != word.data() + word.size() || value < -(1 << 30) ||
        value > (1 << 30))
        throw VolumeError(name, std::string("ElementDataFile pattern: the ") + what +
                                    " must be an integer, got '" + std::string(word) + "'");
    return value;
}

void check_name_length(std::string_view file, const std::string& name) {
    if (file.size() > kMaxName)
        throw VolumeError(name, "a data file name of " + std::to_string(file.size()) +
                                    " characters (at most " + std::to_string(kMaxName) + ")");
}

// MetaIO's pattern rules: "FORMAT [MIN [MAX [STEP]]]", the numbers defaulting to 1, MIN + slices
// - 1 and (MAX - MIN) / slices; a name with spaces takes the last three words as the numbers.
std::vector<std::string> pattern_files(std::string_view value, std::int64_t slices,
                                       const std::string& name) {
    std::vector<std::string_view> words = words_of(value);
    std::string format(words.front());
    std::int64_t first = 1, last = slices, step = 1;
    if (words.size() >= 5) {
        format = std::string(value.substr(0, words[words.size() - 3].data() - value.data()));
        format = std::string(trimmed_text(format));
        words = {words.front(), words[words.size() - 3], words[words.size() - 2], words.back()};
    }
    if (words.size() >= 2) {
        first = integer_word(words[1], name, "first number");
        last = first + slices - 1;
    }
    if (words.size() >= 3) {
        last = integer_word(words[2], name, "last number");
        step = (last - first) / slices;
    }
    if (words.size() >= 4) step = integer_word(words[3], name, "step");
    if (step <= 0)
        throw VolumeError(name, "ElementDataFile pattern '" + std::string(value) +
                                    "': the step from " + std::to_string(first) + " to " +
                                    std::to_string(last) + " is " + std::to_string(step) +
                                    "; it must be positive");
    if (1 + (last - first) / step > slices) last = (slices - 1) * step + first;
    std::vector<std::string> files;
    for (std::int64_t i = first; i <= last; i += step) {
        files.push_back(numbered_name(format, i, name));
        check_name_length(files.back(), name);
    }
    if (static_cast<std::int64_t>(files.size()) != slices)
        throw VolumeError(name, "ElementDataFile pattern '" + std::string(value) + "' names " +
                                    std::to_string(files.size()) + " files for " +
                                    std::to_string(slices) + " slices");
    return files;
}

// MetaIO's LIST: "LIST [N]" (each file holds N dimensions, default all but the last), then one
// name per line, trailing spaces dropped; every name must end with a line end.
void read_list(MetaImageData& data, std::string_view value, std::string_view rest,
               std::span<const std::int64_t> dims, const std::string& name) {
    const auto words = words_of(value);
    const auto rank = static_cast<std::int64_t>(dims.size());
    std::int64_t file_rank = rank - 1;
    if (words.size() > 1) {
        double given = 0;
        std::from_chars(words[1].data(), words[1].data() + words[1].size(), given);
        file_rank = static_cast<std::int64_t>(given);
        if (file_rank <= 0 || file_rank > rank) file_rank = rank - 1;
    }
    data.voxels_per_file = product(dims.first(static_cast<std::size_t>(file_rank)));
    const std::int64_t count = product(dims.subspan(static_cast<std::size_t>(file_rank)));
    if (count > kMaxDataFiles)
        throw VolumeError(name, "ElementDataFile LIST of " + std::to_string(count) + " files");
    while (static_cast<std::int64_t>(data.files.size()) < count && !rest.empty()) {
        const std::size_t end = rest.find('\n');
        const std::string_view line = trimmed_text(rest.substr(0, end));
        rest = end == std::string_view::npos ? std::string_view{} : rest.substr(end + 1);
        if (line.empty())
            throw VolumeError(name, "ElementDataFile LIST: the name of slice " +
                                        std::to_string(data.files.size()) + " is an empty line");
        // MetaIO drops a name that ends the file without a line end, and leaves that slice as
        // the allocator gave it.
        if (end == std::string_view::npos)
            throw VolumeError(name,
                              "ElementDataFile LIST: the name of slice " +
                                  std::to_string(data.files.size()) +
                                  " ends the file without a line end, so MetaIO would skip it");
        check_name_length(line, name);
        data.files.emplace_back(line);
    }
    if (static_cast<std::int64_t>(data.files.size()) < count)
        throw VolumeError(name, "ElementDataFile LIST names " + std::to_string(data.files.size()) +
                                    " files; the dimensions need " + std::to_string(count));
}

void read_source(MetaImageData& data, std::string_view value, std::string_view rest,
                 std::span<const std::int64_t> dims, const std::string& name) {
    data.voxels_per_file = product(dims);
    if (value == "LOCAL" || value == "Local" || value == "local") return;
    if (value.starts_with("LIST")) {
        data.kind = MetaImageData::Kind::List;
        return read_list(data, value, rest, dims, name);
    }
    check_name_length(value, name);
    if (value.find('%') != std::string_view::npos) {
        data.kind = MetaImageData::Kind::Pattern;
        data.voxels_per_file = product(dims.first(dims.size() - 1));
        data.files = pattern_files(value, dims.back(), name);
        return;
    }
    data.kind = MetaImageData::Kind::File;
    data.files = {std::string(value)};
}

bool is_true(std::string_view value) {
    return !value.empty() && (value[0] == 'T' || value[0] == 't' || value[0] == '1');
}

}  // namespace

MetaImageData parse_metaimage_data(std::string_view header, std::span<const std::int64_t> dims,
                                   const std::string& name) {
    if (dims.empty()) throw VolumeError(name, "no dimensions");
    MetaImageData data;
    std::size_t at = 0;
    while (at < header.size()) {
        const std::size_t end = std::min(header.find('\n', at), header.size());
        const auto field = field_of(header.substr(at, end - at));
        at = std::min(end + 1, header.size());
        if (!field) continue;
        if (field->key == "CompressedData") data.compressed = is_true(field->value);
        if (field->key == "CompressedDataSize") {
            std::uint64_t size = 0;
            const auto [stop, error] = std::from_chars(
                field->value.data(), field->value.data() + field->value.size(), size);
            if (error == std::errc{} && stop == field->value.data() + field->value.size() &&
                size > 0)
                data.compressed_size = size;
        }
        if (field->key == "ElementDataFile") {
            data.data_offset = at;
            read_source(data, field->value, header.substr(at), dims, name);
            return data;
        }
    }
    throw VolumeError(name, "no ElementDataFile line in the header");
}

}  // namespace volpaint
