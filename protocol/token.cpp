#include "protocol/token.h"

#include <cstddef>

namespace volpaint::protocol {

bool tokens_equal(std::string_view expected, std::string_view presented) {
    // Touch every byte of the longer string whatever the contents; only the length leaks.
    const std::size_t n = expected.size() > presented.size() ? expected.size() : presented.size();
    volatile unsigned char diff = expected.size() == presented.size() ? 0 : 1;
    for (std::size_t i = 0; i < n; ++i) {
        const unsigned char a = i < expected.size() ? expected[i] : 0;
        const unsigned char b = i < presented.size() ? presented[i] : 0;
        diff = diff | (a ^ b);
    }
    return diff == 0;
}

}  // namespace volpaint::protocol
