// libFuzzer target: arbitrary text as a volpaint-strokes/1 file through parse_strokes (JSON
// limits, every stroke's fields), then check_strokes against a 32^3 volume and, for a file that
// passes, painting it. Anything but a StrokeFile or a StrokeError (a crash, a sanitizer report,
// another exception) is a bug.
#include <cstddef>
#include <cstdint>
#include <string>

#include "common/paint/paint_layer.h"
#include "common/paint/strokes.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const std::string text(reinterpret_cast<const char*>(data), size);
    const volpaint::Dims dims{32, 32, 32};
    try {
        const volpaint::StrokeFile file = volpaint::parse_strokes(text, "fuzz-input");
        volpaint::check_strokes(file, dims, "fuzz-input");
        volpaint::PaintLayer layer(dims);
        layer.apply_all(file.strokes);
    } catch (const volpaint::StrokeError&) {
    }
    return 0;
}
