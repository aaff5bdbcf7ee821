// volpaint-renderer: ray casts a volume with the newest classification network in the fragment
// shader, in a window (GLFW) or off-screen (OSMesa or EGL).
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <iostream>
#include <memory>
#include <thread>

#include "common/session/weight_set_io.h"
#include "common/volume/memory_budget.h"
#include "common/volume/phantom.h"
#include "common/volume/volume_io.h"
#include "renderer/band_network.h"
#include "renderer/cli_options.h"
#include "renderer/egl_context.h"
#include "renderer/frame_loop.h"
#include "renderer/glfw_context.h"
#include "renderer/osmesa_context.h"
#include "renderer/scene_builder.h"
#include "renderer/shader_generator.h"
#include "renderer/trainer_weight_source.h"

namespace {
using namespace volpaint;

std::shared_ptr<const Volume> load_input_volume(const CliOptions& o) {
    if (!o.volume_path.empty()) return std::make_shared<Volume>(load_volume(o.volume_path, o.load));
    return std::make_shared<Volume>(make_head_phantom(o.phantom_size, 7).volume);
}

std::unique_ptr<GlContext> make_context(const CliOptions& o) {
    switch (resolve_context(o.context, o.offscreen, std::getenv("DISPLAY"))) {
        case ContextKind::Egl:
            return std::make_unique<EglContext>(o.width, o.height);
        case ContextKind::Glfw:
            return std::make_unique<GlfwContext>(o.width, o.height, "volpaint");
        default:
            return std::make_unique<OsMesaContext>(o.width, o.height);
    }
}

// The renderer's settings from the command line, and the texture budget in the log.
void set_up(VolumeRenderer& renderer, const CliOptions& o) {
    renderer.set_texture_budget(o.texture_budget_mib);
    std::cerr << "volpaint-renderer: texture budget " << mebibytes(renderer.texture_budget().bytes)
              << " (" << renderer.texture_budget().source << ")\n";
    renderer.set_ramp_override(o.ramp);
    renderer.set_live_path(o.live_path);
    renderer.set_brick_mode(o.bricks);
}

FrameLoopOptions loop_options(const CliOptions& o, const GlContext& context) {
    FrameLoopOptions loop;
    loop.frames = o.frames;
    // Off-screen there is no window to close: one frame unless told otherwise.
    if (loop.frames < 0 && context.offscreen()) loop.frames = 1;
    loop.out_prefix = o.out_prefix;
    loop.frame_interval_ms = o.frame_interval_ms;
    loop.camera = o.camera;
    loop.settings = o.settings;
    loop.overlay = o.overlay || !context.offscreen();
    loop.help_hint = !context.offscreen();
    loop.turn_deg = o.turn_deg;
    return loop;
}

// Off-screen runs against a trainer wait (polling, never blocking) for its first scene; false when
// none came (unreachable, or refused: the state and the last error say why). A failed volume
// fetch ends the wait at once: no scene can follow it. Sets `arrived` to when the scene came.
bool wait_for_scene(TrainerWeightSource& source, VolumeRenderer& renderer, double seconds,
                    std::optional<std::chrono::steady_clock::time_point>& arrived) {
    const auto until = std::chrono::steady_clock::now() + std::chrono::duration<double>(seconds);
    while (!renderer.has_scene() && std::chrono::steady_clock::now() < until) {
        if (const std::string event = source.take_event(); !event.empty())
            std::cerr << "volpaint-renderer: " << event << "\n";
        if (const std::string why = source.failure(); !why.empty()) {
            std::cerr << "volpaint-renderer: no scene: " << why << "\n";
            return false;
        }
        const auto asked = std::chrono::steady_clock::now();
        if (auto scene = source.poll_scene()) {
            arrived = asked;
            renderer.set_scene(*scene);
        }
        for (const WeightSet& w : source.poll()) renderer.update_weights(w);
        std::this_thread::sleep_for(std::chrono::milliseconds(20));
    }
    if (!renderer.has_scene())
        std::cerr << "volpaint-renderer: no scene from the trainer after " << seconds
                  << " s: " << source.state() << "\n";
    return renderer.has_scene();
}

// The weights and looks the trainer served last, as a file `--weights` renders identically.
void save_served_weights(const std::string& path, const TrainerWeightSource& source) {
    const auto& client = source.client();
    if (!client.scene()) throw std::runtime_error(path + ": no scene was served, nothing to save");
    std::vector<MaterialStyle> styles;
    for (const WeightSet& w : client.weights())
        for (const auto& m : client.scene()->materials)
            if (m.id == w.material_id) styles.push_back(m.style);
    save_weights_json(path, client.weights(), client.scene()->spec, styles);
}

int run_connected(const CliOptions& o) {
    protocol::ClientOptions client;
    client.server = protocol::parse_host_port(o.connect);
    client.token = o.token;
    client.tls = o.tls;
    std::shared_ptr<const Volume> local;
    if (!o.volume_path.empty())
        local = std::make_shared<Volume>(load_volume(o.volume_path, o.load));
    TrainerWeightSource source(client, local);
    auto context = make_context(o);
    std::cerr << "volpaint-renderer: " << context->describe() << "\n";
    std::cerr << "volpaint-renderer: " << memory_budget_line(o.load) << "\n";
    VolumeRenderer renderer(*context);
    set_up(renderer, o);
    source.set_uniform_vectors(renderer.fragment_uniform_vectors());
    source.set_brick_rule(o.bricks, renderer.texture_budget().bytes, renderer.texture_size_limit());
    FrameLoopOptions loop = loop_options(o, *context);
    if (context->offscreen() && !wait_for_scene(source, renderer, o.wait_s, loop.volume_arrived))
        return 1;
    run_frame_loop(*context, renderer, source, loop, std::cout);
    if (!o.save_weights_path.empty()) save_served_weights(o.save_weights_path, source);
    return 0;
}

int run(const CliOptions& o) {
    if (!o.connect.empty()) return run_connected(o);
    auto volume = load_input_volume(o);
    const auto volume_arrived = std::chrono::steady_clock::now();
    FeatureSpec spec =
        volume->channels() == 1 ? FeatureSpec::paper_scalar() : FeatureSpec::paper_rgb(6);
    std::vector<WeightSet> weights;
    std::vector<MaterialStyle> styles;
    std::string state = "no weights (1-D transfer function)";
    if (!o.weights_path.empty()) {
        WeightFile file = load_weights_json(o.weights_path);
        if (file.spec) spec = *file.spec;
        weights = std::move(file.weight_sets);
        styles = std::move(file.styles);
        state = "file " + o.weights_path;
    } else if (o.band_network) {
        weights.push_back(make_band_network(spec, o.band_lo, o.band_hi, o.band_hidden));
        state = "band network";
    }
    if (!o.save_weights_path.empty()) save_weights_json(o.save_weights_path, weights, spec, styles);
    RenderScene scene =
        weights.empty() ? make_transfer_function_scene(volume)
                        : make_weight_scene(
                              volume, spec, weights,
                              o.freeze_all ? LiveChoice::AllFrozen : LiveChoice::LastLive, styles);
    scene.shading = o.shading;
    if (o.print_shader) {
        std::cout << generate_fragment_shader(ShaderLayout::of(scene), ShaderMode::RayCast);
        return 0;
    }
    auto context = make_context(o);
    std::cerr << "volpaint-renderer: " << context->describe() << "\n";
    std::cerr << "volpaint-renderer: " << memory_budget_line(o.load) << "\n";
    VolumeRenderer renderer(*context);
    set_up(renderer, o);
    renderer.set_scene(scene);
    FixedWeightSource source(weights, state);
    FrameLoopOptions loop = loop_options(o, *context);
    loop.volume_arrived = volume_arrived;
    run_frame_loop(*context, renderer, source, loop, std::cout);
    return 0;
}
}  // namespace

int main(int argc, char** argv) {
    // Scripts read stdout and stderr from one file: line buffering keeps them in order.
    std::setvbuf(stdout, nullptr, _IOLBF, 0);
    try {
        const CliOptions o = parse_cli(std::vector<std::string>(argv + 1, argv + argc));
        if (o.help) return 0;
        return run(o);
    } catch (const std::exception& e) {
        std::cerr << "volpaint-renderer: " << e.what() << "\n";
        return 1;
    }
}
