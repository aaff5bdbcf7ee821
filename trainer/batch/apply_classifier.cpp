#include "trainer/batch/apply_classifier.h"

#include <algorithm>
#include <cstdio>
#include <memory>
#include <stdexcept>

#include "common/session/session.h"
#include "common/session/weight_set_io.h"
#include "common/volume/in_memory_source.h"
#include "common/volume/memory_budget.h"
#include "common/volume/open_source.h"
#include "trainer/batch/exports.h"
#include "trainer/engine/engine.h"

namespace volpaint {

namespace {
// The weights as a session with no paint: the engine restored from it classifies and exports
// exactly as the session that trained them did.
Session session_of(const WeightFile& file, const Volume& volume) {
    Session s;
    s.dims = volume.dims();
    s.channels = volume.channels();
    s.spec = *file.spec;
    for (std::size_t i = 0; i < file.weight_sets.size(); ++i) {
        SessionMaterial m;
        m.id = file.weight_sets[i].material_id;
        if (i < file.styles.size()) m.style = file.styles[i];
        m.frozen = true;
        m.weights = file.weight_sets[i];
        s.materials.push_back(std::move(m));
    }
    return s;
}

void check_fits(const WeightFile& file, const ApplyOptions& o, int channels) {
    const std::string who = "--apply " + o.weights + " to " + o.volume + ": ";
    if (!file.spec)
        throw std::invalid_argument(who +
                                    "the weights file names no feature spec (write it with "
                                    "--export-weights, which records one)");
    if (file.weight_sets.empty()) throw std::invalid_argument(who + "the file holds no weights");
    if (file.spec->channels != channels)
        throw std::invalid_argument(who + "the classifier reads " +
                                    std::to_string(file.spec->channels) +
                                    "-channel volumes, this one has " + std::to_string(channels));
}

void write_exports(const ExportSource& source, const ApplyOptions& o) {
    if (!o.export_probability.empty()) export_probabilities(source, o.export_probability);
    if (!o.export_labels.empty()) export_labels(source, o.export_labels);
    if (!o.export_mesh.empty()) export_meshes(source, o.export_mesh);
}

// A volume whose voxels take more than the memory budget, read in place (a mapped file, HDF5
// chunks): classified and written a slab of planes at a time, never held whole.
void apply_streamed(const WeightFile& file, const ApplyOptions& o,
                    std::shared_ptr<const VoxelSource> voxels) {
    const SourceLayout& l = voxels->layout();
    if (file.spec->neighbours > 0 || file.spec->gradient) {
        const Dims d = l.dims();
        if (std::min({d.x, d.y, d.z}) < 2)
            throw std::invalid_argument("--apply " + o.weights + " to " + o.volume +
                                        ": the spec reads neighbours this volume is too thin for");
    }
    ExportSource source{
        .volume = nullptr, .voxels = std::move(voxels), .spec = *file.spec, .materials = {}};
    for (std::size_t i = 0; i < file.weight_sets.size(); ++i)
        source.materials.push_back(
            {.style = i < file.styles.size() ? file.styles[i] : MaterialStyle{},
             .weights = std::make_shared<const WeightSet>(file.weight_sets[i])});
    std::printf("applying %s (%zu material(s), %d inputs) to %s, %s, read in pieces (%s)\n",
                o.weights.c_str(), file.weight_sets.size(), file.spec->input_count(),
                o.volume.c_str(), to_string(l.dims()).c_str(), memory_budget_line(o.load).c_str());
    write_exports(source, o);
}
}  // namespace

void apply_classifier(const ApplyOptions& o) {
    if (o.export_probability.empty() && o.export_labels.empty() && o.export_mesh.empty())
        throw std::invalid_argument(
            "--apply needs --export-probability, --export-labels or --export-mesh");
    const WeightFile file = load_weights_json(o.weights);
    std::shared_ptr<const VoxelSource> voxels = open_source(o.volume, o.load);
    check_fits(file, o, voxels->layout().channels);
    std::shared_ptr<const Volume> volume;
    if (const auto* held = dynamic_cast<const InMemorySource*>(voxels.get())) {
        volume = held->shared_volume();
    } else {
        const SourceLayout& l = voxels->layout();
        const auto bytes = std::uint64_t(l.dims().count()) * voxel_bytes(l);
        if (bytes > memory_budget_of(o.load)) return apply_streamed(file, o, std::move(voxels));
        voxels.reset();
        volume = std::make_shared<const Volume>(load_volume(o.volume, o.load));
    }
    std::unique_ptr<Engine> engine;
    try {
        engine = Engine::restore(volume, session_of(file, *volume));
    } catch (const std::exception& e) {  // e.g. a spec whose neighbours the volume cannot hold
        throw std::invalid_argument("--apply " + o.weights + " to " + o.volume + ": " + e.what());
    }
    std::printf("applying %s (%zu material(s), %d inputs) to %s\n", o.weights.c_str(),
                file.weight_sets.size(), file.spec->input_count(), o.volume.c_str());
    write_exports(export_source(*engine), o);
}

}  // namespace volpaint
