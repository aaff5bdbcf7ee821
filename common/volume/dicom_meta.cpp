#include "common/volume/dicom_meta.h"

#include <cstdio>
#include <string_view>

namespace volpaint {

namespace {

constexpr std::size_t kMarkAt = 128;  // after the preamble
constexpr std::size_t kMetaAt = 132;  // the meta group: explicit VR little endian, always
constexpr std::uint32_t kUndefinedLength = 0xffffffff;
constexpr std::uint32_t kPixelData = 0x7fe00010;

struct Element {
    std::uint32_t tag = 0;  // group << 16 | element
    std::uint64_t value_at = 0;
    std::uint32_t length = 0;
};

std::uint32_t u16(const std::uint8_t* p) {
    return std::uint32_t{p[0]} | std::uint32_t{p[1]} << 8;
}
std::uint32_t u32(const std::uint8_t* p) {
    return u16(p) | u16(p + 2) << 16;
}

bool long_length_vr(const std::uint8_t* vr) {
    for (const char* v :
         {"OB", "OD", "OF", "OL", "OV", "OW", "SQ", "SV", "UC", "UN", "UR", "UT", "UV"})
        if (vr[0] == v[0] && vr[1] == v[1]) return true;
    return false;
}

// The element header at `at`, or nullopt when it does not lie inside `head`.
std::optional<Element> element_at(std::span<const std::uint8_t> head, std::uint64_t at,
                                  bool explicit_vr) {
    if (at + 8 > head.size()) return std::nullopt;
    const std::uint8_t* p = head.data() + at;
    Element e{u16(p) << 16 | u16(p + 2), at + 8, 0};
    if (!explicit_vr) {
        e.length = u32(p + 4);
    } else if (long_length_vr(p + 4)) {
        if (at + 12 > head.size()) return std::nullopt;
        e.value_at = at + 12;
        e.length = u32(p + 8);
    } else {
        e.length = u16(p + 6);
    }
    return e;
}

std::string cut_at(const Element& e, std::uintmax_t file_size) {
    char tag[16];
    std::snprintf(tag, sizeof tag, "(%04X,%04X)", e.tag >> 16, e.tag & 0xffff);
    return std::string("truncated: element ") + tag + " needs " + std::to_string(e.length) +
           " bytes at offset " + std::to_string(e.value_at) + ", the file holds " +
           std::to_string(file_size);
}

// The meta group's elements; what its transfer syntax (0002,0010) says about the data set:
// implicit VR or not, and whether the walk can go on at all.
struct Meta {
    std::uint64_t end = kMetaAt;
    bool implicit_vr = false;
    bool walkable = true;
    bool syntax_named = false;
    std::optional<std::string> truncated;
};

Meta walk_meta(std::span<const std::uint8_t> head, std::uintmax_t file_size) {
    Meta meta;
    std::uint64_t at = kMetaAt;
    while (auto e = element_at(head, at, true)) {
        if (e->tag >> 16 != 0x0002) break;
        if (e->length == kUndefinedLength || e->value_at + e->length > file_size) {
            meta.truncated = cut_at(*e, file_size);
            return meta;
        }
        if (e->tag == 0x00020010 && e->value_at + e->length <= head.size()) {
            std::string_view syntax(reinterpret_cast<const char*>(head.data() + e->value_at),
                                    e->length);
            while (!syntax.empty() && (syntax.back() == '\0' || syntax.back() == ' '))
                syntax.remove_suffix(1);
            meta.syntax_named = !syntax.empty();
            meta.implicit_vr = syntax == "1.2.840.10008.1.2";
            meta.walkable =
                syntax == "1.2.840.10008.1.2" || syntax.starts_with("1.2.840.10008.1.2.4") ||
                syntax.starts_with("1.2.840.10008.1.2.5") || syntax == "1.2.840.10008.1.2.1";
        }
        at = e->value_at + e->length;
    }
    if (at + 8 > head.size() && at < file_size && at + 8 > file_size)
        meta.truncated = "truncated inside its DICOM meta header";
    meta.end = at;
    return meta;
}

// Whether the data set's first element carries a VR: some writers encode it implicit while the
// meta header names an explicit syntax (or names none); GDCM and pydicom look, so does this.
bool data_set_explicit(std::span<const std::uint8_t> head, std::uint64_t at, bool implicit_vr) {
    if (at + 6 > head.size()) return !implicit_vr;
    const std::uint8_t* vr = head.data() + at + 4;
    return vr[0] >= 'A' && vr[0] <= 'Z' && vr[1] >= 'A' && vr[1] <= 'Z';
}

}  // namespace

std::optional<std::string> dicom_truncation(std::span<const std::uint8_t> head,
                                            std::uintmax_t file_size) {
    if (head.size() < kMarkAt + 4 ||
        std::string_view(reinterpret_cast<const char*>(head.data()) + kMarkAt, 4) != "DICM")
        return std::nullopt;
    if (file_size < kMetaAt + 8) return "truncated inside its DICOM meta header";
    const Meta meta = walk_meta(head, file_size);
    if (meta.truncated || !meta.walkable) return meta.truncated;
    std::uint64_t at = meta.end;
    if (at >= file_size) return "ends after its DICOM meta header, before any data set";
    const bool explicit_vr = data_set_explicit(head, at, meta.implicit_vr);
    while (at < file_size) {
        const auto e = element_at(head, at, explicit_vr);
        if (!e) {
            if (at + 8 > file_size)
                return "truncated inside an element header at offset " + std::to_string(at);
            return std::nullopt;  // past what was read: left to GDCM
        }
        if (e->length == kUndefinedLength) return std::nullopt;  // nested items: left to GDCM
        if (e->value_at + e->length > file_size) return cut_at(*e, file_size);
        if (e->tag == kPixelData) return std::nullopt;
        at = e->value_at + e->length;
    }
    return std::nullopt;
}

bool dicom_implicit_under_explicit(std::span<const std::uint8_t> head) {
    if (head.size() < kMetaAt ||
        std::string_view(reinterpret_cast<const char*>(head.data()) + kMarkAt, 4) != "DICM")
        return false;
    const Meta meta = walk_meta(head, head.size());
    if (meta.truncated || !meta.walkable || meta.implicit_vr || !meta.syntax_named) return false;
    return !data_set_explicit(head, meta.end, false);
}

}  // namespace volpaint
