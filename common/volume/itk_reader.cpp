#include "common/volume/itk_reader.h"

#if VOLPAINT_WITH_ITK

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <limits>
#include <optional>
#include <set>
#include <string_view>
#include <tuple>
#include <vector>

#include <gdcmAttribute.h>
#include <gdcmReader.h>
#include <itkGDCMImageIO.h>
#include <itkGDCMSeriesFileNames.h>
#include <itkImageFileReader.h>
#include <itkImageSeriesReader.h>
#include <itkMetaDataObject.h>
#include <itkMetaImageIO.h>
#include <itkNiftiImageIO.h>
#include <itkNrrdImageIO.h>
#include <itkTIFFImageIO.h>
#include <itkVectorImage.h>

#include "common/base/volume_error.h"
#include "common/volume/child_read.h"
#include "common/volume/dicom_meta.h"
#include "common/volume/metaimage_files.h"
#include "common/volume/nrrd_data_files.h"
#include "common/volume/nrrd_header.h"
#include "common/volume/orientation.h"
#include "common/volume/tiff_pages.h"
#include "common/volume/volume_limits.h"
#include "common/volume/voxel_codec.h"

namespace volpaint {

namespace {

// Float voxels with any number of components: ITK converts every stored type (and RGB) into it,
// and its buffer is laid out as a Volume's (components fastest, then x, y, z).
using ItkVolume = itk::VectorImage<float, 3>;

itk::ImageIOBase::Pointer image_io_for(ItkFormat format) {
    switch (format) {
        case ItkFormat::Dicom:
            return itk::GDCMImageIO::New().GetPointer();
        case ItkFormat::Nrrd:
            return itk::NrrdImageIO::New().GetPointer();
        case ItkFormat::MetaImage:
            return itk::MetaImageIO::New().GetPointer();
        case ItkFormat::Analyze:
            return itk::NiftiImageIO::New().GetPointer();
        case ItkFormat::Tiff:
            return itk::TIFFImageIO::New().GetPointer();
    }
    return {};
}

// The stored type of one of ITK's component types; none for 64-bit integers, which no stored
// type holds exactly.
std::optional<DataType> stored_type_of(itk::IOComponentEnum component) {
    using C = itk::IOComponentEnum;
    switch (component) {
        case C::UCHAR:
            return DataType::UInt8;
        case C::CHAR:
            return DataType::Int8;
        case C::USHORT:
            return DataType::UInt16;
        case C::SHORT:
            return DataType::Int16;
        case C::UINT:
            return DataType::UInt32;
        case C::INT:
            return DataType::Int32;
        case C::FLOAT:
            return DataType::Float32;
        case C::DOUBLE:
            return DataType::Float64;
        default:
            return std::nullopt;
    }
}

DataType data_type_of(itk::IOComponentEnum component, int channels) {
    if (channels == 3 && component == itk::IOComponentEnum::UCHAR) return DataType::RGB24;
    // 64-bit integers arrive as float32 like everything else, through a double.
    return stored_type_of(component).value_or(DataType::Float64);
}

std::size_t component_bytes(itk::IOComponentEnum component) {
    using C = itk::IOComponentEnum;
    switch (component) {
        case C::UCHAR:
        case C::CHAR:
            return 1;
        case C::USHORT:
        case C::SHORT:
            return 2;
        case C::UINT:
        case C::INT:
        case C::FLOAT:
            return 4;
        default:
            return 8;
    }
}

// What volpaint asks of a DICOM file's data set before GDCM makes an image of it, read by GDCM's
// plain parser up to the pixel data (whose value it skips).
struct DicomFacts {
    bool readable = false;  // GDCM parsed the data set
    bool compressed = false;
    bool has_pixels = false;
    bool has_frame_count = false;
    int bits_allocated = 0;
    std::string sop_class, photometric;
    std::optional<std::pair<float, float>> window;  // the first WindowCenter, WindowWidth
};

std::string text_of(const gdcm::DataSet& ds, gdcm::Tag tag) {
    if (!ds.FindDataElement(tag)) return {};
    const gdcm::ByteValue* value = ds.GetDataElement(tag).GetByteValue();
    if (!value) return {};
    std::string text(value->GetPointer(), value->GetLength());
    while (!text.empty() && (text.back() == ' ' || text.back() == '\0')) text.pop_back();
    return text;
}

// The first of a DS value's numbers (WindowCenter may list several presets).
std::optional<float> first_number(const std::string& text) {
    if (text.empty()) return std::nullopt;
    char* end = nullptr;
    const float value = std::strtof(text.c_str(), &end);
    if (end == text.c_str() || !std::isfinite(value)) return std::nullopt;
    return value;
}

DicomFacts dicom_facts(const std::string& file) {
    gdcm::Reader reader;
    reader.SetFileName(file.c_str());
    const gdcm::Tag pixel_data(0x7fe0, 0x0010);
    DicomFacts facts;
    if (!reader.ReadUpToTag(pixel_data, {pixel_data})) return facts;  // GDCM's read will say why
    facts.readable = true;
    const gdcm::TransferSyntax& syntax = reader.GetFile().GetHeader().GetDataSetTransferSyntax();
    facts.compressed =
        syntax.IsEncapsulated() || syntax == gdcm::TransferSyntax::DeflatedExplicitVRLittleEndian;
    const gdcm::DataSet& ds = reader.GetFile().GetDataSet();
    // The read stops at the pixel data's tag, or runs to the end (a position of -1) without one;
    // float and double pixel data come before it.
    facts.has_pixels = reader.GetStreamCurrentPosition() != static_cast<std::size_t>(-1) ||
                       ds.FindDataElement(gdcm::Tag(0x7fe0, 0x0008)) ||
                       ds.FindDataElement(gdcm::Tag(0x7fe0, 0x0009));
    facts.has_frame_count = ds.FindDataElement(gdcm::Tag(0x0028, 0x0008));
    gdcm::Attribute<0x0028, 0x0100> bits{};
    bits.SetFromDataSet(ds);
    facts.bits_allocated = bits.GetValue();
    facts.sop_class = text_of(ds, gdcm::Tag(0x0008, 0x0016));
    facts.photometric = text_of(ds, gdcm::Tag(0x0028, 0x0004));
    const auto centre = first_number(text_of(ds, gdcm::Tag(0x0028, 0x1050)));
    const auto width = first_number(text_of(ds, gdcm::Tag(0x0028, 0x1051)));
    if (centre && width && *width > 0) facts.window = std::pair{*centre, *width};
    return facts;
}

constexpr const char* kRtDoseStorage = "1.2.840.10008.5.1.4.1.1.481.2";

// What volpaint does not read, refused by name before GDCM is given it; GDCM's own answer to
// some of them is a failed assertion or voxels read from the wrong bytes.
void check_dicom_supported(const DicomFacts& facts, const std::string& file) {
    if (!facts.readable) return;  // GDCM's read says why
    const auto refuse = [&](const std::string& why) {
        throw VolumeError(file, "unsupported DICOM: " + why);
    };
    if (!facts.has_pixels)
        refuse("no pixel data (SOP class " +
               (facts.sop_class.empty() ? std::string("not given") : facts.sop_class) +
               "): a plan, structure set, report or other object that is not an image");
    if (facts.bits_allocated == 1)
        refuse(
            "1-bit pixels (BitsAllocated 1, a segmentation or overlay bitmap); volpaint reads "
            "8-, 16- and 32-bit pixels");
    if (facts.sop_class == kRtDoseStorage && !facts.has_frame_count)
        refuse("an RT Dose without NumberOfFrames (0028,0008), which GDCM cannot place in 3-D");
    if (!facts.compressed && facts.photometric.starts_with("YBR_") &&
        facts.photometric.find("422") != std::string::npos)
        refuse("uncompressed " + facts.photometric +
               " pixels (two chroma samples shared by each pair of pixels)");
}

// Uncompressed DICOM keeps every pixel in the file: one shorter than its pixels is truncated
// (GDCM would read the missing part as zeros without a word).
void check_dicom_pixel_bytes(const itk::GDCMImageIO& io, const std::vector<std::string>& files,
                             const DicomFacts& facts) {
    if (!facts.readable || facts.compressed) return;  // GDCM's read or the decoder says why
    std::uintmax_t pixel_bytes =
        io.GetNumberOfComponents() * component_bytes(io.GetInternalComponentType());
    for (unsigned axis = 0; axis < io.GetNumberOfDimensions(); ++axis)
        pixel_bytes *= io.GetDimensions(axis);
    for (const auto& file : files)
        if (std::filesystem::file_size(file) < pixel_bytes)
            throw VolumeError(file, "truncated: its pixels need " + std::to_string(pixel_bytes) +
                                        " bytes, the file holds " +
                                        std::to_string(std::filesystem::file_size(file)));
}

// GDCM aborts on a file cut before its pixels: refuse those by name before it opens them. A data
// set in another VR form than its syntax says takes GDCM seconds per read: refused as well.
void check_dicom_complete(const std::filesystem::path& file) {
    std::ifstream in(file, std::ios::binary);
    std::vector<std::uint8_t> head(kDicomProbeBytes);
    in.read(reinterpret_cast<char*>(head.data()), static_cast<std::streamsize>(head.size()));
    head.resize(static_cast<std::size_t>(in.gcount()));
    if (auto reason = dicom_truncation(head, std::filesystem::file_size(file)))
        throw VolumeError(file.string(), *reason);
    if (dicom_implicit_under_explicit(head))
        throw VolumeError(file.string(),
                          "unsupported DICOM: its data set is implicit VR, but its meta header "
                          "names an explicit-VR transfer syntax; save it again with a DICOM tool");
}

void check_folder_meta_headers(const std::string& folder) {
    for (const auto& entry : std::filesystem::directory_iterator(folder))
        if (entry.is_regular_file()) check_dicom_complete(entry.path());
}

// A DICOM file of the folder that GDCM could not place in any series (a damaged header) would
// leave a hole in the volume: refuse it by name.
void check_no_dicom_left_out(const std::string& folder, itk::GDCMSeriesFileNames& names) {
    std::set<std::filesystem::path> placed;
    for (const auto& uid : names.GetSeriesUIDs())
        for (const auto& file : names.GetFileNames(uid)) placed.insert(file);
    for (const auto& entry : std::filesystem::directory_iterator(folder)) {
        if (!entry.is_regular_file() || placed.count(entry.path())) continue;
        std::ifstream in(entry.path(), std::ios::binary);
        char mark[132] = {};
        if (in.read(mark, sizeof mark) && std::string_view(mark + 128, 4) == "DICM")
            throw VolumeError(entry.path().string(),
                              "a DICOM file in the series folder that GDCM cannot read");
    }
}

// Every data file a MetaImage names, checked before MetaIO reads it (metaimage_files.h).
void check_metaimage_data(itk::MetaImageIO& io, const std::string& path,
                          const LoadOptions& options) {
    const MetaImage& meta = *io.GetMetaImagePointer();
    MetaImageVoxels voxels{
        .dims = {},
        .voxel_bytes = io.GetNumberOfComponents() * component_bytes(io.GetComponentType()),
        .binary = meta.BinaryData(),
        .header_size = meta.HeaderSize()};
    for (unsigned axis = 0; axis < io.GetNumberOfDimensions(); ++axis)
        voxels.dims.push_back(static_cast<std::int64_t>(io.GetDimensions(axis)));
    check_metaimage_files(path, voxels, options.allow_outside_data_files);
}

// NRRD's reader allocates and fills the buffer its header declares before it finds the data
// short (a 32 KB file claiming 800^3 doubles would take 4 GB): compare the two first.
void check_nrrd_bytes(const itk::ImageIOBase& io, const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    std::vector<std::uint8_t> head(kNrrdHeaderProbeBytes);
    in.read(reinterpret_cast<char*>(head.data()), static_cast<std::streamsize>(head.size()));
    head.resize(static_cast<std::size_t>(in.gcount()));
    const NrrdLayout layout = parse_nrrd_layout(head, path);
    if (layout.several_files) return;  // each file is a slab; teem checks each
    std::filesystem::path data = path;
    if (!layout.data_file.empty())
        data = std::filesystem::path(path).parent_path() / layout.data_file;
    const auto why =
        nrrd_shortfall(layout, io.GetImageSizeInBytes(), component_bytes(io.GetComponentType()),
                       std::filesystem::file_size(data));
    if (why) throw VolumeError(data.string(), *why);
}

// Slices GDCM or a TIFF folder stacked unevenly (a missing slice) would stretch the volume.
void check_even_slices(const ItkVolume& image, const std::string& path) {
    double deviation = 0;
    if (!itk::ExposeMetaData<double>(image.GetMetaDataDictionary(),
                                     "ITK_non_uniform_sampling_deviation", deviation))
        return;
    if (deviation > 0.01 * image.GetSpacing()[2])
        throw VolumeError(path, "slices are not evenly spaced (deviation " +
                                    std::to_string(deviation) +
                                    " mm): a slice is missing or the series mixes stacks");
}

std::string series_list(const itk::GDCMSeriesFileNames& names,
                        const std::vector<std::string>& uids) {
    std::string list;
    for (const auto& uid : uids) {
        auto& self = const_cast<itk::GDCMSeriesFileNames&>(names);  // GetFileNames is not const
        list += "\n  " + uid + " (" + std::to_string(self.GetFileNames(uid).size()) + " files)";
    }
    return list;
}

// The files of one series, sorted by GDCM along the slice normal (ImagePositionPatient).
std::vector<std::string> dicom_series_files(const std::string& folder, const std::string& wanted) {
    check_folder_meta_headers(folder);
    auto names = itk::GDCMSeriesFileNames::New();
    names->SetUseSeriesDetails(true);  // split series that mix orientations or sizes
    names->SetDirectory(folder);
    const std::vector<std::string> uids = names->GetSeriesUIDs();
    if (uids.empty()) throw VolumeError(folder, "no DICOM series in this folder");
    check_no_dicom_left_out(folder, *names);
    if (!wanted.empty()) {
        if (std::find(uids.begin(), uids.end(), wanted) == uids.end())
            throw VolumeError(folder, "no DICOM series " + wanted +
                                          " here; the folder holds:" + series_list(*names, uids));
        return names->GetFileNames(wanted);
    }
    if (uids.size() > 1)
        throw VolumeError(folder, std::to_string(uids.size()) +
                                      " DICOM series in this folder; choose one with "
                                      "--dicom-series UID:" +
                                      series_list(*names, uids));
    return names->GetFileNames(uids.front());
}

std::vector<std::string> files_of(const std::string& path, ItkFormat format,
                                  const LoadOptions& options) {
    if (!std::filesystem::is_directory(path)) {
        if (format == ItkFormat::Dicom) check_dicom_complete(path);
        return {path};
    }
    if (format == ItkFormat::Dicom) return dicom_series_files(path, options.dicom_series);
    if (format == ItkFormat::Tiff) return tiff_folder_files(path);
    throw VolumeError(path, "is a folder; only DICOM series and TIFF stacks are read from folders");
}

// Dims and channels from the first file's header, before any voxel is read, so a volume over the
// memory limit or with more than three dimensions is refused without allocating it.
void check_header(itk::ImageIOBase& io, std::size_t file_count, const std::string& path,
                  const LoadOptions& options) {
    io.SetFileName(path);
    io.ReadImageInformation();
    const unsigned rank = io.GetNumberOfDimensions();
    for (unsigned axis = 3; axis < rank; ++axis)
        if (io.GetDimensions(axis) > 1)
            throw VolumeError(path, std::to_string(rank) + "-D data with " +
                                        std::to_string(io.GetDimensions(axis)) +
                                        " entries along axis " + std::to_string(axis) +
                                        "; volpaint classifies one 3-D volume");
    const int channels = static_cast<int>(io.GetNumberOfComponents());
    if (channels != 1 && channels != 3)
        throw VolumeError(path, std::to_string(channels) +
                                    " components per voxel; volpaint reads 1 (scalar) or 3 (RGB)");
    auto extent = [&](unsigned axis) -> std::int64_t {
        return axis < rank ? static_cast<std::int64_t>(io.GetDimensions(axis)) : 1;
    };
    const Dims dims{extent(0), extent(1), extent(2) * static_cast<std::int64_t>(file_count)};
    checked_kept_bytes(dims, channels, data_type_of(io.GetComponentType(), channels),
                       memory_limit_of(options), path);
    checked_stored_bytes(dims, channels, component_bytes(io.GetComponentType()),
                         memory_limit_of(options), path);
}

ItkVolume::Pointer read_image(const std::vector<std::string>& files, itk::ImageIOBase* io) {
    if (files.size() == 1) {
        auto reader = itk::ImageFileReader<ItkVolume>::New();
        reader->SetImageIO(io);
        reader->SetFileName(files.front());
        reader->Update();
        return reader->GetOutput();
    }
    auto reader = itk::ImageSeriesReader<ItkVolume>::New();
    reader->SetImageIO(io);
    reader->SetFileNames(files);
    reader->Update();
    return reader->GetOutput();
}

// ITK's LPS voxel-to-world (direction x spacing, origin) as NIfTI's RAS: x and y rows negated.
Affine ras_affine_of(const ItkVolume& image) {
    const auto& direction = image.GetDirection();
    const auto& spacing = image.GetSpacing();
    const auto& origin = image.GetOrigin();
    Affine m{};
    for (int row = 0; row < 3; ++row) {
        const double flip = row < 2 ? -1.0 : 1.0;
        for (int col = 0; col < 3; ++col) m[row][col] = flip * direction[row][col] * spacing[col];
        m[row][3] = flip * origin[row];
    }
    return m;
}

// TIFF has no world position: the voxels stay as stored, on an unrotated grid of the spacing the
// user gave (else the file's resolution tags, else 1 mm).
Affine tiff_affine(const ItkVolume& image, const std::optional<Spacing>& given) {
    const auto& s = image.GetSpacing();
    const Spacing v = given ? *given : Spacing{float(s[0]), float(s[1]), float(s[2])};
    return {{{v.x, 0, 0, 0}, {0, v.y, 0, 0}, {0, 0, v.z, 0}}};
}

// A zero volume of the image's grid, stored as `kept`, placed by `affine`.
Volume volume_of(const ItkVolume& geometry, DataType kept, const Affine& affine, DataType type) {
    const auto size = geometry.GetLargestPossibleRegion().GetSize();
    const Dims dims{static_cast<std::int64_t>(size[0]), static_cast<std::int64_t>(size[1]),
                    static_cast<std::int64_t>(size[2])};
    const int channels = static_cast<int>(geometry.GetNumberOfComponentsPerPixel());
    Volume volume(dims, channels, spacing_of(affine), kept);
    volume.orientation = orientation_from_affine(affine);
    volume.source.datatype = type;
    return volume;
}

// A series read by ImageSeriesReader as float32, narrowed to the stored type (its values are
// exact in it), so the volume holds what a single file of the same voxels holds.
Volume copy_of_buffer(const ItkVolume& image, const Affine& affine, DataType type) {
    const float* voxels = image.GetBufferPointer();
    Volume volume = volume_of(image, DataType::Float32, affine, type);
    std::copy(voxels, voxels + image.GetPixelContainer()->Size(), volume.floats().begin());
    return narrowed_to(std::move(volume), kept_type(type));
}

// The whole image's voxels as `io` stores them, into the volume's own buffer: as stored where the
// volume keeps that type, else widened to float32 there (doubles through a buffer of their own).
void read_values(itk::ImageIOBase& io, DataType stored, Volume& volume) {
    itk::ImageIORegion region(io.GetNumberOfDimensions());
    for (unsigned axis = 0; axis < io.GetNumberOfDimensions(); ++axis) {
        region.SetIndex(axis, 0);
        region.SetSize(axis, io.GetDimensions(axis));
    }
    io.SetIORegion(region);
    if (volume.stored_type() != DataType::Float32 || stored == DataType::Float32) {
        io.Read(volume.stored().data());
        return;
    }
    const std::span<float> values = volume.floats();
    if (stored != DataType::Float64) {
        io.Read(values.data());
        widen_in_place(stored, values);
        return;
    }
    std::vector<std::uint8_t> doubles(values.size() * sizeof(double));
    io.Read(doubles.data());
    decode_voxels(doubles, DataType::Float64, false, 0, 0, values);
}

// One file read by its ImageIO straight into the volume's buffer: the volume is held once, where
// ImageFileReader held its own float buffer (and, for other stored types, one of those) that
// a copy then took. The geometry is the reader's output information, as Update() sets it.
std::optional<Volume> read_file_in_place(const std::string& file, itk::ImageIOBase& io,
                                         DataType type, const std::optional<Spacing>& spacing,
                                         bool tiff) {
    // 64-bit integers go through ImageFileReader and copy_of_buffer.
    const std::optional<DataType> stored = stored_type_of(io.GetComponentType());
    if (!stored) return std::nullopt;
    auto reader = itk::ImageFileReader<ItkVolume>::New();
    reader->SetImageIO(&io);
    reader->SetFileName(file);
    reader->UpdateOutputInformation();
    const ItkVolume& geometry = *reader->GetOutput();
    const Affine affine = tiff ? tiff_affine(geometry, spacing) : ras_affine_of(geometry);
    Volume volume = volume_of(geometry, kept_type(type), affine, type);
    if (volume.value_count() != static_cast<std::size_t>(io.GetImageSizeInComponents()))
        return std::nullopt;
    read_values(io, *stored, volume);
    return volume;
}

Volume read_volume(const std::string& path, ItkFormat format, const LoadOptions& options) {
    const std::vector<std::string> files = files_of(path, format, options);
    const bool dicom = format == ItkFormat::Dicom;
    DicomFacts facts;
    if (dicom) check_dicom_supported(facts = dicom_facts(files.front()), files.front());
    itk::ImageIOBase::Pointer io = image_io_for(format);
    // Before ITK parses it: Teem opens what "data file:" names while it reads the header.
    if (format == ItkFormat::Nrrd)
        check_nrrd_data_files(files.front(), options.allow_outside_data_files);
    check_header(*io, files.size(), files.front(), options);
    const int channels = static_cast<int>(io->GetNumberOfComponents());
    const DataType type = data_type_of(io->GetComponentType(), channels);
    if (dicom) check_dicom_pixel_bytes(static_cast<itk::GDCMImageIO&>(*io), files, facts);
    if (format == ItkFormat::MetaImage)
        check_metaimage_data(static_cast<itk::MetaImageIO&>(*io), files.front(), options);
    if (format == ItkFormat::Tiff) check_tiff_pages_agree(files);
    if (format == ItkFormat::Nrrd) check_nrrd_bytes(*io, files.front());
    const bool tiff = format == ItkFormat::Tiff;
    std::optional<Volume> read;
    if (files.size() == 1)
        read = read_file_in_place(files.front(), *io, type, options.spacing, tiff);
    if (!read) {
        const ItkVolume::Pointer image = read_image(files, io);
        if (files.size() > 1) check_even_slices(*image, path);
        const Affine affine = tiff ? tiff_affine(*image, options.spacing) : ras_affine_of(*image);
        read = copy_of_buffer(*image, affine, type);
    }
    Volume volume = std::move(*read);
    if (tiff) volume.orientation = Orientation{};  // no qform, no sform: spacing alone
    volume.source.path = path;
    if (facts.window)
        std::tie(volume.source.window_center, volume.source.window_width) = *facts.window;
    apply_nonfinite_policy(volume, options.nonfinite == NonFinitePolicy::Reject, path);
    return volume;
}

// ITK's descriptions start "ITK ERROR: Class(0x55...): ": the address says nothing to a user.
std::string without_itk_prefix(std::string description) {
    if (description.starts_with("ITK ERROR: ")) {
        const auto end = description.find("): ");
        if (end != std::string::npos) description.erase(0, end + 3);
    }
    while (!description.empty() && std::isspace(static_cast<unsigned char>(description.back())))
        description.pop_back();
    return description;
}

ItkHeader header_of(const std::string& path, ItkFormat format, const LoadOptions& options) {
    itk::ImageIOBase::Pointer io = image_io_for(format);
    if (format == ItkFormat::Nrrd) check_nrrd_data_files(path, options.allow_outside_data_files);
    check_header(*io, 1, path, LoadOptions{.max_bytes = std::numeric_limits<std::uint64_t>::max()});
    auto reader = itk::ImageFileReader<ItkVolume>::New();
    reader->SetImageIO(io);
    reader->SetFileName(path);
    reader->UpdateOutputInformation();
    const ItkVolume& geometry = *reader->GetOutput();
    const auto size = geometry.GetLargestPossibleRegion().GetSize();
    ItkHeader h;
    h.dims = {static_cast<std::int64_t>(size[0]), static_cast<std::int64_t>(size[1]),
              static_cast<std::int64_t>(size[2])};
    h.channels = static_cast<int>(io->GetNumberOfComponents());
    if (h.channels == 3 && io->GetComponentType() == itk::IOComponentEnum::UCHAR)
        h.type = DataType::RGB24;
    else
        h.type = stored_type_of(io->GetComponentType());
    h.big_endian = io->GetByteOrder() == itk::IOByteOrderEnum::BigEndian;
    h.affine = ras_affine_of(geometry);
    if (format == ItkFormat::MetaImage) {
        const MetaImage& meta = *static_cast<itk::MetaImageIO&>(*io).GetMetaImagePointer();
        h.binary = meta.BinaryData();
        h.compressed = meta.CompressedData();
        h.header_size = meta.HeaderSize();
        // MetaImageIO keeps the file's byte order here; its ImageIO's is the order it delivers.
        h.big_endian = meta.BinaryDataByteOrderMSB();
    }
    return h;
}

Volume read_or_explain(const std::string& path, ItkFormat format, const LoadOptions& options) {
    try {
        return read_volume(path, format, options);
    } catch (const itk::ExceptionObject& e) {
        const std::string why = without_itk_prefix(e.GetDescription());
        if (format == ItkFormat::Dicom)
            throw VolumeError(path, "unsupported DICOM: GDCM cannot read it (" + why + ")");
        throw VolumeError(path, "unreadable: " + why);
    } catch (const std::filesystem::filesystem_error& e) {
        throw VolumeError(path, e.code().message());
    }
}

}  // namespace

ItkHeader read_itk_header(const std::string& path, ItkFormat format, const LoadOptions& options) {
    try {
        return header_of(path, format, options);
    } catch (const itk::ExceptionObject& e) {
        throw VolumeError(path, "unreadable: " + without_itk_prefix(e.GetDescription()));
    } catch (const std::filesystem::filesystem_error& e) {
        throw VolumeError(path, e.code().message());
    }
}

// DICOM is read in a child process (child_read.h): GDCM ends the process on some files.
Volume load_with_itk(const std::string& path, ItkFormat format, const LoadOptions& options) {
    if (format != ItkFormat::Dicom) return read_or_explain(path, format, options);
    return read_in_child(
        path, [&] { return read_or_explain(path, format, options); },
        "unsupported DICOM: GDCM stopped the reading process on it");
}

}  // namespace volpaint

#else  // built without ITK (clang: Debian's ITK headers accept GCC only)

#include "common/base/volume_error.h"

namespace volpaint {

Volume load_with_itk(const std::string& path, ItkFormat, const LoadOptions&) {
    throw VolumeError(path, "this build of volpaint has no ITK image I/O (build it with GCC)");
}

ItkHeader read_itk_header(const std::string& path, ItkFormat, const LoadOptions&) {
    throw VolumeError(path, "this build of volpaint has no ITK image I/O (build it with GCC)");
}

}  // namespace volpaint

#endif
