#include "protocol/token.h"

#include <openssl/crypto.h>

namespace volpaint::protocol {

bool tokens_equal(std::string_view expected, std::string_view presented) {
    // Only the length leaks: a different length is refused at once, equal lengths are compared
    // in time that depends on the length alone.
    if (expected.size() != presented.size()) return false;
    return CRYPTO_memcmp(expected.data(), presented.data(), expected.size()) == 0;
}

}  // namespace volpaint::protocol
