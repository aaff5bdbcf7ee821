#include "common/volume/hdf5_source.h"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <sstream>

#include "common/base/volume_error.h"
#include "common/volume/bdv_xml.h"
#include "common/volume/hdf5_file.h"
#include "common/volume/read_checks.h"

namespace volpaint {

namespace {

constexpr int kDefaultChunk = 64;  // a contiguous dataset's reads: volpaint's brick edge

// What each axis of a dataset is: 'x', 'y', 'z', 'c' (channels), 't' (time, first point read)
// or '?' (an axis of size 1 ignored).
using Roles = std::string;

struct Opened {
    std::vector<hdf5::Dataset> levels;
    Roles roles;
    DataType read_as = DataType::UInt8;  // the memory type HDF5 delivers
    SourceLayout layout;
    std::string name;
};

std::string lower(std::string s) {
    std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return std::tolower(c); });
    return s;
}

std::string shape_text(const hdf5::Extent& dims) {
    std::string text;
    for (const auto d : dims) text += (text.empty() ? "" : "x") + std::to_string(d);
    return text.empty() ? "scalar" : text;
}

class Hdf5Source final : public VoxelSource {
  public:
    Hdf5Source(hdf5::File file, Opened opened) : file_(std::move(file)), o_(std::move(opened)) {
        natural_ = natural_order(o_.roles);
    }
    const SourceLayout& layout() const override { return o_.layout; }
    std::string name() const override { return o_.name; }

    void read(int level, const VoxelBox& box, std::span<std::byte> out) const override {
        check_read(o_.layout, level, box, out.size(), o_.name);
        if (box.empty()) return;
        hdf5::Extent offset, count;
        for (const char role : o_.roles) {
            const int axis = role == 'x' ? 0 : role == 'y' ? 1 : role == 'z' ? 2 : -1;
            offset.push_back(axis >= 0 ? box.lo[axis] : 0);
            count.push_back(axis >= 0     ? box.hi[axis] - box.lo[axis]
                            : role == 'c' ? o_.layout.channels
                                          : 1);
        }
        const hdf5::Dataset& set = o_.levels[static_cast<std::size_t>(level)];
        if (natural_) {
            set.read(offset, count, o_.read_as, out);
            return;
        }
        std::vector<std::byte> file_order(out.size());
        set.read(offset, count, o_.read_as, file_order);
        permute(file_order, count, out);
    }

  private:
    // z, y, x (then channels) slowest to fastest, other axes of size 1 anywhere before: C order
    // is then the VoxelSource's order already.
    static bool natural_order(const Roles& roles) {
        std::string kept;
        for (const char r : roles)
            if (r != '?' && r != 't') kept += r;
        return kept == "zyx" || kept == "zyxc" || kept == "yx" || kept == "yxc";
    }

    // From the file's axis order (C order of `count`) to channel, x, y, z.
    void permute(std::span<const std::byte> in, const hdf5::Extent& count,
                 std::span<std::byte> out) const {
        const std::size_t e = element_bytes(o_.layout.type);
        std::int64_t stride[256] = {};
        std::int64_t n[256] = {};
        n['x'] = n['y'] = n['z'] = n['c'] = 1;
        std::int64_t s = 1;
        for (std::size_t i = count.size(); i-- > 0;) {
            stride[static_cast<unsigned char>(o_.roles[i])] = s;
            n[static_cast<unsigned char>(o_.roles[i])] = count[i];
            s *= count[i];
        }
        const std::int64_t nc = n['c'];
        std::size_t at = 0;
        for (std::int64_t z = 0; z < n['z']; ++z)
            for (std::int64_t y = 0; y < n['y']; ++y)
                for (std::int64_t x = 0; x < n['x']; ++x)
                    for (std::int64_t c = 0; c < nc; ++c, at += e) {
                        const std::int64_t from =
                            z * stride['z'] + y * stride['y'] + x * stride['x'] + c * stride['c'];
                        std::memcpy(out.data() + at,
                                    in.data() + from * static_cast<std::int64_t>(e), e);
                    }
    }

    hdf5::File file_;  // kept open while the datasets are read
    Opened o_;
    bool natural_ = false;
};

