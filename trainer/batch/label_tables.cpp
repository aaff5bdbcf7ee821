#include "trainer/batch/label_tables.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "common/base/file_bytes.h"
#include "trainer/batch/output_names.h"

namespace volpaint {

namespace {
int byte_of(float c) {
    return static_cast<int>(std::lround(255.0f * std::clamp(c, 0.0f, 1.0f)));
}

// ITK-SNAP quotes the label; a quote inside it would end the field.
std::string quoted(std::string name) {
    std::replace(name.begin(), name.end(), '"', '\'');
    return '"' + name + '"';
}

// Slicer's table is split on spaces: a name keeps its words joined.
std::string one_word(std::string name) {
    std::replace_if(
        name.begin(), name.end(), [](char c) { return c == ' ' || c == '\t'; }, '_');
    return name.empty() ? std::string("unnamed") : name;
}

std::string line(const char* format, auto... values) {
    char text[256];
    std::snprintf(text, sizeof text, format, values...);
    return text;
}

}  // namespace

std::string itksnap_label_description(const std::vector<LabelEntry>& labels) {
    std::string out =
        "################################################\n"
        "# ITK-SnAP Label Description File, written by volpaint\n"
        "# " +
        std::string(kLabelOrderRule) +
        "\n"
        "# IDX   -R-  -G-  -B-  -A--  VIS MSH  LABEL\n"
        "################################################\n"
        "    0     0    0    0        0  0  0    \"Clear Label\"\n";
    for (const LabelEntry& l : labels)
        out += line("%5d %5d %4d %4d        1  1  1    %s\n", l.value, byte_of(l.colour[0]),
                    byte_of(l.colour[1]), byte_of(l.colour[2]), quoted(l.name).c_str());
    return out;
}

std::string slicer_colour_table(const std::vector<LabelEntry>& labels) {
    std::string out = "# Color table file, written by volpaint\n";
    out += "# " + std::string(kLabelOrderRule) + "\n";
    out += line("# %zu values\n", labels.size() + 1);
    out += "0 background 0 0 0 0\n";
    for (const LabelEntry& l : labels)
        out += line("%d %s %d %d %d 255\n", l.value, one_word(l.name).c_str(), byte_of(l.colour[0]),
                    byte_of(l.colour[1]), byte_of(l.colour[2]));
    return out;
}

std::array<std::string, 2> label_table_paths(const std::string& labels_path) {
    const std::string stem = split_extension(labels_path).first;
    return {stem + "_itksnap.txt", stem + "_slicer.ctbl"};
}

std::array<std::string, 2> write_label_tables(const std::string& labels_path,
                                              const std::vector<LabelEntry>& labels) {
    const std::array<std::string, 2> paths = label_table_paths(labels_path);
    const std::string texts[2] = {itksnap_label_description(labels), slicer_colour_table(labels)};
    for (int i = 0; i < 2; ++i)
        write_file_atomically(
            paths[i], {reinterpret_cast<const std::uint8_t*>(texts[i].data()), texts[i].size()},
            false);
    return paths;
}

}  // namespace volpaint
