#pragma once
// Access-token comparison whose time does not depend on where the strings differ, so a peer
// cannot find a token byte by byte by timing refusals.
#include <string_view>

namespace volpaint::protocol {

bool tokens_equal(std::string_view expected, std::string_view presented);

}  // namespace volpaint::protocol
