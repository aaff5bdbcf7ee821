#include "trainer/window/display_path.h"

#include <cstdlib>
#include <string_view>

namespace volpaint {

namespace {

constexpr std::string_view kEllipsis = "...";

std::string with_tilde(const std::string& path, std::string home) {
    while (home.size() > 1 && home.back() == '/') home.pop_back();
    if (home.empty() || home == "/") return path;  // "/" as home would turn every path into "~"
    if (path == home) return "~";
    if (path.size() > home.size() && path.compare(0, home.size(), home) == 0 &&
        path[home.size()] == '/')
        return std::string("~").append(path, home.size());
    return path;
}

// Keeps about a third of the room for the start and the rest for the end, where the file's name
// is; the cut falls on a '/' when one is near, so no folder name is left half.
std::string elide_middle(const std::string& path, std::size_t max_chars) {
    if (path.size() <= max_chars || max_chars <= kEllipsis.size() + 2) return path;
    const std::size_t room = max_chars - kEllipsis.size();
    std::size_t head = room / 3, tail = room - head;
    const std::size_t slash = path.rfind('/', head);
    if (slash != std::string::npos && slash > 0 && slash + 4 >= head) head = slash + 1;
    const std::size_t tail_slash = path.find('/', path.size() - tail);
    if (tail_slash != std::string::npos && tail_slash < path.size() - tail + 4)
        tail = path.size() - tail_slash;
    return path.substr(0, head) + std::string(kEllipsis) + path.substr(path.size() - tail);
}

bool opens_word(char c) {
    return c == '\'' || c == '"' || c == '(' || c == '[';
}

bool closes_word(char c) {
    return c == '\'' || c == '"' || c == ')' || c == ']' || c == ':' || c == ',' || c == ';';
}

}  // namespace

std::string display_path(const std::string& path, const std::string& home, std::size_t max_chars) {
    return elide_middle(with_tilde(path, home), max_chars);
}

std::string shorten_paths(const std::string& text, const std::string& home,
                          std::size_t max_path_chars) {
    std::string out;
    std::size_t i = 0;
    while (i < text.size()) {
        if (text[i] == ' ') {
            out += text[i++];
            continue;
        }
        std::size_t end = text.find(' ', i);
        if (end == std::string::npos) end = text.size();
        std::size_t first = i, last = end;  // the word without the quotes around it
        while (first < last && opens_word(text[first])) ++first;
        while (last > first && closes_word(text[last - 1])) --last;
        out.append(text, i, first - i);
        const std::string word = text.substr(first, last - first);
        out += !word.empty() && word[0] == '/' ? display_path(word, home, max_path_chars) : word;
        out.append(text, last, end - last);
        i = end;
    }
    return out;
}

std::string home_folder() {
    const char* home = std::getenv("HOME");
    return home ? home : "";
}

}  // namespace volpaint
