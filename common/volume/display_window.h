#pragma once
// The grey window slices are shown through: the values mapped to black and white. It changes
// what the user sees, never what the network is given. Automatic from the 0.5 and 99.5
// percentiles, so that one hot voxel (3071 in a CT-like int16 volume) does not turn the tissue
// black; or the file's own preset (DICOM's WindowCenter / WindowWidth) where it carries one; then
// window (width) and level (centre) as radiology viewers let a drag change them.
#include <cstdint>

#include "common/volume/volume.h"

namespace volpaint {

struct DisplayWindow {
    float lo = 0, hi = 1;
    float level() const { return 0.5f * (lo + hi); }
    float width() const { return hi - lo; }
    static DisplayWindow from_level_width(float level, float width);
};

// The 0.5 and 99.5 percentiles of the finite values of channel 0 (of every channel for colour
// volumes), over at most about 4 million voxels taken evenly; min and max where those coincide.
DisplayWindow auto_window(const Volume& volume);

// The window a volume opens with: the file's own (a DICOM's WindowCenter / WindowWidth, as its
// scanner or reader chose it) where it has one, else auto_window.
DisplayWindow initial_window(const Volume& volume);

// A drag of (dx, dy) pixels: right widens the window, up raises the level, each by `range`
// (the volume's value range) per `pixels_per_range` pixels. The width stays positive.
DisplayWindow dragged(DisplayWindow w, float dx, float dy, float range,
                      float pixels_per_range = 500.0f);

}  // namespace volpaint