// ilastik's axistags: {"axes": [{"key": "z", "resolution": 0.5, ...}, ...]}, slowest first.
Roles roles_from_axistags(const std::string& name, const std::string& text, std::size_t rank,
                          Spacing& spacing) {
    Roles roles;
    try {
        const auto tags = nlohmann::json::parse(text);
        for (const auto& axis : tags.at("axes")) {
            const std::string key = lower(axis.at("key").get<std::string>());
            if (key.size() != 1 || std::string("xyzct").find(key[0]) == std::string::npos)
                throw VolumeError(
                    name, "axistags name an axis '" + key + "'; volpaint reads x, y, z, c and t");
            roles += key[0];
            const double resolution = axis.value("resolution", 0.0);
            if (resolution > 0) {
                if (key == "x") spacing.x = static_cast<float>(resolution);
                if (key == "y") spacing.y = static_cast<float>(resolution);
                if (key == "z") spacing.z = static_cast<float>(resolution);
            }
        }
    } catch (const nlohmann::json::exception& e) {
        throw VolumeError(name, std::string("axistags are not ilastik's JSON: ") + e.what());
    }
    if (roles.size() != rank)
        throw VolumeError(name, "axistags name " + std::to_string(roles.size()) +
                                    " axes, the dataset has " + std::to_string(rank));
    for (const char r : std::string("xyzct"))
        if (std::count(roles.begin(), roles.end(), r) > 1)
            throw VolumeError(name, std::string("axistags name axis ") + r + " twice");
    return roles;
}

// Without axistags: z, y, x (C order, as numpy and h5py write a volume), a trailing axis of 1 or
// 3 as channels, a 2-D dataset as one slice.
Roles default_roles(const std::string& name, const hdf5::Extent& dims) {
    if (dims.size() == 3) return "zyx";
    if (dims.size() == 2) return "yx";
    if (dims.size() == 4 && (dims[3] == 1 || dims[3] == 3)) return "zyxc";
    throw VolumeError(name, "a " + std::to_string(dims.size()) + "-D dataset (" + shape_text(dims) +
                                ") without ilastik's axistags: which axes are x, y and z is "
                                "unknown");
}

void check_type(const std::string& name, const hdf5::DatasetShape& shape) {
    const bool ok = shape.type && *shape.type != DataType::Int32 && *shape.type != DataType::UInt32;
    if (!ok)
        throw VolumeError(name, "holds " + shape.type_text +
                                    " voxels; volpaint reads 8- and 16-bit integers and 32- or "
                                    "64-bit floats (read as 32-bit)");
}

// One dataset, its axes and its stored type; the layout's level 0.
void describe_volume(const std::string& name, const hdf5::Dataset& set, Roles roles, Opened& o) {
    const hdf5::DatasetShape shape = set.shape();
    if (shape.dims.size() != roles.size())
        throw VolumeError(
            name, "is " + shape_text(shape.dims) + ", not " + std::to_string(roles.size()) + "-D");
    check_type(name, shape);
    Dims dims{1, 1, 1};
    std::array<int, 3> chunk{kDefaultChunk, kDefaultChunk, kDefaultChunk};
    int channels = 1;
    for (std::size_t i = 0; i < roles.size(); ++i) {
        const std::int64_t d = shape.dims[i];
        const int c = shape.chunk.empty() ? kDefaultChunk : static_cast<int>(shape.chunk[i]);
        if (roles[i] == 'x')
            dims.x = d, chunk[0] = c;
        else if (roles[i] == 'y')
            dims.y = d, chunk[1] = c;
        else if (roles[i] == 'z')
            dims.z = d, chunk[2] = c;
        else if (roles[i] == 'c')
            channels = static_cast<int>(d);
        else if (roles[i] != 't' && d != 1)
            throw VolumeError(
                name, "an axis of size " + std::to_string(d) + " that is not x, y, z, c or t");
    }
    if (dims.count() == 0)
        throw VolumeError(name, "empty dataset (" + shape_text(shape.dims) + ")");
    if (channels < 1 || channels > 16)
        throw VolumeError(name, std::to_string(channels) + " channels; volpaint reads 1 to 16");
    o.roles = std::move(roles);
    o.read_as = *shape.type == DataType::Float64 ? DataType::Float32 : *shape.type;
    o.layout.type = o.read_as;
    o.layout.channels = channels;
    if (o.read_as == DataType::UInt8 && channels == 3) o.layout.type = DataType::RGB24;
    o.layout.levels = {SourceLevel{.dims = dims, .factor = {1, 1, 1}, .chunk = chunk}};
}

