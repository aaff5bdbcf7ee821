#include "common/volume/bdv_writer.h"

#include <algorithm>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <optional>
#include <sstream>

#include "common/base/volume_error.h"
#include "common/volume/bdv_xml.h"
#include "common/volume/brick_grid.h"
#include "common/volume/hdf5_file.h"
#include "common/volume/pyramid.h"

namespace volpaint {

namespace {

namespace fs = std::filesystem;

constexpr const char* kSourceAttribute = "volpaint_bdv_source";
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
void read_level0(const VoxelSource& source, const VoxelBox& box, const Shift& shift,
                 std::vector<std::byte>& scratch, std::span<std::uint16_t> out) {
    const DataType type = source.layout().type;
    scratch.resize(static_cast<std::size_t>(box.count()) * element_bytes(type));
    source.read(0, box, scratch);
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

hdf5::Extent zyx(const Dims& d) {
    return {d.z, d.y, d.x};
}
hdf5::Extent zyx(const VoxelBox& b, bool size) {
    if (size) return {b.hi[2] - b.lo[2], b.hi[1] - b.lo[1], b.hi[0] - b.lo[0]};
    return {b.lo[2], b.lo[1], b.lo[0]};
}

std::string level_name(std::size_t level) {
    return "/t00000/s00/" + std::to_string(level) + "/cells";
}

// Everything that decides the file's bytes: a partial file made for another source or other
// options is started over, not continued.
std::string signature(const VoxelSource& source, const std::vector<Dims>& levels,
                      const BdvWriteOptions& options) {
    const SourceLayout& l = source.layout();
    std::ostringstream out;
    out.precision(9);
    out << "volpaint-bdv/1 source " << source.name() << " type " << to_string(l.type) << " dims";
    for (const auto& d : levels) out << " " << to_string(d);
    out << " spacing " << l.spacing.x << " " << l.spacing.y << " " << l.spacing.z << " map "
        << l.map.slope << " " << l.map.inter << " chunk " << options.chunk;
    return out.str();
}

int edge(int chunk, std::int64_t dim) {
    return static_cast<int>(std::min<std::int64_t>(chunk, dim));
}

void lay_out(const hdf5::File& file, const std::vector<Dims>& levels, const Shift& shift,
             const BdvWriteOptions& options, const std::string& sig) {
    std::vector<double> resolutions;
    std::vector<std::int32_t> subdivisions;
    for (std::size_t k = 0; k < levels.size(); ++k) {
        const Dims& d = levels[k];
        const int cx = edge(options.chunk, d.x), cy = edge(options.chunk, d.y),
                  cz = edge(options.chunk, d.z);
        file.create_dataset(level_name(k), zyx(d), {cz, cy, cx}, DataType::Int16)
            .set_int_attribute(kDoneAttribute, 0);
        const double f = static_cast<double>(std::int64_t{1} << k);
        resolutions.insert(resolutions.end(), {f, f, f});
        subdivisions.insert(subdivisions.end(), {cx, cy, cz});
    }
    const std::int64_t n = static_cast<std::int64_t>(levels.size());
    file.write_small("/s00/resolutions", {n, 3}, DataType::Float64,
                     std::as_bytes(std::span(resolutions)));
    file.write_small("/s00/subdivisions", {n, 3}, DataType::Int32,
                     std::as_bytes(std::span(subdivisions)));
    if (shift.map) {
        file.set_double_attribute("/s00", "volpaint_slope", shift.map->slope);
        file.set_double_attribute("/s00", "volpaint_inter", shift.map->inter);
    }
    file.set_string_attribute("/", kSourceAttribute, sig);
    file.flush();
}

// The partial file of an earlier run of the same write, or a new one.
hdf5::File open_partial(const std::string& partial, const std::vector<Dims>& levels,
                        const Shift& shift, const BdvWriteOptions& options,
                        const std::string& sig) {
    if (fs::exists(partial)) {
        try {
            hdf5::File file(partial, hdf5::File::Mode::ReadWrite);
            if (file.string_attribute("/", kSourceAttribute) == sig) return file;
        } catch (const VolumeError&) {
            // Cut off before its layout was flushed: nothing in it is worth keeping.
        }
        fs::remove(partial);
    }
    hdf5::File file(partial, hdf5::File::Mode::Create);
    lay_out(file, levels, shift, options, sig);
    return file;
}

struct Progress {
    const BdvProgress& report;
    std::int64_t total = 0, done = 0;
    void add(std::int64_t voxels) {
        done += voxels;
        if (report) report(static_cast<double>(done) / static_cast<double>(total));
    }
};

void write_level(const hdf5::File& file, const VoxelSource& source, const std::vector<Dims>& levels,
                 std::size_t k, const Shift& shift, const BdvWriteOptions& options,
                 Progress& progress) {
    const hdf5::Dataset set = file.dataset(level_name(k));
    const BrickGrid grid(levels[k], options.chunk);
    const std::int64_t done = set.int_attribute(kDoneAttribute).value_or(0);
    for (std::int64_t i = 0; i < std::min(done, grid.brick_count()); ++i)
        progress.done += grid.box(grid.unlinear(i)).count();
    std::optional<hdf5::Dataset> finer;
    if (k > 0) finer = file.dataset(level_name(k - 1));
    std::vector<std::byte> scratch, fine_bytes;
    std::vector<std::uint16_t> voxels;
    for (std::int64_t i = done; i < grid.brick_count(); ++i) {
        const VoxelBox box = grid.box(grid.unlinear(i));
        voxels.resize(static_cast<std::size_t>(box.count()));
        if (k == 0) {
            read_level0(source, box, shift, scratch, voxels);
        } else {
            const VoxelBox fine = finer_box(box, levels[k - 1]);
            fine_bytes.resize(static_cast<std::size_t>(fine.count()) * 2);
            // int16 bits on disk, uint16 voxels: read the bits unconverted (BigDataViewer's rule).
            finer->read(zyx(fine, false), zyx(fine, true), DataType::Int16, fine_bytes);
            downsample(fine_bytes, box, levels[k - 1], DataType::UInt16, 1,
                       std::as_writable_bytes(std::span(voxels)));
        }
        set.write(zyx(box, false), zyx(box, true), DataType::Int16,
                  std::as_bytes(std::span(voxels)));
        // The count moves only once the chunk's bytes are in the file.
        file.flush();
        set.set_int_attribute(kDoneAttribute, i + 1);
        progress.add(box.count());
    }
}

void write_text_file(const std::string& path, const std::string& text) {
    std::ofstream out(path, std::ios::binary | std::ios::trunc);
    out << text;
    out.close();
    if (!out) throw VolumeError(path, "cannot write");
}

}  // namespace

std::string bdv_hdf5_path(const std::string& xml_path) {
    return fs::path(xml_path).replace_extension(".h5").string();
}

void write_bdv(const VoxelSource& source, const std::string& xml_path, const BdvProgress& progress,
               const BdvWriteOptions& options) {
    if (options.chunk < 8 || options.chunk > 512)
        throw VolumeError(xml_path,
                          "chunk edge " + std::to_string(options.chunk) + " outside 8..512");
    const Shift shift = shift_for(source, xml_path);
    const SourceLayout& layout = source.layout();
    const std::vector<Dims> levels = pyramid_dims(layout.dims(), options.max_levels);
    const std::string h5 = bdv_hdf5_path(xml_path), partial = h5 + ".partial";
    {
        const hdf5::File file =
            open_partial(partial, levels, shift, options, signature(source, levels, options));
        Progress counted{progress};
        for (const auto& d : levels) counted.total += d.count();
        for (std::size_t k = 0; k < levels.size(); ++k)
            write_level(file, source, levels, k, shift, options, counted);
        file.flush();
    }  // closed before it is renamed
    std::error_code error;
    fs::rename(partial, h5, error);
    if (error) throw VolumeError(h5, "cannot rename the finished file: " + error.message());
    const std::string xml_partial = xml_path + ".partial";
    write_text_file(xml_partial, bdv_xml_text(fs::path(h5).filename().string(), layout.dims(),
                                              layout.spacing, options.unit));
    fs::rename(xml_partial, xml_path, error);
    if (error) throw VolumeError(xml_path, "cannot rename the finished file: " + error.message());
}

}  // namespace volpaint
