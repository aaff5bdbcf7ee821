#include "common/volume/nifti_header.h"

#include <cmath>
#include <cstring>
#include <optional>
#include <string>
#include <string_view>

#include "common/base/byte_order.h"
#include "common/base/volume_error.h"

namespace volpaint {

namespace {

using namespace std::string_view_literals;

// Byte offsets of the NIfTI-1 fields volpaint uses.
enum Offset : std::size_t {
    kSizeofHdr = 0,
    kDim = 40,
    kIntentCode = 68,
    kDatatype = 70,
    kBitpix = 72,
    kPixdim = 76,
    kVoxOffset = 108,
    kSclSlope = 112,
    kSclInter = 116,
    kXyztUnits = 123,
    kDescrip = 148,
    kQformCode = 252,
    kSformCode = 254,
    kQuaternB = 256,
    kSrowX = 280,
    kIntentName = 328,
    kMagic = 344,
};

struct CodeInfo {
    std::int16_t code;
    DataType type;
};
constexpr CodeInfo kCodes[] = {
    {2, DataType::UInt8},    {4, DataType::Int16},    {8, DataType::Int32},
    {16, DataType::Float32}, {64, DataType::Float64}, {128, DataType::RGB24},
    {256, DataType::Int8},   {512, DataType::UInt16}, {768, DataType::UInt32},
};

std::string unsupported_code_name(std::int16_t code) {
    switch (code) {
        case 1:
            return "binary (1 bit)";
        case 32:
            return "complex64";
        case 1024:
            return "int64";
        case 1280:
            return "uint64";
        case 1536:
            return "float128";
        case 1792:
            return "complex128";
        case 2048:
            return "complex256";
        case 2304:
            return "RGBA32";
        default:
            return "unknown";
    }
}

void check_dims(const NiftiHeader& h, const std::string& name) {
    const int rank = h.dim[0];
    if (rank < 1 || rank > 7)
        throw VolumeError(name, "invalid dim[0] = " + std::to_string(rank) + " (must be 1..7)");
    if (rank < 3)
        throw VolumeError(name,
                          "data is " + std::to_string(rank) + "-D; volpaint needs a 3-D volume");
    for (int i = 1; i <= rank; ++i)
        if (h.dim[i] < 1)
            throw VolumeError(name, "dim[" + std::to_string(i) + "] = " + std::to_string(h.dim[i]) +
                                        " is not a positive size");
    for (int i = 4; i <= rank; ++i)
        if (h.dim[i] > 1)
            throw VolumeError(name, std::to_string(rank) + "-D data with dim[" + std::to_string(i) +
                                        "] = " + std::to_string(h.dim[i]) +
                                        " volumes; volpaint classifies one 3-D volume: extract one "
                                        "first (e.g. fslroi)");
}

// What both versions must satisfy before a voxel is read.
void validate(const NiftiHeader& h, const std::string& name) {
    check_dims(h, name);
    const DataType type = data_type_from_nifti(h.datatype, name);
    if (h.bitpix != static_cast<std::int16_t>(8 * bytes_per_voxel(type)))
        throw VolumeError(name, "bitpix " + std::to_string(h.bitpix) + " disagrees with datatype " +
                                    to_string(type));
    if (!std::isfinite(h.vox_offset) || h.vox_offset < 0 || h.vox_offset > 1e12)
        throw VolumeError(name, "invalid vox_offset " + std::to_string(h.vox_offset));
    const std::size_t first_voxel =
        h.version == 2 ? kNifti2SingleFileOffset : kNiftiSingleFileOffset;
    if (h.single_file && h.vox_offset < first_voxel)
        throw VolumeError(name, "vox_offset " + std::to_string(h.vox_offset) +
                                    " lies inside the header (a .nii file needs at least " +
                                    std::to_string(first_voxel) + ")");
    if (!std::isfinite(h.scl_slope) || !std::isfinite(h.scl_inter))
        throw VolumeError(name, "non-finite scl_slope/scl_inter");
}

// Byte offsets of the NIfTI-2 fields volpaint uses.
enum Offset2 : std::size_t {
    k2Magic = 4,
    k2Datatype = 12,
    k2Bitpix = 14,
    k2Dim = 16,
    k2Pixdim = 104,
    k2VoxOffset = 168,
    k2SclSlope = 176,
    k2SclInter = 184,
    k2Descrip = 240,
    k2QformCode = 344,
    k2SformCode = 348,
    k2QuaternB = 352,
    k2SrowX = 400,
    k2XyztUnits = 500,
};

float narrow(double v) {
    return static_cast<float>(v);
}

void read_nifti2_orientation(const std::uint8_t* p, bool s, NiftiHeader& h) {
    Orientation& o = h.orientation;
    o.xyzt_units = static_cast<std::int8_t>(load_value<std::int32_t>(p + k2XyztUnits, s));
    o.qform_code = static_cast<std::int16_t>(load_value<std::int32_t>(p + k2QformCode, s));
    o.sform_code = static_cast<std::int16_t>(load_value<std::int32_t>(p + k2SformCode, s));
    double q[6];
    for (int i = 0; i < 6; ++i) q[i] = load_value<double>(p + k2QuaternB + 8 * i, s);
    o.quatern_b = narrow(q[0]), o.quatern_c = narrow(q[1]), o.quatern_d = narrow(q[2]);
    o.qoffset_x = narrow(q[3]), o.qoffset_y = narrow(q[4]), o.qoffset_z = narrow(q[5]);
    o.qfac = h.pixdim[0] < 0 ? -1.0f : 1.0f;
    for (int r = 0; r < 3; ++r)
        for (int c = 0; c < 4; ++c)
            o.srow[r][c] = narrow(load_value<double>(p + k2SrowX + 32 * r + 8 * c, s));
}

// A header's text field: up to `width` bytes, ended early by a NUL.
std::string text_field(const std::uint8_t* at, std::size_t width) {
    const char* text = reinterpret_cast<const char*>(at);
    return std::string(text, strnlen(text, width));
}

// The magic's word on the layout: true for one file (n+1, n+2), false for a .hdr/.img pair
// (ni1, ni2), nothing when it is neither.
std::optional<bool> single_file_by_magic(const std::uint8_t* magic, std::string_view single,
                                         std::string_view pair) {
    if (std::memcmp(magic, single.data(), single.size()) == 0) return true;
    if (std::memcmp(magic, pair.data(), pair.size()) == 0) return false;
    return std::nullopt;
}

// NIfTI-2: the same fields as NIfTI-1 in 64-bit integers and doubles, held here in NIfTI-1's
// types (doubles narrowed to float, as the voxels become float32 anyway).
NiftiHeader parse_nifti2_header(std::span<const std::uint8_t> bytes, const std::string& name,
                                bool swapped) {
    if (bytes.size() < kNifti2HeaderBytes)
        throw VolumeError(
            name, "truncated NIfTI-2 header: " + std::to_string(bytes.size()) + " bytes, need 540");
    const std::uint8_t* p = bytes.data();
    NiftiHeader h;
    h.version = 2;
    h.swapped = swapped;
    const auto single = single_file_by_magic(p + k2Magic, "n+2\0\r\n\032\n"sv, "ni2\0\r\n\032\n"sv);
    if (!single)
        throw VolumeError(name,
                          "bad NIfTI-2 magic (not \"n+2\" or \"ni2\" with its \\r\\n\\032\\n "
                          "tail)");
    h.single_file = *single;
    const bool s = swapped;
    h.datatype = load_value<std::int16_t>(p + k2Datatype, s);
    h.bitpix = load_value<std::int16_t>(p + k2Bitpix, s);
    for (int i = 0; i < 8; ++i) h.dim[i] = load_value<std::int64_t>(p + k2Dim + 8 * i, s);
    for (int i = 0; i < 8; ++i) h.pixdim[i] = narrow(load_value<double>(p + k2Pixdim + 8 * i, s));
    h.vox_offset = static_cast<double>(load_value<std::int64_t>(p + k2VoxOffset, s));
    const double slope = load_value<double>(p + k2SclSlope, s);
    const double inter = load_value<double>(p + k2SclInter, s);
    // Outside float's range a slope is garbage, not a scale; refuse rather than read Inf.
    if (!(std::abs(slope) < 3e38) || !(std::abs(inter) < 3e38))
        throw VolumeError(name, "scl_slope/scl_inter out of range or not finite");
    h.scl_slope = narrow(slope), h.scl_inter = narrow(inter);
    read_nifti2_orientation(p, s, h);
    h.descrip = text_field(p + k2Descrip, 80);
    validate(h, name);
    return h;
}

}  // namespace

std::int16_t nifti_code(DataType type) {
    for (const auto& c : kCodes)
        if (c.type == type) return c.code;
    return 0;
}

DataType data_type_from_nifti(std::int16_t code, const std::string& name) {
    for (const auto& c : kCodes)
        if (c.code == code) return c.type;
    throw VolumeError(name, "unsupported NIfTI datatype " + std::to_string(code) + " (" +
                                unsupported_code_name(code) +
                                "); supported: uint8, int8, int16, uint16, int32, uint32, float32, "
                                "float64, RGB24");
}

Spacing nifti_spacing(const NiftiHeader& h) {
    auto fix = [](float v) { return std::isfinite(v) && v > 0 ? v : 1.0f; };
    return {fix(h.pixdim[1]), fix(h.pixdim[2]), fix(h.pixdim[3])};
}

bool is_analyze_header(std::span<const std::uint8_t> bytes) {
    if (bytes.size() < kNiftiHeaderBytes) return false;
    const auto sizeof_hdr = load_value<std::int32_t>(bytes.data() + kSizeofHdr, false);
    if (sizeof_hdr != 348 && byteswap_value(sizeof_hdr) != 348) return false;
    const char* magic = reinterpret_cast<const char*>(bytes.data() + kMagic);
    return std::memcmp(magic, "n+1\0", 4) != 0 && std::memcmp(magic, "ni1\0", 4) != 0;
}

NiftiHeader parse_nifti_header(std::span<const std::uint8_t> bytes, const std::string& name) {
    if (bytes.size() < kNiftiHeaderBytes)
        throw VolumeError(
            name, "truncated NIfTI header: " + std::to_string(bytes.size()) + " bytes, need 348");
    const std::uint8_t* p = bytes.data();
    NiftiHeader h;
    const auto sizeof_hdr = load_value<std::int32_t>(p + kSizeofHdr, false);
    if (sizeof_hdr == 348) {
        h.swapped = false;
    } else if (byteswap_value(sizeof_hdr) == 348) {
        h.swapped = true;
    } else if (sizeof_hdr == 540 || byteswap_value(sizeof_hdr) == 540) {
        return parse_nifti2_header(bytes, name, sizeof_hdr != 540);
    } else {
        throw VolumeError(name, "not a NIfTI-1 file (sizeof_hdr " + std::to_string(sizeof_hdr) +
                                    ", expected 348)");
    }
    const auto single = single_file_by_magic(p + kMagic, "n+1\0"sv, "ni1\0"sv);
    if (!single)
        throw VolumeError(name,
                          "bad NIfTI magic (not \"n+1\" or \"ni1\"); an ANALYZE 7.5 header "
                          "(load_volume reads those through ITK)");
    h.single_file = *single;
    const bool s = h.swapped;
    for (int i = 0; i < 8; ++i) h.dim[i] = load_value<std::int16_t>(p + kDim + 2 * i, s);
    h.datatype = load_value<std::int16_t>(p + kDatatype, s);
    h.bitpix = load_value<std::int16_t>(p + kBitpix, s);
    for (int i = 0; i < 8; ++i) h.pixdim[i] = load_value<float>(p + kPixdim + 4 * i, s);
    h.vox_offset = load_value<float>(p + kVoxOffset, s);
    h.scl_slope = load_value<float>(p + kSclSlope, s);
    h.scl_inter = load_value<float>(p + kSclInter, s);
    Orientation& o = h.orientation;
    o.xyzt_units = static_cast<std::int8_t>(p[kXyztUnits]);
    o.qform_code = load_value<std::int16_t>(p + kQformCode, s);
    o.sform_code = load_value<std::int16_t>(p + kSformCode, s);
    float q[6];
    for (int i = 0; i < 6; ++i) q[i] = load_value<float>(p + kQuaternB + 4 * i, s);
    o.quatern_b = q[0], o.quatern_c = q[1], o.quatern_d = q[2];
    o.qoffset_x = q[3], o.qoffset_y = q[4], o.qoffset_z = q[5];
    o.qfac = h.pixdim[0] < 0 ? -1.0f : 1.0f;
    for (int r = 0; r < 3; ++r)
        for (int c = 0; c < 4; ++c)
            o.srow[r][c] = load_value<float>(p + kSrowX + 16 * r + 4 * c, s);
    h.intent_code = load_value<std::int16_t>(p + kIntentCode, s);
    h.intent_name = text_field(p + kIntentName, 16);
    h.descrip = text_field(p + kDescrip, 80);

    validate(h, name);
    return h;
}

std::vector<std::uint8_t> encode_nifti_header(const NiftiHeader& h, bool big_endian) {
    const bool s = big_endian != host_is_big_endian();
    std::vector<std::uint8_t> b(kNiftiHeaderBytes, 0);
    std::uint8_t* p = b.data();
    store_value<std::int32_t>(p + kSizeofHdr, 348, s);
    p[38] = 'r';  // "regular", expected by old ANALYZE readers
    for (int i = 0; i < 8; ++i)
        store_value<std::int16_t>(p + kDim + 2 * i, static_cast<std::int16_t>(h.dim[i]), s);
    store_value<std::int16_t>(p + kIntentCode, h.intent_code, s);
    std::memcpy(p + kIntentName, h.intent_name.data(),
                std::min<std::size_t>(h.intent_name.size(), 15));
    store_value<std::int16_t>(p + kDatatype, h.datatype, s);
    store_value<std::int16_t>(p + kBitpix, h.bitpix, s);
    for (int i = 0; i < 8; ++i) store_value<float>(p + kPixdim + 4 * i, h.pixdim[i], s);
    store_value<float>(p + kVoxOffset, static_cast<float>(h.vox_offset), s);
    store_value<float>(p + kSclSlope, h.scl_slope, s);
    store_value<float>(p + kSclInter, h.scl_inter, s);
    const Orientation& o = h.orientation;
    p[kXyztUnits] = static_cast<std::uint8_t>(o.xyzt_units);
    std::memcpy(p + kDescrip, h.descrip.data(), std::min<std::size_t>(h.descrip.size(), 79));
    store_value<std::int16_t>(p + kQformCode, o.qform_code, s);
    store_value<std::int16_t>(p + kSformCode, o.sform_code, s);
    const float q[6] = {o.quatern_b, o.quatern_c, o.quatern_d,
                        o.qoffset_x, o.qoffset_y, o.qoffset_z};
    for (int i = 0; i < 6; ++i) store_value<float>(p + kQuaternB + 4 * i, q[i], s);
    for (int r = 0; r < 3; ++r)
        for (int c = 0; c < 4; ++c)
            store_value<float>(p + kSrowX + 16 * r + 4 * c, o.srow[r][c], s);
    std::memcpy(p + kMagic, h.single_file ? "n+1\0" : "ni1\0", 4);
    return b;
}

}  // namespace volpaint
