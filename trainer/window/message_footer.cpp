#include "trainer/window/message_footer.h"

#include "trainer/window/display_path.h"

namespace volpaint {

namespace {

constexpr std::size_t kPathChars = 48;  // a path's room in the line, about half the panel

// The longest start of `text` that fits `width` pixels with "..." after it.
std::string fitted(const std::string& text, float width) {
    if (ImGui::CalcTextSize(text.c_str()).x <= width) return text;
    std::string line = text;
    while (!line.empty() && ImGui::CalcTextSize((line + "...").c_str()).x > width) line.pop_back();
    return line + "...";
}

}  // namespace

float message_footer_height() {
    return ImGui::GetTextLineHeight() + 2 * ImGui::GetStyle().WindowPadding.y;
}

void draw_message_footer(const std::string& message, ImVec2 origin, float width) {
    ImGui::SetNextWindowPos(origin);
    ImGui::SetNextWindowSize({width, message_footer_height()});
    ImGui::Begin("message", nullptr,
                 ImGuiWindowFlags_NoTitleBar | ImGuiWindowFlags_NoResize | ImGuiWindowFlags_NoMove |
                     ImGuiWindowFlags_NoScrollbar | ImGuiWindowFlags_NoScrollWithMouse |
                     ImGuiWindowFlags_NoFocusOnAppearing | ImGuiWindowFlags_NoSavedSettings);
    if (!message.empty()) {
        const std::string home = home_folder();
        const float room = ImGui::GetContentRegionAvail().x;
        ImGui::PushStyleColor(ImGuiCol_Text, ImVec4{1.0f, 0.9f, 0.6f, 1});
        ImGui::TextUnformatted(fitted(shorten_paths(message, home, kPathChars), room).c_str());
        ImGui::PopStyleColor();
        if (ImGui::IsWindowHovered()) {
            ImGui::BeginTooltip();
            ImGui::PushTextWrapPos(ImGui::GetFontSize() * 40);
            ImGui::TextUnformatted(shorten_paths(message, home, std::string::npos).c_str());
            ImGui::PopTextWrapPos();
            ImGui::EndTooltip();
        }
    }
    ImGui::End();
}

}  // namespace volpaint
