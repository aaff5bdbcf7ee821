#!/usr/bin/python3
"""Writes Colin27 (or any 3-D uint8/uint16 NIfTI) in the formats volpaint reads through ITK, so
the tests can check each loads to the same voxels and world geometry as the NIfTI original.
Test data only, written into the build's scratch folder at test time; never committed.

usage: write_colin27_formats.py IN.nii.gz OUT_DIR

OUT_DIR receives
  reference.nii.gz   the voxels of IN with an oblique voxel-to-world matrix (IN's matrix turned
                     20 degrees about x and 15 about z): the geometry every file below must carry
  dicom/             a DICOM MR series (one file per slice, uint16, rescale intercept -24)
  dicom_axial/       the same with IN's own (axial) matrix: dcm2niix turns it into a uint16
                     NIfTI of IN's voxels, rows stored bottom-up (the stored-type test)
  colin_multiframe.dcm  one Enhanced MR multi-frame file of the same oblique volume (uint16,
                     rescale intercept -24 in the shared functional groups)
  colin.nrrd         NRRD, gzip, RAS space;  colin.nhdr + colin.raw: detached NRRD header
  colin.mha          MetaImage, one file;    colin.mhd + colin_mhd.raw: header and raw data
  colin_uint16.nii.gz  the same voxels and matrix as IN, stored as uint16 (the stored-type test)
  colin_nifti2.nii   NIfTI-2 with the oblique matrix; colin_nifti2_be.nii.gz the same, big-endian
                     int16
  colin_analyze.hdr + .img  Analyze 7.5 (voxels and spacing only: Analyze has no world matrix)
  colin_stack.tif    a multi-page 8-bit TIFF, one page per slice (z), rows = y
  tiff/              the same pages as one file each, slice000.tif ...
"""
import math
import os
import sys

import nibabel as nib
import numpy as np
import pydicom
from pydicom.dataset import FileDataset, FileMetaDataset
from pydicom.uid import ExplicitVRLittleEndian, generate_uid

MR_IMAGE_STORAGE = "1.2.840.10008.5.1.4.1.1.4"
RESCALE_INTERCEPT = -24  # stored = value + 24: the reader must apply it


def rotation(axis, degrees):
    c, s = math.cos(math.radians(degrees)), math.sin(math.radians(degrees))
    i, j = [(1, 2), (0, 2), (0, 1)][axis]
    r = np.eye(4)
    r[i, i], r[i, j], r[j, i], r[j, j] = c, -s, s, c
    return r


def oblique(affine):
    return rotation(2, 15) @ rotation(0, 20) @ affine


def to_lps(affine):
    return np.diag([-1.0, -1.0, 1.0, 1.0]) @ affine


def write_reference(data, affine, path):
    img = nib.Nifti1Image(data, affine)
    img.set_qform(affine, 1)
    img.set_sform(affine, 1)
    nib.save(img, path)


def write_dicom_series(data, affine, folder):
    os.makedirs(folder, exist_ok=True)
    lps = to_lps(affine)
    spacing = np.linalg.norm(affine[:3, :3], axis=0)
    row_cosine = lps[:3, 0] / spacing[0]  # along a row: the x index (DICOM column)
    col_cosine = lps[:3, 1] / spacing[1]  # down a column: the y index (DICOM row)
    study, series, frame = generate_uid(), generate_uid(), generate_uid()
    for k in range(data.shape[2]):
        meta = FileMetaDataset()
        meta.MediaStorageSOPClassUID = MR_IMAGE_STORAGE
        meta.MediaStorageSOPInstanceUID = generate_uid()
        meta.TransferSyntaxUID = ExplicitVRLittleEndian
        path = os.path.join(folder, "slice%04d.dcm" % k)
        ds = FileDataset(path, {}, file_meta=meta, preamble=b"\0" * 128)
        ds.SOPClassUID = MR_IMAGE_STORAGE
        ds.SOPInstanceUID = meta.MediaStorageSOPInstanceUID
        ds.StudyInstanceUID, ds.SeriesInstanceUID, ds.FrameOfReferenceUID = study, series, frame
        ds.Modality = "MR"
        ds.PatientName, ds.PatientID = "Colin27^Test", "colin27"
        ds.StudyDate, ds.SeriesNumber, ds.InstanceNumber = "20260101", 1, k + 1
        ds.SeriesDescription = "colin27 oblique"
        ds.ImageOrientationPatient = [float("%.8f" % v) for v in (*row_cosine, *col_cosine)]
        ds.ImagePositionPatient = [float("%.6f" % v) for v in lps[:3, :3] @ [0, 0, k] + lps[:3, 3]]
        ds.PixelSpacing = [float(spacing[1]), float(spacing[0])]  # row spacing, column spacing
        ds.SliceThickness = float(spacing[2])
        ds.SpacingBetweenSlices = float(spacing[2])
        ds.SamplesPerPixel, ds.PhotometricInterpretation = 1, "MONOCHROME2"
        ds.Rows, ds.Columns = data.shape[1], data.shape[0]
        ds.BitsAllocated, ds.BitsStored, ds.HighBit, ds.PixelRepresentation = 16, 16, 15, 0
        ds.RescaleIntercept, ds.RescaleSlope, ds.RescaleType = RESCALE_INTERCEPT, 1, "US"
        frame_pixels = (data[:, :, k].T.astype(np.int32) - RESCALE_INTERCEPT).astype("<u2")
        ds.PixelData = frame_pixels.tobytes()
        ds.is_little_endian, ds.is_implicit_VR = True, False
        ds.save_as(path, write_like_original=False)


