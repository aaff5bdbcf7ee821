#include "renderer/view_controls.h"

#include <cmath>

#include <glm/geometric.hpp>

namespace volpaint {

namespace {

// A plane through the centre facing the camera: it cuts away the near half and opens the
// volume towards the viewer, the most useful plane for someone who gave no --cut.
CutPlane plane_facing(const OrbitCamera& camera) {
    const glm::vec3 eye = camera.eye();
    const glm::vec3 level(eye.x, eye.y, 0.0f);
    const float length = glm::length(level);
    return CutPlane{.normal = length > 1e-6f ? level / length : glm::vec3(1, 0, 0), .offset = 0};
}

void move_cut(ViewState& view, std::size_t index, float by) {
    if (index == 0 && view.cuts.empty()) view.cuts.push_back(plane_facing(view.camera));
    if (index >= view.cuts.size()) return;
    view.cuts_on = true;  // a plane being moved should be seen moving
    view.cuts[index].offset += by;
}

void toggle_cuts(ViewState& view) {
    if (view.cuts.empty()) {
        view.cuts.push_back(plane_facing(view.camera));
        view.cuts_on = true;
        return;
    }
    view.cuts_on = !view.cuts_on;
}

void apply_key(ViewKey key, const OrbitCamera& home, ViewState& view) {
    switch (key) {
        case ViewKey::ResetView:
            view.camera = home;
            break;
        case ViewKey::ToggleCuts:
            toggle_cuts(view);
            break;
        case ViewKey::ZoomIn:
            view.camera.apply(InputDelta{.scroll = 1});
            break;
        case ViewKey::ZoomOut:
            view.camera.apply(InputDelta{.scroll = -1});
            break;
        case ViewKey::ToggleHelp:
            view.help = !view.help;
            break;
        case ViewKey::Quit:
            view.quit = true;
            break;
        case ViewKey::FirstCutForward:
            move_cut(view, 0, kCutKeyStep);
            break;
        case ViewKey::FirstCutBack:
            move_cut(view, 0, -kCutKeyStep);
            break;
        case ViewKey::SecondCutForward:
            move_cut(view, 1, kCutKeyStep);
            break;
        case ViewKey::SecondCutBack:
            move_cut(view, 1, -kCutKeyStep);
            break;
    }
}

}  // namespace

void apply_input(const InputDelta& input, const OrbitCamera& home, ViewState& view) {
    view.camera.apply(input);
    if (input.cut_drag != 0) move_cut(view, 0, kCutDragStep * float(input.cut_drag));
    for (ViewKey key : input.keys) apply_key(key, home, view);
}

bool moves_view(const InputDelta& input) {
    if (input.drag_x != 0 || input.drag_y != 0 || input.cut_drag != 0 || input.scroll != 0)
        return true;
    for (ViewKey key : input.keys)
        if (key != ViewKey::ToggleHelp && key != ViewKey::Quit) return true;
    return false;
}

std::vector<CutPlane> active_cuts(const ViewState& view) {
    return view.cuts_on ? view.cuts : std::vector<CutPlane>{};
}

std::vector<std::string> help_lines() {
    return {"left-drag\torbit",
            "wheel  + -\tzoom",
            "r\treset the view",
            "c\tcut planes on / off",
            "\t(none given: one facing you)",
            "[ ]\tmove the first cut plane",
            "right-drag\tmove it with the mouse",
            "{ }\tmove the second cut plane",
            "h  F1\tthis help",
            "Esc\tquit"};
}

}  // namespace volpaint
