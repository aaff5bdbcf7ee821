"""Writes the odd DICOM inputs the tests open, into OUT_DIR:

single_slice.dcm   one 64 x 48 CT image (int16 stored, rescaled by -1024) with two window presets
                   (WindowCenter 40\\300, WindowWidth 400\\1500): one slice, a preset to open with.
no_window.dcm      the same image without the presets.
<name>.u16         for each 12-bit JPEG of pydicom's test files (JPEG-lossy.dcm, JPGExtended.dcm),
                   its pixels as DCMTK decodes them (dcmdjpeg), rows of little-endian uint16: the
                   reference volpaint's GDCM-decoded voxels are held to. Skipped without dcmdjpeg.

Usage: write_odd_dicoms.py OUT_DIR   (Debian's python3: pydicom and numpy)
"""
import os
import shutil
import subprocess
import sys

import numpy as np
import pydicom
import pydicom.data
from pydicom.dataset import Dataset, FileMetaDataset
from pydicom.uid import ExplicitVRLittleEndian, generate_uid

CT_IMAGE_STORAGE = "1.2.840.10008.5.1.4.1.1.2"
TWELVE_BIT_JPEGS = ("JPEG-lossy.dcm", "JPGExtended.dcm")


def ct_slice(with_window):
    meta = FileMetaDataset()
    meta.MediaStorageSOPClassUID = CT_IMAGE_STORAGE
    meta.MediaStorageSOPInstanceUID = generate_uid()
    meta.TransferSyntaxUID = ExplicitVRLittleEndian
    ds = Dataset()
    ds.file_meta = meta
    ds.is_little_endian, ds.is_implicit_VR = True, False
    ds.SOPClassUID, ds.SOPInstanceUID = CT_IMAGE_STORAGE, meta.MediaStorageSOPInstanceUID
    ds.Modality = "CT"
    ds.StudyInstanceUID, ds.SeriesInstanceUID = generate_uid(), generate_uid()
    ds.PatientName, ds.PatientID = "Odd^Inputs", "odd"
    ds.ImagePositionPatient = [-32.0, -24.0, 10.0]
    ds.ImageOrientationPatient = [1, 0, 0, 0, 1, 0]
    ds.PixelSpacing = [0.8, 0.7]
    ds.SliceThickness = 2.5
    rows, columns = 48, 64
    ds.Rows, ds.Columns = rows, columns
    ds.SamplesPerPixel, ds.PhotometricInterpretation = 1, "MONOCHROME2"
    ds.BitsAllocated, ds.BitsStored, ds.HighBit, ds.PixelRepresentation = 16, 16, 15, 1
    ds.RescaleIntercept, ds.RescaleSlope = -1024, 1
    if with_window:
        ds.WindowCenter = [40, 300]
        ds.WindowWidth = [400, 1500]
    y, x = np.mgrid[0:rows, 0:columns]
    stored = (x * 30 + y * 5).astype(np.int16)  # -1024 .. 1101 HU after the rescale
    ds.PixelData = stored.tobytes()
    return ds


def write_jpeg_references(out):
    if shutil.which("dcmdjpeg") is None:
        return
    folder = os.path.join(os.path.dirname(pydicom.data.__file__), "test_files")
    for name in TWELVE_BIT_JPEGS:
        decoded = os.path.join(out, name + ".decoded.dcm")
        subprocess.run(["dcmdjpeg", os.path.join(folder, name), decoded], check=True,
                       stderr=subprocess.DEVNULL)
        pixels = pydicom.dcmread(decoded).pixel_array.astype("<u2")
        pixels.tofile(os.path.join(out, name[:-4] + ".u16"))
        os.remove(decoded)


def main():
    out = sys.argv[1]
    os.makedirs(out, exist_ok=True)
    ct_slice(True).save_as(os.path.join(out, "single_slice.dcm"), write_like_original=False)
    ct_slice(False).save_as(os.path.join(out, "no_window.dcm"), write_like_original=False)
    write_jpeg_references(out)


if __name__ == "__main__":
    main()