ENHANCED_MR_IMAGE_STORAGE = "1.2.840.10008.5.1.4.1.1.4.1"


def write_dicom_multiframe(data, affine, path):
    """Geometry in the functional groups: orientation, pixel measures and rescale shared, each
    frame's ImagePositionPatient on its own."""
    from pydicom.sequence import Sequence
    from pydicom.dataset import Dataset
    lps = to_lps(affine)
    spacing = np.linalg.norm(affine[:3, :3], axis=0)
    meta = FileMetaDataset()
    meta.MediaStorageSOPClassUID = ENHANCED_MR_IMAGE_STORAGE
    meta.MediaStorageSOPInstanceUID = generate_uid()
    meta.TransferSyntaxUID = ExplicitVRLittleEndian
    ds = FileDataset(path, {}, file_meta=meta, preamble=b"\0" * 128)
    ds.SOPClassUID, ds.SOPInstanceUID = ENHANCED_MR_IMAGE_STORAGE, meta.MediaStorageSOPInstanceUID
    ds.StudyInstanceUID, ds.SeriesInstanceUID = generate_uid(), generate_uid()
    ds.FrameOfReferenceUID = generate_uid()
    ds.Modality, ds.PatientName, ds.PatientID = "MR", "Colin27^Test", "colin27"
    ds.StudyDate, ds.SeriesNumber, ds.InstanceNumber = "20260101", 2, 1
    ds.ImageType = ["ORIGINAL", "PRIMARY", "M", "NONE"]
    ds.NumberOfFrames = data.shape[2]
    ds.SamplesPerPixel, ds.PhotometricInterpretation = 1, "MONOCHROME2"
    ds.Rows, ds.Columns = data.shape[1], data.shape[0]
    ds.BitsAllocated, ds.BitsStored, ds.HighBit, ds.PixelRepresentation = 16, 16, 15, 0
    measures = Dataset()
    measures.PixelSpacing = [float(spacing[1]), float(spacing[0])]
    measures.SliceThickness = float(spacing[2])
    measures.SpacingBetweenSlices = float(spacing[2])
    orientation = Dataset()
    orientation.ImageOrientationPatient = [
        float("%.8f" % v) for v in (*(lps[:3, 0] / spacing[0]), *(lps[:3, 1] / spacing[1]))]
    rescale = Dataset()
    rescale.RescaleIntercept, rescale.RescaleSlope, rescale.RescaleType = RESCALE_INTERCEPT, 1, "US"
    shared = Dataset()
    shared.PixelMeasuresSequence = Sequence([measures])
    shared.PlaneOrientationSequence = Sequence([orientation])
    shared.PixelValueTransformationSequence = Sequence([rescale])
    ds.SharedFunctionalGroupsSequence = Sequence([shared])
    frames = []
    for k in range(data.shape[2]):
        position = Dataset()
        position.ImagePositionPatient = [
            float("%.6f" % v) for v in lps[:3, :3] @ [0, 0, k] + lps[:3, 3]]
        frame = Dataset()
        frame.PlanePositionSequence = Sequence([position])
        frames.append(frame)
    ds.PerFrameFunctionalGroupsSequence = Sequence(frames)
    pixels = (np.transpose(data, (2, 1, 0)).astype(np.int32) - RESCALE_INTERCEPT).astype("<u2")
    ds.PixelData = pixels.tobytes()
    ds.is_little_endian, ds.is_implicit_VR = True, False
    ds.save_as(path, write_like_original=False)


def vector(v):
    return "(" + ",".join("%.10g" % x for x in v) + ")"


def write_nrrd(data, affine, out_dir):
    """RAS space, so the reader's conversion to ITK's LPS and back is exercised."""
    header = [
        "NRRD0004",
        "type: unsigned char",
        "dimension: 3",
        "space: right-anterior-superior",
        "sizes: %d %d %d" % data.shape,
        "space directions: " + " ".join(vector(affine[:3, i]) for i in range(3)),
        "kinds: domain domain domain",
        "endian: little",
        "space origin: " + vector(affine[:3, 3]),
    ]
    raw = np.asfortranarray(data).tobytes(order="F")
    import gzip
    with open(os.path.join(out_dir, "colin.nrrd"), "wb") as f:
        f.write(("\n".join(header + ["encoding: gzip"]) + "\n\n").encode())
        f.write(gzip.compress(raw))
    with open(os.path.join(out_dir, "colin.nhdr"), "w") as f:
        f.write("\n".join(header + ["encoding: raw", "data file: colin.raw"]) + "\n")
    with open(os.path.join(out_dir, "colin.raw"), "wb") as f:
        f.write(raw)