std::string list_volumes(const hdf5::File& file, const std::vector<std::string>& names) {
    std::string text;
    for (const auto& n : names) {
        const auto shape = file.dataset(n).shape();
        text += "\n  " + n + " (" + shape_text(shape.dims) + ", " + shape.type_text + ")";
    }
    return text;
}

std::string bdv_level_name(int timepoint, int setup, int level) {
    char text[64];
    std::snprintf(text, sizeof text, "/t%05d/s%02d/%d/cells", timepoint, setup, level);
    return text;
}

std::string bdv_setup_name(int setup) {
    char text[16];
    std::snprintf(text, sizeof text, "/s%02d", setup);
    return text;
}

// A table of `rows` x 3 from the file (BigDataViewer's resolutions or subdivisions).
std::vector<std::array<double, 3>> read_table(const hdf5::File& file, const std::string& name) {
    hdf5::Extent dims;
    const std::vector<double> values = file.read_small(name, &dims);
    if (dims.size() != 2 || dims[1] != 3 || dims[0] < 1)
        throw VolumeError(file.path(), name + " is " + shape_text(dims) + ", not levels x 3");
    std::vector<std::array<double, 3>> rows(static_cast<std::size_t>(dims[0]));
    for (std::size_t r = 0; r < rows.size(); ++r)
        for (std::size_t a = 0; a < 3; ++a) rows[r][a] = values[r * 3 + a];
    return rows;
}

// Level k's size along one axis: level 0's divided by the factor, rounded down (BigDataViewer's
// own writer) or up (volpaint's, which keeps every voxel of an odd edge).
bool fits_factor(std::int64_t level0, std::int64_t level, double factor) {
    const auto f = static_cast<std::int64_t>(std::llround(factor));
    if (f < 1 || std::abs(factor - static_cast<double>(f)) > 1e-6) return false;
    const std::int64_t down = std::max<std::int64_t>(1, level0 / f);
    const std::int64_t up = (level0 + f - 1) / f;
    return level == down || level == up;
}

void open_bdv_levels(const hdf5::File& file, int setup, int timepoint, Opened& o) {
    const std::string setup_group = bdv_setup_name(setup);
    const auto resolutions = read_table(file, setup_group + "/resolutions");
    const auto subdivisions = read_table(file, setup_group + "/subdivisions");
    if (resolutions.size() != subdivisions.size())
        throw VolumeError(file.path(), setup_group + ": " + std::to_string(resolutions.size()) +
                                           " resolutions but " +
                                           std::to_string(subdivisions.size()) + " subdivisions");
    for (std::size_t k = 0; k < resolutions.size(); ++k) {
        const std::string name = bdv_level_name(timepoint, setup, static_cast<int>(k));
        if (!file.has(name))
            throw VolumeError(file.path(), "level " + std::to_string(k) + " of " +
                                               std::to_string(resolutions.size()) +
                                               " is missing: no dataset " + name);
        const hdf5::Dataset set = file.dataset(name);
        const std::string where = file.path() + ":" + name;
        if (k == 0) {
            describe_volume(where, set, "zyx", o);
            // BigDataViewer keeps uint16 voxels in int16 datasets and reads their bits as uint16.
            if (o.read_as == DataType::Int16) o.layout.type = DataType::UInt16;
        } else {
            const auto shape = set.shape();
            if (shape.type != file.dataset(bdv_level_name(timepoint, setup, 0)).shape().type)
                throw VolumeError(where, "holds " + shape.type_text + ", level 0 another type");
            if (shape.dims.size() != 3)
                throw VolumeError(where, "is " + shape_text(shape.dims) + ", not 3-D");
            o.layout.levels.push_back({.dims = {shape.dims[2], shape.dims[1], shape.dims[0]}});
        }
        SourceLevel& level = o.layout.levels.back();
        const Dims& d0 = o.layout.levels.front().dims;
        for (int a = 0; a < 3; ++a) {
            level.factor[a] = static_cast<int>(std::llround(resolutions[k][a]));
            level.chunk[a] =
                std::clamp(static_cast<int>(std::llround(subdivisions[k][a])), 1, 1 << 16);
        }
        if (!fits_factor(d0.x, level.dims.x, resolutions[k][0]) ||
            !fits_factor(d0.y, level.dims.y, resolutions[k][1]) ||
            !fits_factor(d0.z, level.dims.z, resolutions[k][2]))
            throw VolumeError(where, "is " + to_string(level.dims) + ", which level 0 (" +
                                         to_string(d0) + ") divided by the resolutions' " +
                                         std::to_string(resolutions[k][0]) + " " +
                                         std::to_string(resolutions[k][1]) + " " +
                                         std::to_string(resolutions[k][2]) + " is not");
        o.levels.push_back(set);
    }
    // A value map volpaint's writer records where the stored voxels were shifted to fit uint16.
    const auto slope = file.double_attribute(setup_group, "volpaint_slope");
    const auto inter = file.double_attribute(setup_group, "volpaint_inter");
    if (slope && inter) o.layout.map = {static_cast<float>(*slope), static_cast<float>(*inter)};
    o.name = file.path();
}

