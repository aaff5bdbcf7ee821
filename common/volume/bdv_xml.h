#pragma once
// BigDataViewer's XML (SpimData): which HDF5 file holds the voxels, the first view setup's size
// and voxel size. volpaint reads one setup and one time point (the first ones the file lists).
#include <string>

#include "common/volume/volume.h"

namespace volpaint {

struct BdvXml {
    std::string hdf5_path;  // as the XML names it, made absolute against the XML's folder
    int setup = 0, timepoint = 0;
    Dims size;  // the setup's size, as the XML says it (0 when it says none)
    Spacing voxel_size;
    std::string unit = "mm";
};

// Throws VolumeError naming the file when it is not a BigDataViewer HDF5 XML.
BdvXml read_bdv_xml(const std::string& xml_path);
// The XML of one setup and one time point; `hdf5_name` relative to the XML's folder.
std::string bdv_xml_text(const std::string& hdf5_name, const Dims& size, const Spacing& voxel_size,
                         const std::string& unit);

}  // namespace volpaint
