#include "common/volume/hdf5_file.h"

#include <hdf5.h>

#include <filesystem>
#include <mutex>
#include <type_traits>
#include <utility>

#include "common/base/volume_error.h"

namespace volpaint::hdf5 {

namespace {

// Debian's libhdf5 is the serial build, made without --enable-threadsafe: two threads inside the
// library at once corrupt its global state (the open-object tables, the error stack, the chunk
// caches), even on different files. VoxelSource::read must be safe from several threads, so every
// call into HDF5 holds this one lock of the process; it is recursive because a call that fails
// walks the error stack while holding it. The lock is process-wide because the library's state is.
std::recursive_mutex& library_mutex() {
    static std::recursive_mutex mutex;
    return mutex;
}

// Holds the library lock and silences HDF5's automatic printing of its error stack (the library
// prints to stderr by default; volpaint turns the stack into one VolumeError instead).
class Lock {
  public:
    Lock() { H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr); }

  private:
    std::scoped_lock<std::recursive_mutex> lock_{library_mutex()};
};

herr_t collect_message(unsigned, const H5E_error2_t* error, void* data) {
    auto* messages = static_cast<std::vector<std::string>*>(data);
    if (error->desc && *error->desc) messages->emplace_back(error->desc);
    return 0;
}

// HDF5's error stack in a few words: its two most specific messages, innermost last.
std::string stack_reason() {
    std::vector<std::string> messages;
    H5Ewalk2(H5E_DEFAULT, H5E_WALK_UPWARD, collect_message, &messages);
    H5Eclear2(H5E_DEFAULT);
    if (messages.empty()) return "HDF5 gave no reason";
    std::string reason = messages.size() > 1 ? messages[1] + ": " + messages[0] : messages[0];
    return reason;
}

[[noreturn]] void fail(const std::string& file, const std::string& object,
                       const std::string& what) {
    const std::string where = object.empty() ? "" : object + ": ";
    throw VolumeError(file, where + what + " (" + stack_reason() + ")");
}

// A type's HDF5 names: in memory (native), and on disk (little-endian, as BigDataViewer's own
// writer leaves it on x86).
struct TypePair {
    hid_t memory, file;
};
TypePair hdf5_types(DataType type) {
    switch (type) {
        case DataType::UInt8:
        case DataType::RGB24:
            return {H5T_NATIVE_UINT8, H5T_STD_U8LE};
        case DataType::Int8:
            return {H5T_NATIVE_INT8, H5T_STD_I8LE};
        case DataType::UInt16:
            return {H5T_NATIVE_UINT16, H5T_STD_U16LE};
        case DataType::Int16:
            return {H5T_NATIVE_INT16, H5T_STD_I16LE};
        case DataType::UInt32:
            return {H5T_NATIVE_UINT32, H5T_STD_U32LE};
        case DataType::Int32:
            return {H5T_NATIVE_INT32, H5T_STD_I32LE};
        case DataType::Float32:
            return {H5T_NATIVE_FLOAT, H5T_IEEE_F32LE};
        case DataType::Float64:
            return {H5T_NATIVE_DOUBLE, H5T_IEEE_F64LE};
    }
    return {H5T_NATIVE_UINT8, H5T_STD_U8LE};
}
hid_t memory_type(DataType type) {
    return hdf5_types(type).memory;
}
hid_t file_type(DataType type) {
    return hdf5_types(type).file;
}

std::size_t element_size(DataType type) {
    return type == DataType::RGB24 ? 1 : bytes_per_voxel(type);
}

std::int64_t element_count(const Extent& count) {
    std::int64_t n = 1;
    for (const auto c : count) n *= c;
    return n;
}

// The stored type as volpaint names it, or nullopt, and how errors say it.
std::pair<std::optional<DataType>, std::string> describe_type(hid_t type) {
    const H5T_class_t kind = H5Tget_class(type);
    const std::size_t size = H5Tget_size(type);
    const std::string bits = std::to_string(size * 8) + "-bit ";
    if (kind == H5T_INTEGER) {
        const bool is_signed = H5Tget_sign(type) == H5T_SGN_2;
        const std::string text = bits + (is_signed ? "signed" : "unsigned") + " integer";
        if (size == 1) return {is_signed ? DataType::Int8 : DataType::UInt8, text};
        if (size == 2) return {is_signed ? DataType::Int16 : DataType::UInt16, text};
        if (size == 4) return {is_signed ? DataType::Int32 : DataType::UInt32, text};
        return {std::nullopt, text};
    }
    if (kind == H5T_FLOAT) {
        const std::string text = bits + "float";
        if (size == 4) return {DataType::Float32, text};
        if (size == 8) return {DataType::Float64, text};
        return {std::nullopt, text};
    }
    if (kind == H5T_STRING) return {std::nullopt, "string"};
    if (kind == H5T_COMPOUND) return {std::nullopt, "compound (e.g. complex numbers)"};
    if (kind == H5T_ENUM) return {std::nullopt, "enumeration"};
    if (kind == H5T_ARRAY) return {std::nullopt, "array"};
    return {std::nullopt, "an unusual HDF5 type (class " + std::to_string(kind) + ")"};
}

std::vector<hsize_t> to_hsize(const Extent& e) {
    return std::vector<hsize_t>(e.begin(), e.end());
}

}  // namespace

