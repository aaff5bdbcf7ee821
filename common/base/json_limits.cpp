#include "common/base/json_limits.h"

#include <algorithm>

namespace volpaint {

int json_nesting_depth(std::string_view text, int stop_past) {
    int depth = 0, deepest = 0;
    bool in_string = false, escaped = false;
    for (const char c : text) {
        if (in_string) {
            if (escaped)
                escaped = false;
            else if (c == '\\')
                escaped = true;
            else if (c == '"')
                in_string = false;
        } else if (c == '"') {
            in_string = true;
        } else if (c == '[' || c == '{') {
            deepest = std::max(deepest, ++depth);
            if (deepest > stop_past) break;  // enough to refuse it
        } else if (c == ']' || c == '}') {
            --depth;
        }
    }
    return deepest;
}

int json_nesting_depth(std::span<const std::uint8_t> text, int stop_past) {
    return json_nesting_depth(
        std::string_view(reinterpret_cast<const char*>(text.data()), text.size()), stop_past);
}

std::string json_limit_violation(std::string_view text, std::size_t max_bytes) {
    if (text.size() > max_bytes)
        return "JSON of " + std::to_string(text.size()) + " bytes exceeds the limit of " +
               std::to_string(max_bytes);
    if (json_nesting_depth(text) > kMaxJsonDepth)
        return "JSON nests deeper than the limit of " + std::to_string(kMaxJsonDepth) + " levels";
    return "";
}

}  // namespace volpaint
