#include "trainer/window/job_progress_window.h"

#include <algorithm>
#include <cstdio>

#include "trainer/window/background_job.h"

namespace volpaint {

void draw_job_progress(BackgroundJob& job, ImVec2 area_min, ImVec2 area_size) {
    const float width = std::min(area_size.x - 20, 34 * ImGui::GetFontSize());
    ImGui::SetNextWindowPos({area_min.x + 0.5f * area_size.x, area_min.y + area_size.y - 30},
                            ImGuiCond_Always, {0.5f, 1.0f});
    ImGui::SetNextWindowSize({width, 0});
    ImGui::SetNextWindowBgAlpha(0.92f);
    ImGui::Begin("job", nullptr,
                 ImGuiWindowFlags_NoTitleBar | ImGuiWindowFlags_NoResize | ImGuiWindowFlags_NoMove |
                     ImGuiWindowFlags_NoSavedSettings | ImGuiWindowFlags_NoFocusOnAppearing);
    const JobProgress::Snapshot p = job.progress();
    ImGui::Text("%s", job.title().c_str());
    ImGui::TextDisabled("%s", p.step.c_str());
    char overlay[48];
    std::snprintf(overlay, sizeof overlay, "%.0f %%  (%.1f s)", 100 * p.fraction, job.seconds());
    ImGui::ProgressBar(static_cast<float>(p.fraction), {-1, 0}, overlay);
    ImGui::BeginDisabled(job.cancelling());
    if (ImGui::Button(job.cancelling() ? "cancelling..." : "cancel")) job.cancel();
    ImGui::EndDisabled();
    ImGui::SameLine();
    ImGui::TextDisabled("painting goes on meanwhile");
    ImGui::End();
}

}  // namespace volpaint