// An identifier and its close function; the close holds the library lock too.
class Handle {
  public:
    Handle(hid_t id, herr_t (*close)(hid_t)) : id_(id), close_(close) {}
    ~Handle() {
        Lock lock;
        close_(id_);
    }
    Handle(const Handle&) = delete;
    Handle& operator=(const Handle&) = delete;
    hid_t get() const { return id_; }

  private:
    hid_t id_;
    herr_t (*close_)(hid_t);
};

namespace {

// Closes on scope exit; for identifiers a call makes and drops while it holds the lock.
class Scoped {
  public:
    Scoped(hid_t id, herr_t (*close)(hid_t)) : id_(id), close_(close) {}
    Scoped(Scoped&& other) noexcept : id_(std::exchange(other.id_, -1)), close_(other.close_) {}
    Scoped& operator=(Scoped&&) = delete;
    ~Scoped() {
        if (id_ >= 0) close_(id_);
    }
    hid_t get() const { return id_; }

  private:
    hid_t id_;
    herr_t (*close_)(hid_t);
};

void check_box(const std::string& file, const std::string& name, hid_t dataset,
               const Extent& offset, const Extent& count, std::size_t bytes, DataType as) {
    const Scoped space(H5Dget_space(dataset), H5Sclose);
    const int rank = H5Sget_simple_extent_ndims(space.get());
    if (rank < 0 || static_cast<std::size_t>(rank) != offset.size() ||
        offset.size() != count.size())
        throw VolumeError(file, name + ": a box of " + std::to_string(offset.size()) +
                                    " axes asked of a dataset of " + std::to_string(rank));
    if (bytes != static_cast<std::size_t>(element_count(count)) * element_size(as))
        throw VolumeError(file, name + ": the buffer does not fit the box");
}

Scoped select(const std::string& file, const std::string& name, hid_t dataset, const Extent& offset,
              const Extent& count) {
    Scoped space(H5Dget_space(dataset), H5Sclose);
    const auto start = to_hsize(offset), size = to_hsize(count);
    if (H5Sselect_hyperslab(space.get(), H5S_SELECT_SET, start.data(), nullptr, size.data(),
                            nullptr) < 0)
        fail(file, name, "cannot select the box");
    return space;
}

}  // namespace

Dataset::Dataset(std::string file, std::string name, std::shared_ptr<Handle> id)
    : file_(std::move(file)), name_(std::move(name)), id_(std::move(id)) {}

DatasetShape Dataset::shape() const {
    Lock lock;
    DatasetShape shape;
    const Scoped space(H5Dget_space(id_->get()), H5Sclose);
    const int rank = H5Sget_simple_extent_ndims(space.get());
    if (rank < 0) fail(file_, name_, "cannot read the dataset's shape");
    std::vector<hsize_t> dims(static_cast<std::size_t>(rank));
    H5Sget_simple_extent_dims(space.get(), dims.data(), nullptr);
    shape.dims.assign(dims.begin(), dims.end());
    const Scoped plist(H5Dget_create_plist(id_->get()), H5Pclose);
    if (H5Pget_layout(plist.get()) == H5D_CHUNKED) {
        std::vector<hsize_t> chunk(static_cast<std::size_t>(rank));
        H5Pget_chunk(plist.get(), rank, chunk.data());
        shape.chunk.assign(chunk.begin(), chunk.end());
    }
    const Scoped type(H5Dget_type(id_->get()), H5Tclose);
    std::tie(shape.type, shape.type_text) = describe_type(type.get());
    return shape;
}

