#include "common/volume/header_words.h"

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <fstream>

namespace volpaint {

std::string header_prefix(const std::string& path, std::uint64_t max_bytes) {
    std::error_code error;
    const std::uintmax_t size = std::filesystem::file_size(path, error);
    std::string text(
        static_cast<std::size_t>(error ? 0 : std::min<std::uintmax_t>(size, max_bytes)), '\0');
    std::ifstream in(path, std::ios::binary);
    in.read(text.data(), static_cast<std::streamsize>(text.size()));
    text.resize(static_cast<std::size_t>(in.gcount()));
    if (!error && text.size() < size) text.resize(text.rfind('\n') + 1);  // npos + 1: empty
    return text;
}

std::string_view trimmed_text(std::string_view text) {
    while (!text.empty() && std::isspace(static_cast<unsigned char>(text.front())))
        text.remove_prefix(1);
    while (!text.empty() && (std::isspace(static_cast<unsigned char>(text.back())) ||
                             !std::isprint(static_cast<unsigned char>(text.back()))))
        text.remove_suffix(1);
    return text;
}

std::vector<std::string_view> words_of(std::string_view text) {
    std::vector<std::string_view> words;
    std::size_t at = 0;
    while (at < text.size()) {
        while (at < text.size() && std::isspace(static_cast<unsigned char>(text[at]))) ++at;
        const std::size_t start = at;
        while (at < text.size() && !std::isspace(static_cast<unsigned char>(text[at]))) ++at;
        if (at > start) words.push_back(text.substr(start, at - start));
    }
    return words;
}

}  // namespace volpaint
