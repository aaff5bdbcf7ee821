// TrainerApp's "Serve to renderers" toggle and what it shows while on (serve_control.h).
#include <cstdio>

#include "trainer/window/trainer_app.h"

namespace volpaint {

void TrainerApp::server_panel() {
    bool on = serve_.serving();
    const bool clicked = ImGui::Checkbox("Serve to renderers", &on);
    const ImVec2 lo = ImGui::GetItemRectMin(), hi = ImGui::GetItemRectMax();
    probes_.print_widget("serve_toggle", {0.5f * (lo.x + hi.x), 0.5f * (lo.y + hi.y)});
    if (clicked) on ? start_serving() : stop_serving();
    if (!serve_.serving()) {
        if (serve_.refusal().empty()) {
            ImGui::TextDisabled("off: no renderer can connect");
        } else {  // under the toggle too: the footer's one line cuts it short
            ImGui::PushStyleColor(ImGuiCol_Text, ImVec4{1.0f, 0.6f, 0.4f, 1});
            ImGui::TextWrapped("off: %s", serve_.refusal().c_str());
            ImGui::PopStyleColor();
        }
        return;
    }
    const ServeInfo info = serve_.info();
    ImGui::TextWrapped("%s", info.status.c_str());
    if (!info.token.empty()) ImGui::TextWrapped("token: %s", info.token.c_str());
    if (!info.tls_fingerprint.empty())
        ImGui::TextWrapped("TLS fingerprint %s", info.tls_fingerprint.c_str());
    ImGui::TextUnformatted("on the render PC:");
    ImGui::SameLine();
    if (ImGui::SmallButton("copy")) ImGui::SetClipboardText(info.renderer_command.c_str());
    ImGui::TextWrapped("%s", info.renderer_command.c_str());
}

// Also on stdout, for scripts and the terminal.
void TrainerApp::serve_or_throw() {
    serve_.start(*engine_);
    const ServeInfo info = serve_.info();
    message_ = "serving on " + info.address;
    std::printf("serving on %s: %s\n", info.address.c_str(), info.renderer_command.c_str());
}

// A refusal (the port in use, an unreadable token file) leaves the toggle off and says why.
void TrainerApp::start_serving() {
    try {
        serve_or_throw();
    } catch (const std::exception& e) {
        message_ = std::string("not serving: ") + e.what();
        std::fprintf(stderr, "volpaint-trainer: %s\n", message_.c_str());
    }
}

void TrainerApp::stop_serving() {
    serve_.stop();
    message_ = "stopped serving: renderers are disconnected";
    std::printf("stopped serving\n");
}

}  // namespace volpaint