namespace {

// One hyperslab between the dataset and memory, either way.
template <typename Bytes>
void transfer(const std::string& file, const std::string& name, hid_t dataset, const Extent& offset,
              const Extent& count, DataType as, Bytes bytes) {
    check_box(file, name, dataset, offset, count, bytes.size(), as);
    const Scoped file_space = select(file, name, dataset, offset, count);
    const auto size = to_hsize(count);
    const Scoped memory(H5Screate_simple(static_cast<int>(size.size()), size.data(), nullptr),
                        H5Sclose);
    constexpr bool reading = !std::is_const_v<typename Bytes::element_type>;
    herr_t status = 0;
    if constexpr (reading)
        status = H5Dread(dataset, memory_type(as), memory.get(), file_space.get(), H5P_DEFAULT,
                         bytes.data());
    else
        status = H5Dwrite(dataset, memory_type(as), memory.get(), file_space.get(), H5P_DEFAULT,
                          bytes.data());
    if (status < 0) fail(file, name, reading ? "cannot read voxels" : "cannot write voxels");
}

}  // namespace

void Dataset::read(const Extent& offset, const Extent& count, DataType as,
                   std::span<std::byte> out) const {
    Lock lock;
    transfer(file_, name_, id_->get(), offset, count, as, out);
}

void Dataset::write(const Extent& offset, const Extent& count, DataType as,
                    std::span<const std::byte> in) const {
    Lock lock;
    transfer(file_, name_, id_->get(), offset, count, as, in);
}

