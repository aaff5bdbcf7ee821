#include "common/volume/spacing_text.h"

#include <sstream>
#include <stdexcept>

namespace volpaint {

Spacing parse_spacing(const std::string& text) {
    float x = 0, y = 0, z = 0;
    char comma1 = 0, comma2 = 0;
    std::istringstream in(text);
    if (!(in >> x >> comma1 >> y >> comma2 >> z) || comma1 != ',' || comma2 != ',' || !in.eof() ||
        !(x > 0 && y > 0 && z > 0))
        throw std::invalid_argument("--spacing " + text +
                                    ": expected three positive numbers X,Y,Z");
    return {x, y, z};
}

}  // namespace volpaint