def write_metaimage(data, affine, out_dir):
    """MetaImage is LPS; TransformMatrix lists each axis's direction in turn."""
    lps = to_lps(affine)
    spacing = np.linalg.norm(lps[:3, :3], axis=0)
    direction = lps[:3, :3] / spacing
    def header(data_file):
        return "\n".join([
            "ObjectType = Image",
            "NDims = 3",
            "BinaryData = True",
            "BinaryDataByteOrderMSB = False",
            "CompressedData = False",
            "TransformMatrix = " + " ".join("%.10g" % direction[r, c] for c in range(3) for r in range(3)),
            "Offset = " + " ".join("%.10g" % v for v in lps[:3, 3]),
            "ElementSpacing = " + " ".join("%.10g" % v for v in spacing),
            "DimSize = %d %d %d" % data.shape,
            "ElementType = MET_UCHAR",
            "ElementDataFile = " + data_file,
        ]) + "\n"
    raw = np.asfortranarray(data).tobytes(order="F")
    with open(os.path.join(out_dir, "colin.mha"), "wb") as f:
        f.write(header("LOCAL").encode())
        f.write(raw)
    with open(os.path.join(out_dir, "colin.mhd"), "w") as f:
        f.write(header("colin_mhd.raw"))
    with open(os.path.join(out_dir, "colin_mhd.raw"), "wb") as f:
        f.write(raw)


def tiff_page(pixels, next_ifd_at, ifd_at):
    """One uncompressed 8-bit grey page: its pixels, then its IFD (baseline TIFF, little endian)."""
    import struct
    height, width = pixels.shape
    data_at = ifd_at - pixels.nbytes
    tags = [(256, 3, width), (257, 3, height), (258, 3, 8), (259, 3, 1), (262, 3, 1),
            (273, 4, data_at), (277, 3, 1), (278, 3, height), (279, 4, pixels.nbytes),
            (284, 3, 1)]
    ifd = struct.pack("<H", len(tags))
    for tag, kind, value in tags:
        ifd += struct.pack("<HHI", tag, kind, 1) + (struct.pack("<HH", value, 0) if kind == 3
                                                     else struct.pack("<I", value))
    return pixels.tobytes() + ifd + struct.pack("<I", next_ifd_at)


def write_tiff(pages, path):
    import struct
    out = bytearray(b"II*\0" + struct.pack("<I", 0))
    first_ifd = None
    for n, page in enumerate(pages):
        ifd_at = len(out) + page.nbytes
        ifd_bytes = 2 + 12 * 10 + 4
        next_at = ifd_at + ifd_bytes + page.nbytes if n + 1 < len(pages) else 0
        out += tiff_page(page, next_at, ifd_at)
        first_ifd = first_ifd or ifd_at
    out[4:8] = struct.pack("<I", first_ifd)
    with open(path, "wb") as f:
        f.write(out)


def write_tiffs(data, out_dir):
    pages = [np.ascontiguousarray(data[:, :, k].T) for k in range(data.shape[2])]
    write_tiff(pages, os.path.join(out_dir, "colin_stack.tif"))
    os.makedirs(os.path.join(out_dir, "tiff"), exist_ok=True)
    for k, page in enumerate(pages):
        write_tiff([page], os.path.join(out_dir, "tiff", "slice%03d.tif" % k))


def main():
    source, out_dir = sys.argv[1], sys.argv[2]
    os.makedirs(out_dir, exist_ok=True)
    img = nib.load(source)
    data = np.asanyarray(img.dataobj)
    if data.dtype != np.uint8:
        sys.exit("write_colin27_formats: %s is %s; this writer expects uint8" % (source, data.dtype))
    affine = oblique(img.affine)
    write_reference(data, affine, os.path.join(out_dir, "reference.nii.gz"))
    write_dicom_series(data, affine, os.path.join(out_dir, "dicom"))
    write_dicom_series(data, img.affine, os.path.join(out_dir, "dicom_axial"))
    write_dicom_multiframe(data, affine, os.path.join(out_dir, "colin_multiframe.dcm"))
    write_nrrd(data, affine, out_dir)
    write_metaimage(data, affine, out_dir)
    write_tiffs(data, out_dir)
    nifti2 = nib.Nifti2Image(data, affine)
    nifti2.set_qform(affine, 1)
    nifti2.set_sform(affine, 1)
    nib.save(nifti2, os.path.join(out_dir, "colin_nifti2.nii"))
    big = nib.Nifti2Image(data.astype(">i2"), affine)
    big.set_qform(affine, 1)
    big.set_sform(affine, 1)
    nib.save(big, os.path.join(out_dir, "colin_nifti2_be.nii.gz"))
    nib.save(nib.AnalyzeImage(data, img.affine), os.path.join(out_dir, "colin_analyze.hdr"))
    wide = nib.Nifti1Image(data.astype(np.uint16), img.affine, img.header)
    wide.set_data_dtype(np.uint16)
    nib.save(wide, os.path.join(out_dir, "colin_uint16.nii.gz"))


if __name__ == "__main__":
    main()
