// Volume, stroke and session files that lie, made here byte by byte: a MetaImage LIST with a
// short or missing slice, a numbered pattern with a hole, zlib voxels that inflate short or a
// CompressedDataSize past the file, a multi-page TIFF with one odd page, headers whose data-file
// reference leaves their folder, and FIFOs, devices and folders where a file belongs. Each is
// refused naming the file and the slice or page, and the programs exit at once with status 1 in
// bounded memory instead of hanging or reading until memory is gone.
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <tiffio.h>
#include <zlib.h>

#include "binary_run.h"
#include "common/base/volume_error.h"
#include "common/paint/strokes.h"
#include "common/session/session.h"
#include "common/volume/volume_io.h"
#include "scratch_dir.h"
#include "tests/volume_values.h"
#include "trainer/batch/stroke_script.h"

namespace volpaint {
namespace {

namespace fs = std::filesystem;

void write_bytes(const fs::path& path, const std::vector<std::uint8_t>& bytes) {
    std::ofstream(path, std::ios::binary)
        .write(reinterpret_cast<const char*>(bytes.data()),
               static_cast<std::streamsize>(bytes.size()));
}

void write_text(const fs::path& path, const std::string& text) {
    std::ofstream(path, std::ios::binary) << text;
}

// `count` bytes counting up from `first`.
std::vector<std::uint8_t> ramp(std::size_t count, std::uint8_t first = 0) {
    std::vector<std::uint8_t> bytes(count);
    for (std::size_t i = 0; i < count; ++i) bytes[i] = static_cast<std::uint8_t>(first + i);
    return bytes;
}

std::vector<std::uint8_t> zlib_of(const std::vector<std::uint8_t>& bytes) {
    uLongf size = compressBound(static_cast<uLong>(bytes.size()));
    std::vector<std::uint8_t> out(size);
    EXPECT_EQ(compress(out.data(), &size, bytes.data(), static_cast<uLong>(bytes.size())), Z_OK);
    out.resize(size);
    return out;
}

// A MetaImage header of 8 x 8 x `slices` uint8 voxels; `data` is its ElementDataFile value.
std::string metaimage_header(int slices, const std::string& data, const std::string& extra = "") {
    return "ObjectType = Image\nNDims = 3\nDimSize = 8 8 " + std::to_string(slices) +
           "\nElementType = MET_UCHAR\n" + extra + "ElementDataFile = " + data + "\n";
}

// "s3.raw" from ("s", 3, ".raw").
std::string numbered(const char* stem, int number, const char* suffix) {
    return std::string(stem).append(std::to_string(number)).append(suffix);
}

std::string load_error(const fs::path& path, const LoadOptions& options = {}) {
    try {
        load_volume(path.string(), options);
    } catch (const VolumeError& e) {
        return e.what();
    }
    return "";
}

// The refusal of `path`, which must name every piece of `expected`.
void expect_refused(const fs::path& path, const std::vector<std::string>& expected,
                    const LoadOptions& options = {}) {
    const std::string error = load_error(path, options);
    ASSERT_FALSE(error.empty()) << path << " loaded";
    for (const auto& piece : expected)
        EXPECT_NE(error.find(piece), std::string::npos) << "'" << piece << "' not in: " << error;
}

TEST(LyingVolumeFiles, MetaImageListLoadsWhenEverySliceIsWhole) {
    const auto dir = testing::scratch_dir();
    std::string names;
    for (int z = 0; z < 4; ++z) {
        write_bytes(dir / numbered("s", z, ".raw"), ramp(64, std::uint8_t(z * 64)));
        names += numbered("s", z, ".raw\n");
    }
    write_text(dir / "list.mhd", metaimage_header(4, "LIST") + names);
    const Volume v = load_volume((dir / "list.mhd").string(), {.keep_file_axes = true});
    ASSERT_EQ(v.dims(), (Dims{8, 8, 4}));
    EXPECT_EQ(test::values_of(v)[3 * 64 + 5], 3 * 64 + 5);
}

TEST(LyingVolumeFiles, MetaImageListWithAShortOrMissingSliceIsRefused) {
    const auto dir = testing::scratch_dir();
    for (int z = 0; z < 4; ++z) write_bytes(dir / numbered("s", z, ".raw"), ramp(z == 2 ? 30 : 64));
    write_text(dir / "short.mhd", metaimage_header(4, "LIST") + "s0.raw\ns1.raw\ns2.raw\ns3.raw\n");
    expect_refused(dir / "short.mhd",
                   {"short.mhd", "slice 2", "s2.raw", "needs 64 bytes", "holds 30"});
    write_text(dir / "gap.mhd", metaimage_header(4, "LIST") + "s0.raw\ngone.raw\ns2.raw\ns3.raw\n");
    expect_refused(dir / "gap.mhd", {"gap.mhd", "slice 1's data file 'gone.raw'", "is missing"});
    write_text(dir / "few.mhd", metaimage_header(4, "LIST") + "s0.raw\ns1.raw\n");
    expect_refused(dir / "few.mhd", {"few.mhd", "LIST names 2 files; the dimensions need 4"});
    // MetaIO skips a last name without a line end and leaves its slice as memory held it.
    write_text(dir / "open.mhd", metaimage_header(4, "LIST") + "s0.raw\ns1.raw\ns3.raw\ns3.raw");
    expect_refused(dir / "open.mhd", {"open.mhd", "slice 3 ends the file without a line end"});
}

TEST(LyingVolumeFiles, MetaImagePatternWithAHoleOrAFormatIsRefused) {
    const auto dir = testing::scratch_dir();
    for (int z : {0, 1, 3}) write_bytes(dir / numbered("p00", z, ".raw"), ramp(64));
    write_text(dir / "pattern.mhd", metaimage_header(4, "p%03d.raw 0 3 1"));
    expect_refused(dir / "pattern.mhd",
                   {"pattern.mhd", "slice 2's data file 'p002.raw'", "is missing"});
    write_bytes(dir / "p002.raw", ramp(64));
    EXPECT_EQ(load_error(dir / "pattern.mhd"), "");
    // NRRD's numbered pattern (Teem, inside ITK) the same.
    write_text(dir / "pattern.nhdr",
               "NRRD0004\ntype: uint8\ndimension: 3\nsizes: 8 8 4\nencoding: "
               "raw\ndata file: q%03d.raw 0 3 1 2\n");
    for (int z : {0, 1, 3}) write_bytes(dir / numbered("q00", z, ".raw"), ramp(64));
    expect_refused(dir / "pattern.nhdr",
                   {"pattern.nhdr", "slice 2's data file 'q002.raw'", "is missing"});
    // MetaIO hands the pattern to sprintf, and divides by a step of (3 - 0) / 4 = 0.
    write_text(dir / "format.mhd", metaimage_header(4, "p%s%n.raw 0 3 1"));
    expect_refused(dir / "format.mhd", {"format.mhd", "one integer conversion"});
    write_text(dir / "step.mhd", metaimage_header(4, "p%03d.raw 0 3"));
    expect_refused(dir / "step.mhd", {"step.mhd", "it must be positive"});
}

TEST(LyingVolumeFiles, CompressedMetaImageMustInflateToItsVoxels) {
    const auto dir = testing::scratch_dir();
    const auto packed = zlib_of(ramp(256));
    auto local = [&](const std::string& name, int slices, const std::string& extra,
                     const std::vector<std::uint8_t>& data) {
        const std::string header =
            metaimage_header(slices, "LOCAL", "CompressedData = True\n" + extra);
        std::vector<std::uint8_t> bytes(header.begin(), header.end());
        bytes.insert(bytes.end(), data.begin(), data.end());
        write_bytes(dir / name, bytes);
        return dir / name;
    };
    const std::string size = "CompressedDataSize = " + std::to_string(packed.size()) + "\n";
    EXPECT_EQ(load_error(local("whole.mha", 4, size, packed)), "");
    // 256 bytes of zlib under a header asking for 8 x 8 x 8 = 512.
    expect_refused(local("short.mha", 8, size, packed),
                   {"short.mha", "inflate to 256 bytes, the header asks for 512"});
    expect_refused(local("past.mha", 4, "CompressedDataSize = 100000\n", packed),
                   {"past.mha", "CompressedDataSize says 100000 bytes",
                    "holds " + std::to_string(packed.size())});
    expect_refused(local("cut.mha", 4, "CompressedDataSize = 20\n", packed),
                   {"cut.mha", "the header asks for 256", "cut short"});
    write_bytes(dir / "slab.zraw", packed);
    write_text(dir / "slab.mhd", metaimage_header(8, "slab.zraw", "CompressedData = True\n"));
    expect_refused(dir / "slab.mhd", {"slab.mhd", "slab.zraw", "inflate to 256 bytes"});
    // A LIST of zlib slices: each must inflate to its 64 bytes.
    std::string names;
    for (int z = 0; z < 4; ++z) {
        write_bytes(dir / numbered("z", z, ".zraw"), zlib_of(ramp(z == 1 ? 40 : 64)));
        names += numbered("z", z, ".zraw\n");
    }
    write_text(dir / "slices.mhd", metaimage_header(4, "LIST", "CompressedData = True\n") + names);
    expect_refused(dir / "slices.mhd", {"slices.mhd", "slice 1", "z1.zraw", "inflate to 40 bytes"});
    write_bytes(dir / "z1.zraw", zlib_of(ramp(64)));
    EXPECT_EQ(load_error(dir / "slices.mhd"), "");
}

void write_tiff_pages(const fs::path& path, const std::vector<std::pair<int, int>>& sizes) {
    TIFF* tiff = TIFFOpen(path.c_str(), "w");
    ASSERT_NE(tiff, nullptr);
    for (const auto& [width, height] : sizes) {
        TIFFSetField(tiff, TIFFTAG_IMAGEWIDTH, width);
        TIFFSetField(tiff, TIFFTAG_IMAGELENGTH, height);
        TIFFSetField(tiff, TIFFTAG_BITSPERSAMPLE, 8);
        TIFFSetField(tiff, TIFFTAG_SAMPLESPERPIXEL, 1);
        TIFFSetField(tiff, TIFFTAG_PHOTOMETRIC, PHOTOMETRIC_MINISBLACK);
        TIFFSetField(tiff, TIFFTAG_PLANARCONFIG, PLANARCONFIG_CONTIG);
        TIFFSetField(tiff, TIFFTAG_ROWSPERSTRIP, height);
        TIFFSetField(tiff, TIFFTAG_SUBFILETYPE, FILETYPE_PAGE);
        const auto row = ramp(static_cast<std::size_t>(width));
        for (int y = 0; y < height; ++y)
            TIFFWriteScanline(tiff, const_cast<std::uint8_t*>(row.data()),
                              static_cast<std::uint32_t>(y));
        TIFFWriteDirectory(tiff);
    }
    TIFFClose(tiff);
}

TEST(LyingVolumeFiles, TiffStackWithOneOddPageIsRefused) {
    const auto dir = testing::scratch_dir();
    std::vector<std::pair<int, int>> pages(8, {64, 64});
    write_tiff_pages(dir / "even.tif", pages);
    EXPECT_EQ(load_volume((dir / "even.tif").string()).dims(), (Dims{64, 64, 8}));
    pages[5] = {80, 64};
    write_tiff_pages(dir / "odd.tif", pages);
    expect_refused(dir / "odd.tif", {"odd.tif", "page 5 is 80 x 64 pixels", "page 0 is 64 x 64"});
    fs::create_directories(dir / "stack");
    for (int z = 0; z < 4; ++z)
        write_tiff_pages(dir / "stack" / numbered("z", z, ".tif"), {{z == 3 ? 32 : 64, 64}});
    expect_refused(dir / "stack",
                   {"z3.tif", "page 0 is 32 x 64 pixels", "z0.tif page 0 is 64 x 64"});
}

// A header in dir/inside naming data outside it, directly, as ../, as an absolute path or through
// a symbolic link; refused unless LoadOptions::allow_outside_data_files.
TEST(LyingVolumeFiles, DataFileReferencesStayInTheHeadersFolder) {
    const auto dir = testing::scratch_dir();
    fs::create_directories(dir / "inside");
    write_bytes(dir / "secret.raw", ramp(256));
    write_bytes(dir / "inside" / "own.raw", ramp(256));
    fs::create_symlink(dir / "secret.raw", dir / "inside" / "link.raw");
    const std::string absolute = (dir / "secret.raw").string();
    const auto nrrd = [](const std::string& file) {
        return "NRRD0004\ntype: uint8\ndimension: 3\nsizes: 8 8 4\nencoding: raw\ndata file: " +
               file + "\n";
    };
    const auto sidecar = [](const std::string& file) {
        return R"({"format": "volpaint-raw/1", "dims": [8, 8, 4], "datatype": "uint8", "file": ")" +
               file + "\"}";
    };
    struct Case {
        std::string name, text, reference;
    };
    const std::vector<Case> cases = {
        {"up.nhdr", nrrd("../secret.raw"), "../secret.raw"},
        {"absolute.nhdr", nrrd(absolute), absolute},
        {"link.nhdr", nrrd("link.raw"), "link.raw"},
        {"list.nhdr", nrrd("LIST\nown.raw"), "LIST"},
        {"up.mhd", metaimage_header(4, "../secret.raw"), "../secret.raw"},
        {"absolute.mhd", metaimage_header(4, absolute), absolute},
        {"up.json", sidecar("../secret.raw"), "../secret.raw"},
        {"absolute.json", sidecar(absolute), absolute},
    };
    for (const auto& c : cases) {
        const fs::path header = dir / "inside" / c.name;
        write_text(header, c.name == "list.nhdr"
                               ? nrrd("LIST 2") + "own.raw\n../secret.raw\nown.raw\nown.raw\n"
                               : c.text);
        const std::string reference = c.name == "list.nhdr" ? "../secret.raw" : c.reference;
        const std::string outside =
            std::string(1, '\'').append(reference).append("' lies outside the header's folder");
        expect_refused(header, {c.name, outside, "--allow-outside-data-files"});
        if (c.name != "list.nhdr") {
            EXPECT_EQ(load_error(header, {.allow_outside_data_files = true}), "") << c.name;
        }
    }
    write_text(dir / "inside" / "own.nhdr", nrrd("own.raw"));
    write_text(dir / "inside" / "own.mhd", metaimage_header(4, "own.raw"));
    write_text(dir / "inside" / "own.json", sidecar("own.raw"));
    for (const char* name : {"own.nhdr", "own.mhd", "own.json"})
        EXPECT_EQ(load_error(dir / "inside" / name), "") << name;
}

TEST(LyingVolumeFiles, FifosDevicesAndFoldersAreRefusedWithoutBlocking) {
    const auto dir = testing::scratch_dir();
    for (const char* name : {"pipe.nii", "pipe.mha", "pipe.json", "pipe"})
        ASSERT_EQ(::mkfifo((dir / name).c_str(), 0600), 0);
    for (const char* name : {"pipe.nii", "pipe.mha", "pipe.json"})
        expect_refused(dir / name, {name, "is a FIFO (named pipe), not a regular file"});
    expect_refused("/dev/zero", {"/dev/zero", "is a character device"});
    // Data files named by a header: the same refusal, naming the header and the reference.
    write_text(
        dir / "raw.json",
        R"({"format": "volpaint-raw/1", "dims": [8, 8, 4], "datatype": "uint8", "file": "pipe"})");
    expect_refused(dir / "raw.json", {"raw.json", "its data file 'pipe'", "is a FIFO"});
    write_text(dir / "data.mhd", metaimage_header(4, "pipe"));
    expect_refused(dir / "data.mhd", {"data.mhd", "its data file 'pipe'", "is a FIFO"});

    auto stroke_error = [](const fs::path& path) {
        std::string errors;
        try {
            read_strokes(path.string());
        } catch (const StrokeError& e) {
            errors += std::string(e.what()) + "\n";
        }
        try {
            read_stroke_script(path.string());
        } catch (const StrokeError& e) {
            errors += std::string(e.what()) + "\n";
        }
        return errors;
    };
    const std::string from_pipe = stroke_error(dir / "pipe");
    EXPECT_EQ(std::count(from_pipe.begin(), from_pipe.end(), '\n'), 2) << from_pipe;
    EXPECT_NE(from_pipe.find("pipe': is a FIFO"), std::string::npos) << from_pipe;
    EXPECT_NE(stroke_error("/dev/zero").find("/dev/zero': is a character device"),
              std::string::npos);
    EXPECT_NE(stroke_error(dir).find("is a folder"), std::string::npos) << stroke_error(dir);

    for (const fs::path& path : {dir / "pipe", dir}) {
        try {
            load_session(path.string());
            ADD_FAILURE() << path << " loaded as a session";
        } catch (const SessionError& e) {
            const std::string error = e.what();
            EXPECT_TRUE(error.find("is a FIFO") != std::string::npos ||
                        error.find("is a folder") != std::string::npos)
                << error;
            EXPECT_EQ(error.find("bytes"), std::string::npos) << error;  // not "file of 2^63 bytes"
        }
    }
}

TEST(LyingVolumeFiles, AnOutOfRangeStrokeRadiusNamesTheFile) {
    const auto dir = testing::scratch_dir();
    write_text(dir / "huge.json",
               R"({"format": "volpaint-strokes/1", "strokes": [)"
               R"({"axis": 2, "center": [1, 1, 1], "radius": 1e400, "paint": "material"}]})");
    try {
        read_strokes((dir / "huge.json").string());
        ADD_FAILURE() << "a radius of 1e400 was read";
    } catch (const StrokeError& e) {
        EXPECT_NE(std::string(e.what()).find("huge.json"), std::string::npos) << e.what();
    }
}

// The programs given a FIFO or a device where a file belongs: status 1 at once, the file named,
// little memory (they used to wait forever, or read /dev/zero until memory ran out).
TEST(LyingVolumeFiles, ProgramsRefuseFifosAndDevicesAtOnce) {
    const auto dir = testing::scratch_dir();
    const fs::path pipe = dir / "pipe.nii";
    ASSERT_EQ(::mkfifo(pipe.c_str(), 0600), 0);
    write_text(
        dir / "volume.json",
        R"({"format": "volpaint-raw/1", "dims": [8, 8, 8], "datatype": "uint8", "file": "volume.raw"})");
    write_bytes(dir / "volume.raw", ramp(512));
    const std::string volume = (dir / "volume.json").string();
    struct Case {
        std::string program, args, named;
    };
    const std::vector<Case> cases = {
        {"volpaint-trainer", "--headless --volume " + pipe.string(), pipe.string()},
        {"volpaint-trainer", "--headless --volume " + volume + " --strokes /dev/zero", "/dev/zero"},
        {"volpaint-trainer", "--headless --volume " + volume + " --strokes " + pipe.string(),
         pipe.string()},
        {"volpaint-trainer",
         "--apply " + pipe.string() + " --volume " + volume + " --export-probability " +
             (dir / "p.nii").string(),
         pipe.string()},
        {"volpaint-renderer", "--offscreen --width 16 --height 16 --volume " + pipe.string(),
         pipe.string()},
        {"volpaint-renderer",
         "--offscreen --width 16 --height 16 --volume " + volume + " --weights " + pipe.string(),
         pipe.string()},
    };
    for (const auto& c : cases) {
        const testing::BinaryRun run = testing::run_measured(c.program, c.args);
        EXPECT_EQ(run.exit_code, 1) << c.args << "\n" << run.output;
        EXPECT_NE(run.output.find(c.named), std::string::npos) << c.args << "\n" << run.output;
        EXPECT_LT(run.seconds, 20) << c.args;  // a hang runs into the 60 s limit
        if (run.max_rss_kb >= 0) {
            EXPECT_LT(run.max_rss_kb, 512 * 1024) << c.args << "\n" << run.output;
        }
    }
}

}  // namespace
}  // namespace volpaint
