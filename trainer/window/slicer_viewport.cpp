#include "trainer/window/slicer_viewport.h"

namespace volpaint {

ImVec2 pan_to_show(ImVec2 pan, ImVec2 point, const ScreenRect& pane, float margin) {
    if (pane.empty() || pane.holds(point, margin)) return pan;
    const ImVec2 centre{0.5f * (pane.min.x + pane.max.x), 0.5f * (pane.min.y + pane.max.y)};
    return {pan.x + centre.x - point.x, pan.y + centre.y - point.y};
}

ImVec2 carried_point(const ScreenRect& pane, ImVec2 p, ImVec2 other_min, float scale) {
    return {other_min.x + (p.x - pane.min.x) * scale, other_min.y + (p.y - pane.min.y) * scale};
}

ScreenRect same_field_of_view(const ScreenRect& pane, const ScreenRect& image, ImVec2 other_min,
                              float scale) {
    return {carried_point(pane, image.min, other_min, scale),
            carried_point(pane, image.max, other_min, scale)};
}

}  // namespace volpaint
