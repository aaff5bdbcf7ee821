#include "common/volume/pyramid_source.h"

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <cerrno>
#include <filesystem>

#include "common/base/volume_error.h"
#include "common/volume/brick_cache.h"
#include "common/volume/in_memory_source.h"
#include "common/volume/memory_budget.h"
#include "common/volume/open_source.h"
#include "common/volume/pyramid.h"
#include "common/volume/pyramid_cache_path.h"
#include "common/volume/read_checks.h"

namespace volpaint {

namespace {

namespace fs = std::filesystem;

// The type a cache keeps a stored type in (bdv_writer.h): uint16 in int16, rgb24 as uint8.
DataType dataset_type_of(DataType type) {
    if (type == DataType::UInt16) return DataType::Int16;
    if (type == DataType::RGB24) return DataType::UInt8;
    return type;
}

hdf5::Extent extent_of(const Dims& d, int channels) {
    hdf5::Extent e{d.z, d.y, d.x};
    if (channels > 1) e.push_back(channels);
    return e;
}

std::string text_of(const hdf5::Extent& e) {
    std::string out;
    for (const auto v : e) out += (out.empty() ? "" : "x") + std::to_string(v);
    return out;
}

// The dataset of the base's level `level`, checked against the level it must hold.
hdf5::Dataset checked_level(const hdf5::File& file, std::size_t level, const Dims& dims,
                            const SourceLayout& base, DataType type) {
    const std::string name = bdv_cells_dataset(level - 1);
    if (!file.has(name))
        throw VolumeError(file.path(), "has no " + name + " for level " + std::to_string(level));
    hdf5::Dataset set = file.dataset(name);
    const hdf5::DatasetShape shape = set.shape();
    const hdf5::Extent want = extent_of(dims, base.channels);
    if (shape.dims != want)
        throw VolumeError(file.path(), name + " is " + text_of(shape.dims) + ", level " +
                                           std::to_string(level) + " of the input is " +
                                           text_of(want));
    if (shape.type != type)
        throw VolumeError(file.path(), name + " holds " + shape.type_text + ", not the " +
                                           to_string(base.type) + " of the input");
    return set;
}

// Two processes opening one input build its pyramid once: the second waits here for the
// first, on a lock file under the user cache dir (not the input: HDF5 locks the files it opens
// itself, and a source open on an HDF5 input would hold off its own build). Where no lock file
// can be made, each goes on without.
class BuildLock {
  public:
    explicit BuildLock(const std::string& cache_xml) {
        const auto path = pyramid_lock_path(cache_xml);
        if (!path) return;
        std::error_code ignored;
        fs::create_directories(fs::path(*path).parent_path(), ignored);
        fd_ = ::open(path->c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0600);
        if (fd_ < 0) return;
        while (::flock(fd_, LOCK_EX) != 0 && errno == EINTR) {
        }
    }
    ~BuildLock() {
        if (fd_ >= 0) ::close(fd_);  // releases the lock
    }
    BuildLock(const BuildLock&) = delete;
    BuildLock& operator=(const BuildLock&) = delete;

  private:
    int fd_ = -1;
};

}  // namespace

PyramidSource::PyramidSource(std::shared_ptr<const VoxelSource> base, const std::string& cache_xml)
    : base_(std::move(base)),
      h5_(bdv_hdf5_path(cache_xml)),
      file_(h5_, hdf5::File::Mode::Read),
      dataset_type_(dataset_type_of(base_->layout().type)),
      layout_(base_->layout()) {
    const std::vector<Dims> dims = pyramid_dims(layout_.dims());
    layout_.levels.resize(1);
    for (std::size_t k = 1; k < dims.size(); ++k) {
        levels_.push_back(checked_level(file_, k, dims[k], layout_, dataset_type_));
        const int f = 1 << k;
        const hdf5::Extent chunk = levels_.back().shape().chunk;
        SourceLevel level{.dims = dims[k], .factor = {f, f, f}};
        if (chunk.size() >= 3)
            level.chunk = {static_cast<int>(chunk[2]), static_cast<int>(chunk[1]),
                           static_cast<int>(chunk[0])};
        layout_.levels.push_back(level);
    }
    if (file_.has(bdv_cells_dataset(dims.size() - 1)))
        throw VolumeError(h5_, "holds more levels than the " + std::to_string(dims.size()) +
                                   " of the input's pyramid");
}

void PyramidSource::read(int level, const VoxelBox& box, std::span<std::byte> out) const {
    check_read(layout_, level, box, out.size(), name());
    if (level == 0) return base_->read(0, box, out);
    if (box.empty()) return;
    hdf5::Extent offset{box.lo[2], box.lo[1], box.lo[0]};
    hdf5::Extent count{box.hi[2] - box.lo[2], box.hi[1] - box.lo[1], box.hi[0] - box.lo[0]};
    if (layout_.channels > 1) {
        offset.push_back(0);
        count.push_back(layout_.channels);
    }
    levels_[static_cast<std::size_t>(level) - 1].read(offset, count, dataset_type_, out);
}

std::unique_ptr<VoxelSource> open_pyramid(std::shared_ptr<const VoxelSource> base,
                                          const std::string& cache_xml) {
    return std::make_unique<PyramidSource>(std::move(base), cache_xml);
}

std::shared_ptr<const VoxelSource> ensure_pyramid(std::shared_ptr<const VoxelSource> source,
                                                  const std::string& input,
                                                  const BdvProgress& progress,
                                                  const std::string& cache_xml) {
    const SourceLayout& layout = source->layout();
    if (layout.levels.size() > 1 || pyramid_dims(layout.dims()).size() < 2) return source;
    // A file of several volumes keeps a cache per volume: the source's name past the input's path
    // ("scan.h5:/raw") names it.
    const std::string name = source->name();
    const std::string volume =
        name.starts_with(input) && name.size() > input.size() ? name.substr(input.size()) : "";
    const std::string xml = cache_xml.empty() ? pyramid_cache_xml(input, volume) : cache_xml;
    const BuildLock lock(xml);
    const std::string h5 = bdv_hdf5_path(xml);
    const std::string identity = input_identity(input);
    const std::string signature = pyramid_cache_signature(*source, identity);
    if (fs::exists(h5)) {
        try {
            const hdf5::File file(h5, hdf5::File::Mode::Read);
            if (file.string_attribute("/", kBdvSignatureAttribute) == signature)
                return open_pyramid(source, xml);
        } catch (const VolumeError&) {
            // Truncated or malformed: rebuilt below, as a stale one is.
        }
        std::error_code ignored;
        fs::remove(h5, ignored);
        fs::remove(xml, ignored);
    }
    std::error_code error;
    fs::create_directories(fs::path(xml).parent_path(), error);
    if (error)
        throw VolumeError(
            xml, "cannot make its folder for the pyramid of " + input + ": " + error.message());
    write_pyramid_cache(*source, xml, identity, progress);
    return open_pyramid(source, xml);
}

std::unique_ptr<VoxelSource> open_pyramid_source(const std::string& path,
                                                 const LoadOptions& options,
                                                 const BdvProgress& progress) {
    std::unique_ptr<VoxelSource> source = open_source(path, options);
    if (dynamic_cast<const InMemorySource*>(source.get())) return source;
    std::shared_ptr<const VoxelSource> pyramid =
        ensure_pyramid(std::shared_ptr<const VoxelSource>(std::move(source)), path, progress);
    return std::make_unique<BrickCache>(std::move(pyramid), memory_budget_of(options));
}

}  // namespace volpaint
