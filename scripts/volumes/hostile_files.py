#!/usr/bin/env python3
"""Writes small files that claim, or inflate to, far more than they hold: the inputs of
scripts/bounded_reading_test.sh and of the bounded-reading figures in docs/benchmarks.md.

Usage: hostile_files.py OUT_DIR [--trailing-gib G] [--members N] [--cap-members M]
  nifti_trailing.nii.gz  a 32^3 float NIfTI, then G GiB of zeros, in one gzip member (~1 MB/GiB)
  nifti_members.nii.gz   the same volume, then N gzip members of 1 MiB of zeros each (~1 KB each)
  nifti_cap.nii.gz       the same volume, then M members of 64 MiB of zeros (~64 KB each)
  session.vps            a gzip of 900 MiB of zeros named as a session (~900 KB)
  nrrd_double.nrrd       a NRRD header claiming 800^3 doubles, then 32 KiB
  meta_N.mha             a MetaImage of N^3 float voxels (N from --meta, repeatable)
"""
import argparse
import os
import struct
import zlib

CHUNK = 1 << 24


def nifti_32():
    """A 32^3 float32 NIfTI-1 (.nii bytes): a ramp, so it loads as a real volume."""
    h = bytearray(348)
    struct.pack_into("<i", h, 0, 348)
    struct.pack_into("<8h", h, 40, 3, 32, 32, 32, 1, 1, 1, 1)
    struct.pack_into("<hh", h, 70, 16, 32)  # float32
    struct.pack_into("<8f", h, 76, 1, 1, 1, 1, 1, 1, 1, 1)
    struct.pack_into("<f", h, 108, 352.0)
    h[344:348] = b"n+1\0"
    voxels = struct.pack("<%df" % 32 ** 3, *(float(i % 251) for i in range(32 ** 3)))
    return bytes(h) + bytes(4) + voxels


def gzip_header():
    return b"\x1f\x8b\x08\x00\x00\x00\x00\x00\x00\x03"


def one_member_with_zeros(prefix, zero_chunks):
    """One gzip member: prefix, then zero_chunks x 16 MiB of zeros. A full flush after each chunk
    resets the compressor, so every zero chunk compresses to the same bytes: compressed once."""
    c = zlib.compressobj(9, zlib.DEFLATED, -15)
    body = [c.compress(prefix), c.flush(zlib.Z_FULL_FLUSH)]
    zeros = bytes(CHUNK)
    block = c.compress(zeros) + c.flush(zlib.Z_FULL_FLUSH)
    crc = zlib.crc32(prefix)
    for _ in range(zero_chunks):
        crc = zlib.crc32(zeros, crc)
    body += [block] * zero_chunks + [c.flush()]
    size = len(prefix) + zero_chunks * CHUNK
    return gzip_header() + b"".join(body) + struct.pack("<II", crc, size & 0xFFFFFFFF)


def zero_member(size):
    c = zlib.compressobj(9, zlib.DEFLATED, 31)
    return c.compress(bytes(size)) + c.flush()


def members_after(prefix, count, size):
    first = zlib.compressobj(9, zlib.DEFLATED, 31)
    return first.compress(prefix) + first.flush() + zero_member(size) * count


def metaimage(n):
    header = ("ObjectType = Image\nNDims = 3\nDimSize = %d %d %d\nElementType = MET_FLOAT\n"
              "ElementSpacing = 1 1 1\nElementByteOrderMSB = False\nElementDataFile = LOCAL\n"
              % (n, n, n)).encode()
    return header + bytes(4 * n ** 3)


def main():
    p = argparse.ArgumentParser()
    p.add_argument("out")
    p.add_argument("--trailing-gib", type=float, default=1)
    p.add_argument("--members", type=int, default=1500)
    p.add_argument("--cap-members", type=int, default=0)
    p.add_argument("--meta", type=int, action="append", default=[])
    a = p.parse_args()
    os.makedirs(a.out, exist_ok=True)
    nii = nifti_32()

    def write(name, data):
        with open(os.path.join(a.out, name), "wb") as f:
            f.write(data)

    write("nifti_trailing.nii.gz", one_member_with_zeros(nii, int(a.trailing_gib * 64)))
    write("nifti_members.nii.gz", members_after(nii, a.members, 1 << 20))
    if a.cap_members:
        write("nifti_cap.nii.gz", members_after(nii, a.cap_members, 1 << 26))
    write("session.vps", zero_member(1 << 20) * 900)
    write("nrrd_double.nrrd", b"NRRD0004\ntype: double\ndimension: 3\nsizes: 800 800 800\n"
          b"encoding: raw\nendian: little\n\n" + bytes(32 * 1024))
    for n in a.meta:
        write("meta_%d.mha" % n, metaimage(n))


if __name__ == "__main__":
    main()
