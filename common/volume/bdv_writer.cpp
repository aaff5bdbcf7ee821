#include "common/volume/bdv_writer.h"

#include <algorithm>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <functional>
#include <optional>
#include <sstream>

#include "common/base/volume_error.h"
#include "common/volume/bdv_xml.h"
#include "common/volume/brick_grid.h"
#include "common/volume/chunk_row_reader.h"
#include "common/volume/hdf5_file.h"
#include "common/volume/pyramid.h"

namespace volpaint {

namespace {

namespace fs = std::filesystem;

constexpr const char* kDoneAttribute = "volpaint_chunks_done";

// How the source's stored voxels become BigDataViewer's uint16 ones: u = stored + offset.
struct Shift {
    std::int32_t offset = 0;
    std::optional<ValueMap> map;  // what /s00 records, when the values are not u itself
};

Shift shift_for(const VoxelSource& source, const std::string& out) {
    const SourceLayout& layout = source.layout();
    if (layout.channels != 1 || layout.type == DataType::RGB24)
        throw VolumeError(out, source.name() + " has " + std::to_string(layout.channels) +
                                   " channels; BigDataViewer's HDF5 holds one channel of 16-bit "
                                   "voxels");
    Shift shift;
    if (layout.type == DataType::Int16)
        shift.offset = 32768;
    else if (layout.type == DataType::Int8)
        shift.offset = 128;
    else if (layout.type != DataType::UInt16 && layout.type != DataType::UInt8)
        throw VolumeError(out, source.name() + " holds " + to_string(layout.type) +
                                   " voxels; BigDataViewer's HDF5 holds 16-bit integers "
                                   "(volpaint writes uint8, int8, uint16 and int16 sources)");
    const ValueMap& m = layout.map;
    const double slope = m.identity() ? 1.0 : m.slope, inter = m.identity() ? 0.0 : m.inter;
    if (shift.offset != 0 || !m.identity())
        shift.map =
            ValueMap{static_cast<float>(slope), static_cast<float>(inter - shift.offset * slope)};
    return shift;
}

template <typename T>
void widen(std::span<const std::byte> in, std::int32_t offset, std::span<std::uint16_t> out) {
    for (std::size_t i = 0; i < out.size(); ++i) {
        T v;
        std::memcpy(&v, in.data() + i * sizeof(T), sizeof(T));
        out[i] = static_cast<std::uint16_t>(static_cast<std::int32_t>(v) + offset);
    }
}

// A box of level 0 as BigDataViewer's uint16.
void read_level0(const VoxelSource& source, ChunkRowReader& reader, const VoxelBox& box,
                 const Shift& shift, std::vector<std::byte>& scratch,
                 std::span<std::byte> out_bytes) {
    const std::span<std::uint16_t> out(reinterpret_cast<std::uint16_t*>(out_bytes.data()),
                                       out_bytes.size() / 2);
    const DataType type = source.layout().type;
    scratch.resize(static_cast<std::size_t>(box.count()) * element_bytes(type));
    reader.read(box, scratch);
    switch (type) {
        case DataType::UInt8:
            return widen<std::uint8_t>(scratch, shift.offset, out);
        case DataType::Int8:
            return widen<std::int8_t>(scratch, shift.offset, out);
        case DataType::Int16:
            return widen<std::int16_t>(scratch, shift.offset, out);
        default:
            std::memcpy(out.data(), scratch.data(), out.size_bytes());
    }
}

// What a pyramid file holds and how its level 0 is made: BigDataViewer's file (the source's
// level 0 as uint16, each level in an int16 dataset) or a pyramid cache (the source's levels 1..
// in its stored type, the file's level 0 being the source's level 1).
struct Plan {
    std::vector<Dims> levels;  // the file's, its level 0 first
    DataType dataset_type = DataType::Int16;
    DataType mean_type = DataType::UInt16;  // the type the 2x2x2 means are taken in
    int channels = 1;
    // The voxels of a box of the file's level 0, in mean_type.
    std::function<void(const VoxelBox&, std::span<std::byte>)> read_first;
    std::int64_t first_cost = 1;  // source voxels read per voxel of level 0: progress's weight
    std::optional<ValueMap> map;  // what /s00 records
    std::string signature;
    Spacing voxel_size;  // the XML's: the file's level 0's voxels
};

hdf5::Extent zyx(const Dims& d, int channels) {
    hdf5::Extent e{d.z, d.y, d.x};
    if (channels > 1) e.push_back(channels);
    return e;
}
hdf5::Extent zyx(const VoxelBox& b, bool size, int channels) {
    hdf5::Extent e = size ? hdf5::Extent{b.hi[2] - b.lo[2], b.hi[1] - b.lo[1], b.hi[0] - b.lo[0]}
                          : hdf5::Extent{b.lo[2], b.lo[1], b.lo[0]};
    if (channels > 1) e.push_back(size ? channels : 0);
    return e;
}

std::string level_name(std::size_t level) {
    return "/t00000/s00/" + std::to_string(level) + "/cells";
}

// Everything that decides the file's bytes: a partial file made for another source or other
// options is started over, not continued.
std::string signature(const char* kind, const VoxelSource& source, const std::string& identity,
                      const std::vector<Dims>& levels, const BdvWriteOptions& options) {
    const SourceLayout& l = source.layout();
    std::ostringstream out;
    out.precision(9);
    out << kind << " source " << source.name() << identity << " type " << to_string(l.type)
        << " dims";
    for (const auto& d : levels) out << " " << to_string(d);
    out << " spacing " << l.spacing.x << " " << l.spacing.y << " " << l.spacing.z << " map "
        << l.map.slope << " " << l.map.inter << " chunk " << options.chunk;
    if (options.slab_axis != 2 || options.slab_descending)
        out << " slabs " << options.slab_axis << (options.slab_descending ? "-" : "+");
    return out.str();
}

int edge(int chunk, std::int64_t dim) {
    return static_cast<int>(std::min<std::int64_t>(chunk, dim));
}

void lay_out(const hdf5::File& file, const Plan& plan, const BdvWriteOptions& options) {
    std::vector<double> resolutions;
    std::vector<std::int32_t> subdivisions;
    for (std::size_t k = 0; k < plan.levels.size(); ++k) {
        const Dims& d = plan.levels[k];
        const int cx = edge(options.chunk, d.x), cy = edge(options.chunk, d.y),
                  cz = edge(options.chunk, d.z);
        hdf5::Extent chunk{cz, cy, cx};
        if (plan.channels > 1) chunk.push_back(plan.channels);
        file.create_dataset(level_name(k), zyx(d, plan.channels), chunk, plan.dataset_type)
            .set_int_attribute(kDoneAttribute, 0);
        const double f = static_cast<double>(std::int64_t{1} << k);
        resolutions.insert(resolutions.end(), {f, f, f});
        subdivisions.insert(subdivisions.end(), {cx, cy, cz});
    }
    const std::int64_t n = static_cast<std::int64_t>(plan.levels.size());
    file.write_small("/s00/resolutions", {n, 3}, DataType::Float64,
                     std::as_bytes(std::span(resolutions)));
    file.write_small("/s00/subdivisions", {n, 3}, DataType::Int32,
                     std::as_bytes(std::span(subdivisions)));
    if (plan.map) {
        file.set_double_attribute("/s00", "volpaint_slope", plan.map->slope);
        file.set_double_attribute("/s00", "volpaint_inter", plan.map->inter);
    }
    file.set_string_attribute("/", kBdvSignatureAttribute, plan.signature);
    file.flush();
}

// The partial file of an earlier run of the same write, or a new one.
hdf5::File open_partial(const std::string& partial, const Plan& plan,
                        const BdvWriteOptions& options) {
    if (fs::exists(partial)) {
        try {
            hdf5::File file(partial, hdf5::File::Mode::ReadWrite);
            if (file.string_attribute("/", kBdvSignatureAttribute) == plan.signature) return file;
        } catch (const VolumeError&) {
            // Cut off before its layout was flushed: nothing in it is worth keeping.
        }
        fs::remove(partial);
    }
    hdf5::File file(partial, hdf5::File::Mode::Create);
    lay_out(file, plan, options);
    return file;
}

struct Progress {
    const BdvProgress& report;
    std::int64_t total = 0, done = 0;
    void add(std::int64_t work) {
        done += work;
        if (report) report(static_cast<double>(done) / static_cast<double>(total));
    }
};

// The axis consecutive chunks of a slab follow each other along (chunk_at's fastest).
int fastest_axis(int slab_axis) {
    return slab_axis == 0 ? 1 : 0;
}

// The i-th chunk written: slabs along the slab axis (ascending or descending), x fastest within
// each. Level 0 follows the options' order, so a source read front to back (a streamed .nii.gz)
// is read once in its own order; the other levels, read from the file, go in the grid's order.
std::array<std::int64_t, 3> chunk_at(const BrickGrid& grid, std::int64_t i, int axis,
                                     bool descending) {
    const auto n = grid.counts();
    const int others[2] = {fastest_axis(axis), axis == 2 ? 1 : 2};
    const std::int64_t per_slab = n[others[0]] * n[others[1]];
    std::array<std::int64_t, 3> at{};
    at[axis] = i / per_slab;
    if (descending) at[axis] = n[axis] - 1 - at[axis];
    at[others[0]] = (i % per_slab) % n[others[0]];
    at[others[1]] = (i % per_slab) / n[others[0]];
    return at;
}

void write_level(const hdf5::File& file, const Plan& plan, std::size_t k,
                 const BdvWriteOptions& options, Progress& progress) {
    const hdf5::Dataset set = file.dataset(level_name(k));
    const BrickGrid grid(plan.levels[k], options.chunk);
    const std::int64_t cost = k == 0 ? plan.first_cost : 1;
    const std::int64_t done =
        std::min(set.int_attribute(kDoneAttribute).value_or(0), grid.brick_count());
    const int axis = k == 0 ? options.slab_axis : 2;
    const bool descending = k == 0 && options.slab_descending;
    for (std::int64_t i = 0; i < done; ++i)
        progress.done += grid.box(chunk_at(grid, i, axis, descending)).count() * cost;
    const std::size_t voxel = element_bytes(plan.mean_type) * std::size_t(plan.channels);
    std::optional<hdf5::Dataset> finer;
    if (k > 0) finer = file.dataset(level_name(k - 1));
    std::vector<std::byte> fine_bytes, voxels;
    for (std::int64_t i = done; i < grid.brick_count(); ++i) {
        const VoxelBox box = grid.box(chunk_at(grid, i, axis, descending));
        voxels.resize(static_cast<std::size_t>(box.count()) * voxel);
        if (k == 0) {
            plan.read_first(box, voxels);
        } else {
            const VoxelBox fine = finer_box(box, plan.levels[k - 1]);
            fine_bytes.resize(static_cast<std::size_t>(fine.count()) * voxel);
            // The dataset's own type (BigDataViewer's uint16 in int16: the bits unconverted).
            finer->read(zyx(fine, false, plan.channels), zyx(fine, true, plan.channels),
                        plan.dataset_type, fine_bytes);
            downsample(fine_bytes, box, plan.levels[k - 1], plan.mean_type, plan.channels, voxels);
        }
        set.write(zyx(box, false, plan.channels), zyx(box, true, plan.channels), plan.dataset_type,
                  voxels);
        // The count moves only once the chunk's bytes are in the file.
        file.flush();
        set.set_int_attribute(kDoneAttribute, i + 1);
        progress.add(box.count() * cost);
    }
}

void write_text_file(const std::string& path, const std::string& text) {
    std::ofstream out(path, std::ios::binary | std::ios::trunc);
    out << text;
    out.close();
    if (!out) throw VolumeError(path, "cannot write");
}

// Writes the plan's file as OUT.h5.partial, continuing an earlier run's, then renames it and
// the XML into place.
void write_plan(const Plan& plan, const std::string& xml_path, const BdvProgress& progress,
                const BdvWriteOptions& options) {
    const std::string h5 = bdv_hdf5_path(xml_path), partial = h5 + ".partial";
    {
        const hdf5::File file = open_partial(partial, plan, options);
        Progress counted{progress};
        for (std::size_t k = 0; k < plan.levels.size(); ++k)
            counted.total += plan.levels[k].count() * (k == 0 ? plan.first_cost : 1);
        for (std::size_t k = 0; k < plan.levels.size(); ++k)
            write_level(file, plan, k, options, counted);
        file.flush();
    }  // closed before it is renamed
    std::error_code error;
    fs::rename(partial, h5, error);
    if (error) throw VolumeError(h5, "cannot rename the finished file: " + error.message());
    const std::string xml_partial = xml_path + ".partial";
    write_text_file(xml_partial, bdv_xml_text(fs::path(h5).filename().string(), plan.levels.front(),
                                              plan.voxel_size, options.unit));
    fs::rename(xml_partial, xml_path, error);
    if (error) throw VolumeError(xml_path, "cannot rename the finished file: " + error.message());
}

void check_options(const std::string& xml_path, const BdvWriteOptions& options) {
    if (options.chunk < 8 || options.chunk > 512)
        throw VolumeError(xml_path,
                          "chunk edge " + std::to_string(options.chunk) + " outside 8..512");
    if (options.slab_axis < 0 || options.slab_axis > 2)
        throw VolumeError(xml_path,
                          "slab axis " + std::to_string(options.slab_axis) + " is not 0, 1 or 2");
}

// A pyramid cache keeps the source's stored type; uint16 in int16 datasets, as BigDataViewer
// keeps it, so Fiji reads the cache of a uint16 file as it is.
DataType cache_dataset_type(DataType type) {
    if (type == DataType::UInt16) return DataType::Int16;
    if (type == DataType::RGB24) return DataType::UInt8;
    return type;
}

std::vector<Dims> cache_levels(const SourceLayout& layout, const BdvWriteOptions& options) {
    std::vector<Dims> levels = pyramid_dims(layout.dims(), options.max_levels);
    levels.erase(levels.begin());
    return levels;
}

}  // namespace

std::string bdv_hdf5_path(const std::string& xml_path) {
    return fs::path(xml_path).replace_extension(".h5").string();
}

VoxelBox bdv_chunk_box(const Dims& level0, std::int64_t i, const BdvWriteOptions& options) {
    const BrickGrid grid(level0, options.chunk);
    return grid.box(chunk_at(grid, i, options.slab_axis, options.slab_descending));
}

std::string bdv_cells_dataset(std::size_t level) {
    return level_name(level);
}

void write_bdv(const VoxelSource& source, const std::string& xml_path, const BdvProgress& progress,
               const BdvWriteOptions& options) {
    check_options(xml_path, options);
    const Shift shift = shift_for(source, xml_path);
    const SourceLayout& layout = source.layout();
    Plan plan;
    plan.levels = pyramid_dims(layout.dims(), options.max_levels);
    plan.signature = signature("volpaint-bdv/1", source, "", plan.levels, options);
    plan.map = shift.map;
    plan.voxel_size = layout.spacing;
    std::vector<std::byte> scratch;
    ChunkRowReader reader(source, 0, fastest_axis(options.slab_axis));
    plan.read_first = [&](const VoxelBox& box, std::span<std::byte> out) {
        read_level0(source, reader, box, shift, scratch, out);
    };
    write_plan(plan, xml_path, progress, options);
}

std::string pyramid_cache_signature(const VoxelSource& source, const std::string& identity,
                                    const BdvWriteOptions& options) {
    const std::vector<Dims> levels = pyramid_dims(source.layout().dims(), options.max_levels);
    return signature("volpaint-pyramid/1", source, " identity " + identity, levels, options);
}

void write_pyramid_cache(const VoxelSource& source, const std::string& xml_path,
                         const std::string& identity, const BdvProgress& progress,
                         const BdvWriteOptions& options) {
    check_options(xml_path, options);
    const SourceLayout& layout = source.layout();
    Plan plan;
    plan.levels = cache_levels(layout, options);
    if (plan.levels.empty())
        throw VolumeError(xml_path, source.name() + " is " + to_string(layout.dims()) +
                                        ": it needs no coarser level");
    plan.dataset_type = cache_dataset_type(layout.type);
    plan.mean_type = layout.type;
    plan.channels = layout.channels;
    plan.first_cost = 8;
    plan.signature = pyramid_cache_signature(source, identity, options);
    plan.voxel_size = {layout.spacing.x * 2, layout.spacing.y * 2, layout.spacing.z * 2};
    std::vector<std::byte> finer;  // kept from chunk to chunk: no allocation per chunk
    ChunkRowReader reader(source, 0, fastest_axis(options.slab_axis));
    plan.read_first = [&](const VoxelBox& box, std::span<std::byte> out) {
        const VoxelBox fine = finer_box(box, layout.dims());
        finer.resize(static_cast<std::size_t>(fine.count()) * voxel_bytes(layout));
        reader.read(fine, finer);
        downsample(finer, box, layout.dims(), layout.type, layout.channels, out);
    };
    write_plan(plan, xml_path, progress, options);
}

}  // namespace volpaint
