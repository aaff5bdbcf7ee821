#pragma once
// The colours new materials get: ColorBrewer's qualitative Set1 (its grey left out, which would
// vanish on a grey scan), its pink first because pink is the material end of the paper's colour
// bar and the trainer's first material has always been pink. A fixed list rather than random
// hues, so the same session looks the same every time and neighbouring structures never get
// two shades of one colour.
#include <array>
#include <span>

namespace volpaint {

using Rgb = std::array<float, 3>;  // 0..1, as MaterialStyle::colour

// The palette in the order materials take it.
std::span<const Rgb> material_palette();

// The first palette colour that no colour in `used` is close to (a user's own pick near a
// palette colour counts as that colour); once all are taken, the least used, earliest first.
Rgb next_material_colour(std::span<const Rgb> used);

}  // namespace volpaint
