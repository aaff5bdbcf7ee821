#pragma once
// Where a slicer's picture lies on the screen, as arithmetic alone (no drawing): the pan that
// brings a point (the suggested spot's ring) into a zoomed pane, and the classified pane's
// picture placed to show the very field of view of the slice pane beside it.
#include <imgui.h>

namespace volpaint {

struct ScreenRect {
    ImVec2 min{0, 0}, max{0, 0};
    float width() const { return max.x - min.x; }
    float height() const { return max.y - min.y; }
    bool empty() const { return width() <= 0 || height() <= 0; }
    // Inside, with `margin` pixels to spare on every side.
    bool holds(ImVec2 p, float margin = 0) const {
        return p.x >= min.x + margin && p.x <= max.x - margin && p.y >= min.y + margin &&
               p.y <= max.y - margin;
    }
};

// The pan that shows screen point `point` inside `pane` with `margin` pixels to spare: `pan`
// itself when the point is there already (the view does not jump needlessly), otherwise the pan
// moved by what centres the point in the pane. Only the pan changes, never the zoom.
ImVec2 pan_to_show(ImVec2 pan, ImVec2 point, const ScreenRect& pane, float margin);

// Screen point `p` of `pane` carried onto a pane of its shape `scale` times its size with its
// top-left corner at `other_min`.
ImVec2 carried_point(const ScreenRect& pane, ImVec2 p, ImVec2 other_min, float scale);

// `image` as the slice pane `pane` shows it, carried onto a pane of the same shape `scale` times
// its size with its top-left corner at `other_min`: the returned rectangle is where the other
// pane draws its picture so that it shows exactly the slice pane's part of the slice.
ScreenRect same_field_of_view(const ScreenRect& pane, const ScreenRect& image, ImVec2 other_min,
                              float scale);

}  // namespace volpaint
