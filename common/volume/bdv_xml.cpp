#include "common/volume/bdv_xml.h"

#include <filesystem>
#include <fstream>
#include <optional>
#include <sstream>

#include "common/base/volume_error.h"

namespace volpaint {

namespace {

constexpr std::size_t kMaxXmlBytes = 16u << 20;  // SpimData of thousands of views stays far below

std::string read_text(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    if (!in) throw VolumeError(path, "cannot open");
    std::string text;
    text.resize(kMaxXmlBytes + 1);
    in.read(text.data(), static_cast<std::streamsize>(text.size()));
    text.resize(static_cast<std::size_t>(in.gcount()));
    if (text.size() > kMaxXmlBytes) throw VolumeError(path, "XML larger than 16 MiB");
    return text;
}

// The text of the first element named `tag` inside [from, to) of `text`, and where it ends; the
// opening tag may carry attributes. BigDataViewer's XML is machine-written and flat enough that
// this is all the reading it needs.
struct Element {
    std::string attributes, body;
    std::size_t begin = 0, end = 0;
};
std::optional<Element> find_element(const std::string& text, const std::string& tag,
                                    std::size_t from = 0, std::size_t to = std::string::npos) {
    const std::string open = "<" + tag;
    for (std::size_t at = text.find(open, from); at != std::string::npos && at < to;
         at = text.find(open, at + 1)) {
        const std::size_t after = at + open.size();
        if (after >= text.size() ||
            (text[after] != '>' && text[after] != ' ' && text[after] != '/' &&
             text[after] != '\t' && text[after] != '\n' && text[after] != '\r'))
            continue;  // a longer tag name
        const std::size_t close_open = text.find('>', after);
        if (close_open == std::string::npos) return std::nullopt;
        Element e;
        e.begin = at;
        e.attributes = text.substr(after, close_open - after);
        if (!e.attributes.empty() && e.attributes.back() == '/') {  // <tag/>
            e.end = close_open + 1;
            return e;
        }
        const std::string close = "</" + tag + ">";
        const std::size_t end = text.find(close, close_open + 1);
        if (end == std::string::npos || end > to) return std::nullopt;
        e.body = text.substr(close_open + 1, end - close_open - 1);
        e.end = end + close.size();
        return e;
    }
    return std::nullopt;
}

std::string trimmed(const std::string& s) {
    const auto first = s.find_first_not_of(" \t\r\n");
    if (first == std::string::npos) return "";
    return s.substr(first, s.find_last_not_of(" \t\r\n") - first + 1);
}

std::string unescaped(std::string s) {
    const std::pair<const char*, const char*> entities[] = {
        {"&lt;", "<"}, {"&gt;", ">"}, {"&quot;", "\""}, {"&apos;", "'"}, {"&amp;", "&"}};
    for (const auto& [from, to] : entities)
        for (auto at = s.find(from); at != std::string::npos; at = s.find(from, at + 1))
            s.replace(at, std::string(from).size(), to);
    return s;
}

std::string escaped(const std::string& s) {
    std::string out;
    for (const char c : s) {
        if (c == '&')
            out += "&amp;";
        else if (c == '<')
            out += "&lt;";
        else if (c == '>')
            out += "&gt;";
        else
            out += c;
    }
    return out;
}

template <typename T>
void read_three(const std::string& path, const std::string& what, const std::string& text, T& x,
                T& y, T& z) {
    std::istringstream in(text);
    if (!(in >> x >> y >> z)) throw VolumeError(path, what + " is not three numbers: " + text);
}

int to_int(const std::string& path, const std::string& what, const std::string& text) {
    int value = 0;
    std::istringstream in(trimmed(text));
    if (!(in >> value)) throw VolumeError(path, what + " is not a number: " + text);
    return value;
}

void read_setup(const std::string& path, const std::string& text, BdvXml& xml) {
    const auto setups = find_element(text, "ViewSetups");
    const auto setup = setups ? find_element(setups->body, "ViewSetup") : std::nullopt;
    if (!setup) return;  // BigDataViewer itself then takes the sizes from the HDF5 file
    if (const auto id = find_element(setup->body, "id"))
        xml.setup = to_int(path, "<ViewSetup><id>", id->body);
    // The setup's own <size>, not the one inside <voxelSize>.
    const auto voxel = find_element(setup->body, "voxelSize");
    auto size = find_element(setup->body, "size", 0, voxel ? voxel->begin : std::string::npos);
    if (!size && voxel) size = find_element(setup->body, "size", voxel->end);
    if (size) read_three(path, "<size>", size->body, xml.size.x, xml.size.y, xml.size.z);
    if (voxel) {
        if (const auto unit = find_element(voxel->body, "unit"))
            xml.unit = unescaped(trimmed(unit->body));
        if (const auto size = find_element(voxel->body, "size"))
            read_three(path, "<voxelSize>", size->body, xml.voxel_size.x, xml.voxel_size.y,
                       xml.voxel_size.z);
        if (!(xml.voxel_size.x > 0 && xml.voxel_size.y > 0 && xml.voxel_size.z > 0))
            throw VolumeError(path, "<voxelSize> must be three positive numbers");
    }
}

}  // namespace

BdvXml read_bdv_xml(const std::string& xml_path) {
    const std::string text = read_text(xml_path);
    if (text.find("<SpimData") == std::string::npos)
        throw VolumeError(xml_path, "not a BigDataViewer XML (no <SpimData>)");
    const auto loader = find_element(text, "ImageLoader");
    if (!loader || loader->attributes.find("bdv.hdf5") == std::string::npos)
        throw VolumeError(xml_path,
                          "not a BigDataViewer HDF5 XML (no <ImageLoader "
                          "format=\"bdv.hdf5\">; volpaint reads that loader only)");
    const auto hdf5 = find_element(loader->body, "hdf5");
    if (!hdf5 || trimmed(hdf5->body).empty())
        throw VolumeError(xml_path, "<ImageLoader> names no <hdf5> file");
    BdvXml xml;
    std::filesystem::path file = unescaped(trimmed(hdf5->body));
    if (hdf5->attributes.find("relative") != std::string::npos || file.is_relative())
        file = std::filesystem::path(xml_path).parent_path() / file;
    xml.hdf5_path = file.lexically_normal().string();
    read_setup(xml_path, text, xml);
    if (const auto timepoints = find_element(text, "Timepoints")) {
        if (const auto first = find_element(timepoints->body, "first"))
            xml.timepoint = to_int(xml_path, "<Timepoints><first>", first->body);
        else if (const auto list = find_element(timepoints->body, "integerpattern"))
            xml.timepoint = to_int(xml_path, "<integerpattern>", list->body);
    }
    return xml;
}

std::string bdv_xml_text(const std::string& hdf5_name, const Dims& size, const Spacing& voxel_size,
                         const std::string& unit) {
    std::ostringstream out;
    out.precision(9);
    out << "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
        << "<SpimData version=\"0.2\">\n"
        << "  <BasePath type=\"relative\">.</BasePath>\n"
        << "  <SequenceDescription>\n"
        << "    <ImageLoader format=\"bdv.hdf5\">\n"
        << "      <hdf5 type=\"relative\">" << escaped(hdf5_name) << "</hdf5>\n"
        << "    </ImageLoader>\n"
        << "    <ViewSetups>\n"
        << "      <ViewSetup>\n"
        << "        <id>0</id>\n"
        << "        <name>channel 1</name>\n"
        << "        <size>" << size.x << " " << size.y << " " << size.z << "</size>\n"
        << "        <voxelSize>\n"
        << "          <unit>" << escaped(unit) << "</unit>\n"
        << "          <size>" << voxel_size.x << " " << voxel_size.y << " " << voxel_size.z
        << "</size>\n"
        << "        </voxelSize>\n"
        << "        <attributes>\n"
        << "          <channel>1</channel>\n"
        << "        </attributes>\n"
        << "      </ViewSetup>\n"
        << "      <Attributes name=\"channel\">\n"
        << "        <Channel>\n"
        << "          <id>1</id>\n"
        << "          <name>1</name>\n"
        << "        </Channel>\n"
        << "      </Attributes>\n"
        << "    </ViewSetups>\n"
        << "    <Timepoints type=\"range\">\n"
        << "      <first>0</first>\n"
        << "      <last>0</last>\n"
        << "    </Timepoints>\n"
        << "  </SequenceDescription>\n"
        << "  <ViewRegistrations>\n"
        << "    <ViewRegistration timepoint=\"0\" setup=\"0\">\n"
        << "      <ViewTransform type=\"affine\">\n"
        << "        <affine>" << voxel_size.x << " 0.0 0.0 0.0 0.0 " << voxel_size.y
        << " 0.0 0.0 0.0 0.0 " << voxel_size.z << " 0.0</affine>\n"
        << "      </ViewTransform>\n"
        << "    </ViewRegistration>\n"
        << "  </ViewRegistrations>\n"
        << "</SpimData>\n";
    return out.str();
}

}  // namespace volpaint
