#pragma once
// HDF5 through one adapter: files, datasets read and written by hyperslab, attributes. Only
// hdf5_file.cpp includes hdf5.h. Every failure throws VolumeError naming the file, the object
// and HDF5's own reason (its error stack is never printed).
#include <cstddef>
#include <cstdint>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "common/volume/volume.h"

namespace volpaint::hdf5 {

// Sizes and positions along a dataset's axes, slowest first (C order, as HDF5 lists them).
using Extent = std::vector<std::int64_t>;

struct DatasetShape {
    Extent dims;
    Extent chunk;                  // empty: contiguous
    std::optional<DataType> type;  // nullopt: a type volpaint does not read
    std::string type_text;         // "16-bit signed integer": how errors name the type
};

class Handle;  // an HDF5 identifier, closed with its kind's close function

class Dataset {
  public:
    Dataset(std::string file, std::string name, std::shared_ptr<Handle> id);
    const std::string& name() const { return name_; }
    DatasetShape shape() const;
    // The hyperslab [offset, offset + count) into `out`, as elements of `as` (HDF5 converts from
    // the file's type: byte order, width), C order. RGB24 reads bytes.
    void read(const Extent& offset, const Extent& count, DataType as,
              std::span<std::byte> out) const;
    void write(const Extent& offset, const Extent& count, DataType as,
               std::span<const std::byte> in) const;

    std::optional<std::string> string_attribute(const std::string& attribute) const;
    std::optional<std::int64_t> int_attribute(const std::string& attribute) const;
    void set_int_attribute(const std::string& attribute, std::int64_t value) const;

  private:
    friend class File;
    std::string file_, name_;
    std::shared_ptr<Handle> id_;
};

class File {
  public:
    enum class Mode { Read, ReadWrite, Create };  // Create truncates
    File(const std::string& path, Mode mode);
    const std::string& path() const { return path_; }

    // Every dataset in the file, as "/group/name", in HDF5's order.
    std::vector<std::string> datasets() const;
    bool has(const std::string& object) const;  // a group or dataset at this path
    Dataset dataset(const std::string& name) const;
    // A chunked dataset of `type` (groups on the way are made), uncompressed, its chunks placed
    // when it is made and never filled: a write then changes no metadata, so a file cut off
    // between two flushes still opens.
    Dataset create_dataset(const std::string& name, const Extent& dims, const Extent& chunk,
                           DataType type) const;
    // A small dataset written whole (BigDataViewer's resolutions and subdivisions).
    void write_small(const std::string& name, const Extent& dims, DataType type,
                     std::span<const std::byte> data) const;
    // A small dataset read whole, converted to double.
    std::vector<double> read_small(const std::string& name, Extent* dims = nullptr) const;

    std::optional<std::string> string_attribute(const std::string& object,
                                                const std::string& attribute) const;
    void set_string_attribute(const std::string& object, const std::string& attribute,
                              const std::string& value) const;
    std::optional<double> double_attribute(const std::string& object,
                                           const std::string& attribute) const;
    void set_double_attribute(const std::string& object, const std::string& attribute,
                              double value) const;
    // Writes everything HDF5 holds for the file to it.
    void flush() const;

  private:
    std::string path_;
    std::shared_ptr<Handle> id_;
};

}  // namespace volpaint::hdf5
