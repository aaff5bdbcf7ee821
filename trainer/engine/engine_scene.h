#pragma once
// The scene a renderer needs beside the weights, as the engine stands: its spec and its
// materials (style, frozen or live, network shape). The weight server sends it; the 3-D pane
// builds its render scene from it in the same process.
#include "protocol/scene.h"

namespace volpaint {

class Engine;

// `volume`: how the scene names the volume (the pane, which shares the engine's, leaves it empty).
protocol::Scene engine_scene(const Engine& engine, const protocol::VolumeIdentity& volume = {});

}  // namespace volpaint