bool ends_with(const std::string& s, const std::string& tail) {
    return s.size() >= tail.size() && s.compare(s.size() - tail.size(), tail.size(), tail) == 0;
}

std::unique_ptr<VoxelSource> open_bdv_xml(const std::string& xml_path, const LoadOptions& options) {
    const BdvXml xml = read_bdv_xml(xml_path);
    hdf5::File file(xml.hdf5_path, hdf5::File::Mode::Read);
    Opened o;
    open_bdv_levels(file, xml.setup, xml.timepoint, o);
    if (xml.size.count() > 0 && !(xml.size == o.layout.dims()))
        throw VolumeError(xml_path, "<size> " + to_string(xml.size) + " but " + xml.hdf5_path +
                                        " holds " + to_string(o.layout.dims()));
    o.layout.spacing = options.spacing.value_or(xml.voxel_size);
    o.name = xml_path;
    return std::make_unique<Hdf5Source>(std::move(file), std::move(o));
}

// The datasets of at least two axes: the ones that can be volumes.
std::vector<std::string> volume_datasets(const hdf5::File& file) {
    std::vector<std::string> names;
    for (const auto& n : file.datasets())
        if (file.dataset(n).shape().dims.size() >= 2) names.push_back(n);
    return names;
}

std::string chosen_dataset(const hdf5::File& file, const std::string& asked) {
    if (!asked.empty()) {
        const std::string name = asked.front() == '/' ? asked : "/" + asked;
        if (!file.has(name))
            throw VolumeError(file.path(), "no dataset " + name + "; its volumes:" +
                                               list_volumes(file, volume_datasets(file)));
        return name;
    }
    const auto names = volume_datasets(file);
    if (names.empty()) throw VolumeError(file.path(), "holds no dataset of two or more axes");
    if (names.size() > 1)
        throw VolumeError(file.path(),
                          "holds " + std::to_string(names.size()) +
                              " volumes; choose one with --dataset:" + list_volumes(file, names));
    return names.front();
}

}  // namespace

bool is_hdf5_path(const std::string& path) {
    const std::string p = lower(path);
    return ends_with(p, ".h5") || ends_with(p, ".hdf5") || ends_with(p, ".hdf") ||
           ends_with(p, ".ilp") || ends_with(p, ".xml");
}

std::unique_ptr<VoxelSource> open_hdf5_source(const std::string& path, const std::string& dataset,
                                              const LoadOptions& options) {
    if (ends_with(lower(path), ".xml")) return open_bdv_xml(path, options);
    hdf5::File file(path, hdf5::File::Mode::Read);
    Opened o;
    if (dataset.empty() && file.has("/s00/resolutions") && file.has(bdv_level_name(0, 0, 0))) {
        open_bdv_levels(file, 0, 0, o);  // a BigDataViewer HDF5 opened without its XML
    } else {
        const std::string name = chosen_dataset(file, dataset);
        const hdf5::Dataset set = file.dataset(name);
        o.name = path + ":" + name;
        const auto shape = set.shape();
        const auto tags = set.string_attribute("axistags");
        Roles roles = tags ? roles_from_axistags(o.name, *tags, shape.dims.size(), o.layout.spacing)
                           : default_roles(o.name, shape.dims);
        describe_volume(o.name, set, std::move(roles), o);
        o.levels.push_back(set);
    }
    if (options.spacing) o.layout.spacing = *options.spacing;
    return std::make_unique<Hdf5Source>(std::move(file), std::move(o));
}

}  // namespace volpaint
