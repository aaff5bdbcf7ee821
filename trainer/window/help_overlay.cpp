#include "trainer/window/help_overlay.h"

#include <imgui.h>

namespace volpaint {

const std::vector<std::pair<std::string, std::string>>& trainer_controls() {
    static const std::vector<std::pair<std::string, std::string>> kControls = {
        {"left drag", "paint the chosen paint (material / not material)"},
        {"right drag", "erase"},
        {"[  ]", "brush smaller / larger"},
        {"wheel", "next / previous slice"},
        {"Ctrl + wheel", "zoom the slicer"},
        {"middle drag", "pan the slicer"},
        {"Shift + move", "put the crosshair (the other slices) under the cursor"},
        {"Alt + left drag", "grey window: right wider, up brighter (display only)"},
        {"Ctrl+Z / Ctrl+Y", "undo / redo a whole drag"},
        {"next (panel)", "jump to where the trainer suggests painting, near the material"},
        {"Ctrl+O", "open a volume (or drop a file or folder on the window)"},
        {"Ctrl+S / Ctrl+Shift+S", "save the session / save it as"},
        {"Ctrl+E", "export probability, labels and the slices shown"},
        {"Ctrl+Q", "quit (the session is saved)"},
        {"F1 or ?", "this help; Esc closes it"},
    };
    return kControls;
}

void draw_help_overlay(bool& open) {
    if (!open) return;
    const ImVec2 screen = ImGui::GetIO().DisplaySize;
    ImGui::SetNextWindowPos({screen.x * 0.5f, screen.y * 0.5f}, ImGuiCond_Always, {0.5f, 0.5f});
    ImGui::SetNextWindowBgAlpha(0.92f);
    if (ImGui::Begin("Keys and mouse", &open,
                     ImGuiWindowFlags_AlwaysAutoResize | ImGuiWindowFlags_NoCollapse |
                         ImGuiWindowFlags_NoSavedSettings)) {
        if (ImGui::BeginTable("controls", 2, ImGuiTableFlags_SizingFixedFit)) {
            for (const auto& [keys, action] : trainer_controls()) {
                ImGui::TableNextRow();
                ImGui::TableNextColumn();
                ImGui::TextUnformatted(keys.c_str());
                ImGui::TableNextColumn();
                ImGui::TextUnformatted(action.c_str());
            }
            ImGui::EndTable();
        }
    }
    ImGui::End();
}

}  // namespace volpaint
