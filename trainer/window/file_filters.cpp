// The filters the File menu's choosers offer (trainer/window/file_dialog.h), apart from GTK.
#include "trainer/window/file_dialog.h"

namespace volpaint {

std::vector<FileFilter> volume_filters() {
    return {{"volumes (NIfTI, Analyze, NRRD, MetaImage, TIFF, DICOM, raw)",
             {"*.nii", "*.nii.gz", "*.hdr", "*.img", "*.nrrd", "*.nhdr", "*.mha", "*.mhd", "*.tif",
              "*.tiff", "*.dcm", "*.raw"}},
            {"NIfTI (.nii, .nii.gz)", {"*.nii", "*.nii.gz"}},
            {"DICOM (.dcm)", {"*.dcm"}},
            {"all files", {"*"}}};
}

std::vector<FileFilter> session_filters() {
    return {{"volpaint sessions (.vps)", {"*.vps"}}, {"all files", {"*"}}};
}

std::vector<FileFilter> weights_filters() {
    return {{"volpaint weights (.json)", {"*.json"}}, {"all files", {"*"}}};
}

}  // namespace volpaint
