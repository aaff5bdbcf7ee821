#include "common/paint/paint_limits.h"

#include <fstream>

#include "common/base/regular_file.h"
#include "common/paint/strokes.h"

namespace volpaint {

namespace {
[[noreturn]] void fail(const std::string& path, const std::string& reason) {
    throw StrokeError("strokes file '" + path + "': " + reason);
}
}  // namespace

std::string material_limit_reason() {
    return "at most " + std::to_string(kMaxMaterials) + " materials (a renderer bakes " +
           std::to_string(kMaxMaterials - 1) + " frozen ones and evaluates the live one)";
}

std::string read_stroke_text(const std::string& path) {
    // A FIFO would block the read, /dev/zero never end it.
    if (const auto why = not_a_regular_file(path)) fail(path, *why);
    std::ifstream in(path, std::ios::binary);
    if (!in) fail(path, "cannot open for reading");
    std::string text;
    char chunk[1 << 16];
    while (text.size() <= kMaxStrokeFileBytes && in.read(chunk, sizeof chunk).gcount() > 0)
        text.append(chunk, std::size_t(in.gcount()));
    if (in.bad()) fail(path, "read error");
    if (text.size() > kMaxStrokeFileBytes)  // read no further than a chunk past the limit
        fail(path, "larger than the limit of " + std::to_string(kMaxStrokeFileBytes) + " bytes");
    return text;
}

std::string painted_voxels_problem(std::int64_t painted) {
    if (painted <= kMaxPaintedVoxels) return "";
    return std::to_string(painted) + " painted voxels, more than the " +
           std::to_string(kMaxPaintedVoxels) + " training samples one material may have";
}

}  // namespace volpaint
