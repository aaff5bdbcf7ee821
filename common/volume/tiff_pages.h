#pragma once
// ITK's TIFF reader takes the first page's size and sample layout for every page, so a stack with
// one odd page (80 x 64 among 64 x 64) loads as a volume of shuffled rows without a word. Every
// page of a multi-page file, and the pages of every file of a TIFF folder, are checked against the
// first here (libtiff, headers only: no pixel is decoded). Reduced-resolution pages (thumbnails),
// which ITK leaves out too, are skipped.
#include <string>
#include <vector>

namespace volpaint {

// A TIFF stack's slices: every .tif/.tiff file of the folder, in name order. Throws VolumeError
// naming the folder when it holds none.
std::vector<std::string> tiff_folder_files(const std::string& folder);

// Throws VolumeError naming the file and the page (counted from 0) that differs, and how.
void check_tiff_pages_agree(const std::vector<std::string>& files);

}  // namespace volpaint
