#pragma once
// The progress of a background job (trainer/window/background_job.h) as a small window over the
// slicers: what it does, a bar, the seconds so far and a Cancel button. The rest of the UI stays
// live beneath it.
#include <imgui.h>

namespace volpaint {

class BackgroundJob;

// Drawn at the foot of `area` (its top-left corner and size).
void draw_job_progress(BackgroundJob& job, ImVec2 area_min, ImVec2 area_size);

}  // namespace volpaint
