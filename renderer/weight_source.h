#pragma once
// Where the renderer's newest weights come from, asked once per frame and never blocking: a saved
// weight file here; the trainer's protocol client plugs in through the same interface.
#include <memory>
#include <string>
#include <vector>

#include "common/learning/weight_set.h"
#include "renderer/render_scene.h"

namespace volpaint {

class WeightSource {
  public:
    virtual ~WeightSource() = default;
    // The newest weight set known for each material (the renderer ignores versions it has).
    virtual std::vector<WeightSet> poll() = 0;
    // A scene newer than the last one returned, or null: regenerates the shader.
    virtual std::shared_ptr<const RenderScene> poll_scene() { return nullptr; }
    // One short line for the overlay: "file w.json", "connected 127.0.0.1:7000", "unreachable".
    virtual std::string state() const = 0;
    // Something the log should say once, e.g. why the trainer's connection was dropped; "" if none.
    virtual std::string take_event() { return {}; }
};

// Weight sets given in code (e.g. a --band network), served every frame.
class FixedWeightSource final : public WeightSource {
  public:
    FixedWeightSource(std::vector<WeightSet> weight_sets, std::string state)
        : weight_sets_(std::move(weight_sets)), state_(std::move(state)) {}
    std::vector<WeightSet> poll() override { return weight_sets_; }
    std::string state() const override { return state_; }

  private:
    std::vector<WeightSet> weight_sets_;
    std::string state_;
};

// The weight sets of a volpaint-weights/1 file, loaded once (load errors name the file).
class FileWeightSource final : public WeightSource {
  public:
    explicit FileWeightSource(const std::string& path);
    std::vector<WeightSet> poll() override { return weight_sets_; }
    std::string state() const override { return "file " + path_; }
    const std::vector<WeightSet>& weight_sets() const { return weight_sets_; }

  private:
    std::string path_;
    std::vector<WeightSet> weight_sets_;
};

}  // namespace volpaint