namespace {

// The attribute, or nullopt where the object has none.
std::optional<Scoped> open_attribute(const std::string& file, hid_t location,
                                     const std::string& object, const std::string& attribute) {
    if (H5Aexists_by_name(location, object.c_str(), attribute.c_str(), H5P_DEFAULT) <= 0) {
        H5Eclear2(H5E_DEFAULT);
        return std::nullopt;
    }
    Scoped attr(
        H5Aopen_by_name(location, object.c_str(), attribute.c_str(), H5P_DEFAULT, H5P_DEFAULT),
        H5Aclose);
    if (attr.get() < 0) fail(file, object, "cannot open attribute " + attribute);
    return attr;
}

std::optional<std::string> read_string_attribute(const std::string& file, hid_t location,
                                                 const std::string& object,
                                                 const std::string& attribute) {
    const auto opened = open_attribute(file, location, object, attribute);
    if (!opened) return std::nullopt;
    const Scoped& attr = *opened;
    const Scoped type(H5Aget_type(attr.get()), H5Tclose);
    if (H5Tget_class(type.get()) != H5T_STRING)
        throw VolumeError(file, object + ": attribute " + attribute + " is not a string");
    if (H5Tis_variable_str(type.get()) > 0) {
        const Scoped memory(H5Tcopy(H5T_C_S1), H5Tclose);
        H5Tset_size(memory.get(), H5T_VARIABLE);
        H5Tset_cset(memory.get(), H5Tget_cset(type.get()));
        char* text = nullptr;
        if (H5Aread(attr.get(), memory.get(), &text) < 0)
            fail(file, object, "cannot read attribute " + attribute);
        std::string value = text ? text : "";
        H5free_memory(text);
        return value;
    }
    const std::size_t size = H5Tget_size(type.get());
    std::string value(size, '\0');
    const Scoped memory(H5Tcopy(H5T_C_S1), H5Tclose);
    H5Tset_size(memory.get(), size);
    if (H5Aread(attr.get(), memory.get(), value.data()) < 0)
        fail(file, object, "cannot read attribute " + attribute);
    value.resize(value.find('\0') == std::string::npos ? size : value.find('\0'));
    return value;
}

template <typename T>
std::optional<T> read_number_attribute(const std::string& file, hid_t location,
                                       const std::string& object, const std::string& attribute,
                                       hid_t memory) {
    const auto attr = open_attribute(file, location, object, attribute);
    if (!attr) return std::nullopt;
    T value{};
    if (H5Aread(attr->get(), memory, &value) < 0)
        fail(file, object, "cannot read attribute " + attribute);
    return value;
}

// Replaces the attribute: deleting first lets its type change; the same type is rewritten in
// place, so a file whose progress attributes move keeps its layout.
void write_attribute(const std::string& file, hid_t location, const std::string& object,
                     const std::string& attribute, hid_t stored, hid_t memory, const void* value) {
    const bool exists =
        H5Aexists_by_name(location, object.c_str(), attribute.c_str(), H5P_DEFAULT) > 0;
    H5Eclear2(H5E_DEFAULT);
    hid_t id = -1;
    if (exists) {
        id = H5Aopen_by_name(location, object.c_str(), attribute.c_str(), H5P_DEFAULT, H5P_DEFAULT);
    } else {
        const Scoped scalar(H5Screate(H5S_SCALAR), H5Sclose);
        id = H5Acreate_by_name(location, object.c_str(), attribute.c_str(), stored, scalar.get(),
                               H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
    }
    const Scoped attr(id, H5Aclose);
    if (attr.get() < 0 || H5Awrite(attr.get(), memory, value) < 0)
        fail(file, object, "cannot write attribute " + attribute);
}

herr_t collect_dataset(hid_t group, const char* name, const H5L_info_t*, void* data) {
    const hid_t object = H5Oopen(group, name, H5P_DEFAULT);
    if (object < 0) {
        H5Eclear2(H5E_DEFAULT);
        return 0;
    }
    if (H5Iget_type(object) == H5I_DATASET)
        static_cast<std::vector<std::string>*>(data)->push_back(std::string("/") + name);
    H5Oclose(object);
    return 0;
}

}  // namespace

std::optional<std::string> Dataset::string_attribute(const std::string& attribute) const {
    Lock lock;
    return read_string_attribute(file_, id_->get(), ".", attribute);
}

std::optional<std::int64_t> Dataset::int_attribute(const std::string& attribute) const {
    Lock lock;
    return read_number_attribute<std::int64_t>(file_, id_->get(), ".", attribute, H5T_NATIVE_INT64);
}

void Dataset::set_int_attribute(const std::string& attribute, std::int64_t value) const {
    Lock lock;
    write_attribute(file_, id_->get(), ".", attribute, H5T_STD_I64LE, H5T_NATIVE_INT64, &value);
}

File::File(const std::string& path, Mode mode) : path_(path) {
    Lock lock;
    if (mode != Mode::Create) {
        std::error_code error;
        if (!std::filesystem::is_regular_file(path, error)) throw VolumeError(path, "no such file");
        if (H5Fis_hdf5(path.c_str()) <= 0) {
            H5Eclear2(H5E_DEFAULT);
            throw VolumeError(path, "not an HDF5 file (no HDF5 signature)");
        }
    }
    hid_t id = -1;
    if (mode == Mode::Create)
        id = H5Fcreate(path.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT);
    else
        id = H5Fopen(path.c_str(), mode == Mode::Read ? H5F_ACC_RDONLY : H5F_ACC_RDWR, H5P_DEFAULT);
    if (id < 0) fail(path, "", mode == Mode::Create ? "cannot create" : "cannot open");
    id_ = std::make_shared<Handle>(id, H5Fclose);
}

std::vector<std::string> File::datasets() const {
    Lock lock;
    std::vector<std::string> names;
    if (H5Lvisit(id_->get(), H5_INDEX_NAME, H5_ITER_INC, collect_dataset, &names) < 0)
        fail(path_, "", "cannot list the datasets");
    return names;
}

bool File::has(const std::string& object) const {
    Lock lock;
    // Each link on the way must exist before the next is asked about (HDF5's rule).
    std::string prefix;
    std::size_t at = 0;
    while (at != std::string::npos) {
        const std::size_t next = object.find('/', at + 1);
        prefix = object.substr(0, next);
        at = next;
        if (prefix.empty() || prefix == "/") continue;
        if (H5Lexists(id_->get(), prefix.c_str(), H5P_DEFAULT) <= 0) {
            H5Eclear2(H5E_DEFAULT);
            return false;
        }
    }
    return true;
}

Dataset File::dataset(const std::string& name) const {
    Lock lock;
    if (!has(name)) throw VolumeError(path_, "no dataset " + name);
    // A bigger chunk cache than HDF5's 1 MiB: a box read across several compressed chunks then
    // inflates each of them once. HDF5's own preemption weight (0.75): with 1.0 (fully read
    // chunks first out), reading a 1024^3 file once in 64-plane windows held 2.2 GB of chunks in
    // HDF5 and took 39 s; with 0.75, 0.43 GB peak and 12 s.
    const Scoped access(H5Pcreate(H5P_DATASET_ACCESS), H5Pclose);
    H5Pset_chunk_cache(access.get(), 12421, 16u << 20, 0.75);
    const hid_t id = H5Dopen2(id_->get(), name.c_str(), access.get());
    if (id < 0) fail(path_, name, "cannot open the dataset");
    return Dataset(path_, name, std::make_shared<Handle>(id, H5Dclose));
}

Dataset File::create_dataset(const std::string& name, const Extent& dims, const Extent& chunk,
                             DataType type) const {
    Lock lock;
    const auto size = to_hsize(dims), chunk_size = to_hsize(chunk);
    const Scoped space(H5Screate_simple(static_cast<int>(size.size()), size.data(), nullptr),
                       H5Sclose);
    const Scoped links(H5Pcreate(H5P_LINK_CREATE), H5Pclose);
    H5Pset_create_intermediate_group(links.get(), 1);
    const Scoped create(H5Pcreate(H5P_DATASET_CREATE), H5Pclose);
    H5Pset_chunk(create.get(), static_cast<int>(chunk_size.size()), chunk_size.data());
    H5Pset_alloc_time(create.get(), H5D_ALLOC_TIME_EARLY);
    H5Pset_fill_time(create.get(), H5D_FILL_TIME_NEVER);
    H5Pset_obj_track_times(create.get(), 0);  // no time stamps: a rerun writes the same bytes
    const hid_t id = H5Dcreate2(id_->get(), name.c_str(), file_type(type), space.get(), links.get(),
                                create.get(), H5P_DEFAULT);
    if (id < 0) fail(path_, name, "cannot create the dataset");
    return Dataset(path_, name, std::make_shared<Handle>(id, H5Dclose));
}

void File::write_small(const std::string& name, const Extent& dims, DataType type,
                       std::span<const std::byte> data) const {
    Lock lock;
    const auto size = to_hsize(dims);
    const Scoped space(H5Screate_simple(static_cast<int>(size.size()), size.data(), nullptr),
                       H5Sclose);
    const Scoped links(H5Pcreate(H5P_LINK_CREATE), H5Pclose);
    H5Pset_create_intermediate_group(links.get(), 1);
    const Scoped create(H5Pcreate(H5P_DATASET_CREATE), H5Pclose);
    H5Pset_obj_track_times(create.get(), 0);
    const Scoped id(H5Dcreate2(id_->get(), name.c_str(), file_type(type), space.get(), links.get(),
                               create.get(), H5P_DEFAULT),
                    H5Dclose);
    if (id.get() < 0 ||
        H5Dwrite(id.get(), memory_type(type), H5S_ALL, H5S_ALL, H5P_DEFAULT, data.data()) < 0)
        fail(path_, name, "cannot write the dataset");
}

std::vector<double> File::read_small(const std::string& name, Extent* dims) const {
    Lock lock;
    const Dataset set = dataset(name);
    const DatasetShape shape = set.shape();
    if (!shape.type)
        throw VolumeError(path_, name + ": holds " + shape.type_text + ", not numbers");
    const std::int64_t count = element_count(shape.dims);
    if (count > (1 << 20)) throw VolumeError(path_, name + ": too large for a table");
    std::vector<double> values(static_cast<std::size_t>(count));
    if (count > 0 && H5Dread(set.id_->get(), H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT,
                             values.data()) < 0)
        fail(path_, name, "cannot read the dataset");
    if (dims) *dims = shape.dims;
    return values;
}

std::optional<std::string> File::string_attribute(const std::string& object,
                                                  const std::string& attribute) const {
    Lock lock;
    if (!has(object)) return std::nullopt;
    return read_string_attribute(path_, id_->get(), object, attribute);
}

void File::set_string_attribute(const std::string& object, const std::string& attribute,
                                const std::string& value) const {
    Lock lock;
    const Scoped type(H5Tcopy(H5T_C_S1), H5Tclose);
    H5Tset_size(type.get(), value.size() + 1);
    if (H5Aexists_by_name(id_->get(), object.c_str(), attribute.c_str(), H5P_DEFAULT) > 0)
        H5Adelete_by_name(id_->get(), object.c_str(), attribute.c_str(), H5P_DEFAULT);
    H5Eclear2(H5E_DEFAULT);
    write_attribute(path_, id_->get(), object, attribute, type.get(), type.get(), value.c_str());
}

std::optional<double> File::double_attribute(const std::string& object,
                                             const std::string& attribute) const {
    Lock lock;
    if (!has(object)) return std::nullopt;
    return read_number_attribute<double>(path_, id_->get(), object, attribute, H5T_NATIVE_DOUBLE);
}

void File::set_double_attribute(const std::string& object, const std::string& attribute,
                                double value) const {
    Lock lock;
    write_attribute(path_, id_->get(), object, attribute, H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE,
                    &value);
}

void File::flush() const {
    Lock lock;
    if (H5Fflush(id_->get(), H5F_SCOPE_GLOBAL) < 0) fail(path_, "", "cannot write to the file");
}

}  // namespace volpaint::hdf5
