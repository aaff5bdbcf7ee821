#!/usr/bin/python3
"""HDF5 volumes as their own tools write them (h5py), and the referee of what volpaint writes.

  write_hdf5_volumes.py write DIR
      Writes into DIR: plain, ilastik-style, BigDataViewer and broken HDF5 files, and beside each
      volume its voxels as raw little-endian bytes (NAME.LEVEL.raw, channel fastest, then x, y, z)
      with index.json saying what each file holds.
  write_hdf5_volumes.py check-bdv OUT.xml [REFERENCE.raw]
      Checks a BigDataViewer XML + HDF5 written by volpaint: the XML names the .h5; every level
      is int16, chunked as /s00/subdivisions says, sized level 0 / resolutions (rounded up);
      level k+1 is the 2x2x2 mean (rounded half up) of level k; level 0 equals the reference
      (uint16, x fastest) when given. Prints "ok" or the first difference (exit 1).
"""
import json
import os
import sys
import xml.etree.ElementTree as ET

import h5py
import numpy as np


def raw(directory, name, level, zyx_array):
    """zyx[c] C order is x fastest (channel fastest): the VoxelSource order."""
    path = os.path.join(directory, f"{name}.{level}.raw")
    np.ascontiguousarray(zyx_array).astype(zyx_array.dtype.newbyteorder("<")).tofile(path)
    return os.path.basename(path)


def pattern(shape, dtype, seed):
    rng = np.random.default_rng(seed)
    info = np.iinfo(dtype) if np.issubdtype(dtype, np.integer) else None
    if info:
        return rng.integers(info.min, info.max, size=shape, endpoint=True, dtype=dtype)
    return rng.standard_normal(shape).astype(dtype)


def axistags(keys, resolution=None):
    axes = []
    for k in keys:
        axis = {"key": k, "typeFlags": 2 if k in "xyz" else (1 if k == "c" else 8),
                "resolution": (resolution or {}).get(k, 0), "description": ""}
        axes.append(axis)
    return json.dumps({"axes": axes})


def write_plain(d, index):
    data = pattern((21, 34, 47), np.uint16, 1)  # z, y, x
    with h5py.File(os.path.join(d, "plain.h5"), "w") as f:
        f.create_dataset("volume", data=data, chunks=(8, 16, 16))
    index["plain"] = {"file": "plain.h5", "type": "uint16", "channels": 1,
                      "levels": [{"dims": [47, 34, 21], "raw": raw(d, "plain", 0, data)}]}
    contiguous = pattern((9, 10, 11), np.int8, 2)
    with h5py.File(os.path.join(d, "contiguous.h5"), "w") as f:
        f.create_dataset("data", data=contiguous.astype(">i1"))
    index["contiguous"] = {"file": "contiguous.h5", "type": "int8", "channels": 1,
                           "levels": [{"dims": [11, 10, 9],
                                       "raw": raw(d, "contiguous", 0, contiguous)}]}
    big_endian = pattern((12, 13, 14), np.int16, 3)
    with h5py.File(os.path.join(d, "big_endian.h5"), "w") as f:
        f.create_dataset("data", data=big_endian.astype(">i2"), chunks=(4, 5, 6))
    index["big_endian"] = {"file": "big_endian.h5", "type": "int16", "channels": 1,
                           "levels": [{"dims": [14, 13, 12],
                                       "raw": raw(d, "big_endian", 0, big_endian)}]}


def write_ilastik(d, index):
    # ilastik's default export: zyxc, gzip-compressed chunks, axistags beside the data.
    zyxc = pattern((18, 25, 33, 1), np.uint8, 4)
    with h5py.File(os.path.join(d, "ilastik_zyxc.h5"), "w") as f:
        s = f.create_dataset("exported_data", data=zyxc, chunks=(8, 8, 8, 1), compression="gzip")
        s.attrs["axistags"] = axistags("zyxc", {"x": 0.25, "y": 0.5, "z": 2.0})
    index["ilastik_zyxc"] = {"file": "ilastik_zyxc.h5", "type": "uint8", "channels": 1,
                             "spacing": [0.25, 0.5, 2.0],
                             "levels": [{"dims": [33, 25, 18], "raw": raw(d, "ilastik_zyxc", 0, zyxc)}]}
    # Probabilities of two classes over a time axis.
    tzyxc = pattern((1, 11, 17, 23, 2), np.float32, 5)
    with h5py.File(os.path.join(d, "ilastik_tzyxc.h5"), "w") as f:
        s = f.create_dataset("exported_data", data=tzyxc, chunks=(1, 6, 6, 6, 2))
        s.attrs["axistags"] = axistags("tzyxc")
    index["ilastik_tzyxc"] = {"file": "ilastik_tzyxc.h5", "type": "float32", "channels": 2,
                              "levels": [{"dims": [23, 17, 11],
                                          "raw": raw(d, "ilastik_tzyxc", 0, tzyxc[0])}]}
    # Axes in another order (x slowest, as vigra's default): volpaint reorders them.
    xyz = pattern((19, 14, 9), np.int16, 6)  # x, y, z
    with h5py.File(os.path.join(d, "ilastik_xyz.h5"), "w") as f:
        s = f.create_dataset("exported_data", data=xyz, chunks=(5, 5, 5))
        s.attrs["axistags"] = axistags("xyz")
    index["ilastik_xyz"] = {"file": "ilastik_xyz.h5", "type": "int16", "channels": 1,
                            "levels": [{"dims": [19, 14, 9],
                                        "raw": raw(d, "ilastik_xyz", 0, xyz.transpose(2, 1, 0))}]}
    # Colour, channels before x.
    cyxz = pattern((3, 10, 12, 7), np.uint8, 7)  # c, y, x, z
    with h5py.File(os.path.join(d, "ilastik_rgb.h5"), "w") as f:
        s = f.create_dataset("exported_data", data=cyxz, chunks=(3, 4, 4, 4))
        s.attrs["axistags"] = axistags("cyxz")
    index["ilastik_rgb"] = {"file": "ilastik_rgb.h5", "type": "rgb24", "channels": 3,
                            "levels": [{"dims": [12, 10, 7],
                                        "raw": raw(d, "ilastik_rgb", 0, cyxz.transpose(3, 1, 2, 0))}]}


def bdv_xml(d, name, h5name, size, voxel):
    text = f"""<?xml version="1.0" encoding="UTF-8"?>
<SpimData version="0.2">
  <BasePath type="relative">.</BasePath>
  <SequenceDescription>
    <ImageLoader format="bdv.hdf5">
      <hdf5 type="relative">{h5name}</hdf5>
    </ImageLoader>
    <ViewSetups>
      <ViewSetup>
        <id>0</id>
        <name>channel 1</name>
        <size>{size[0]} {size[1]} {size[2]}</size>
        <voxelSize>
          <unit>micrometer</unit>
          <size>{voxel[0]} {voxel[1]} {voxel[2]}</size>
        </voxelSize>
      </ViewSetup>
    </ViewSetups>
    <Timepoints type="range">
      <first>0</first>
      <last>0</last>
    </Timepoints>
  </SequenceDescription>
</SpimData>
"""
    with open(os.path.join(d, name), "w") as f:
        f.write(text)


def write_bdv(d, index, name="bdv", bad_level=False):
    """As BigDataViewer's exporter: floor-divided levels, uint16 bits in int16 datasets."""
    level0 = pattern((20, 37, 50), np.uint16, 8)  # z, y, x; half the values above 32767
    factors = [1, 2, 4]
    levels = [level0]
    for f in factors[1:]:
        z, y, x = (max(1, n // f) for n in level0.shape)
        levels.append(pattern((z, y, x), np.uint16, 8 + f))
    if bad_level:
        levels[1] = levels[1][:, :, :-3]
    subdivisions = [[32, 32, 16], [16, 16, 8], [8, 8, 4]]  # x, y, z
    with h5py.File(os.path.join(d, f"{name}.h5"), "w") as f:
        f["s00/resolutions"] = np.array([[k, k, k] for k in factors], dtype=np.float64)
        f["s00/subdivisions"] = np.array(subdivisions, dtype=np.int32)
        for k, level in enumerate(levels):
            chunk = tuple(min(c, n) for c, n in zip(reversed(subdivisions[k]), level.shape))
            f.create_dataset(f"t00000/s00/{k}/cells", data=level.view(np.int16), chunks=chunk)
    bdv_xml(d, f"{name}.xml", f"{name}.h5", (50, 37, 20), (0.5, 0.5, 2.0))
    if not bad_level:
        index[name] = {"file": f"{name}.xml", "type": "uint16", "channels": 1,
                       "spacing": [0.5, 0.5, 2.0],
                       "levels": [{"dims": list(reversed(level.shape)), "factor": [f, f, f],
                                   "chunk": subdivisions[k], "raw": raw(d, name, k, level)}
                                  for k, (f, level) in enumerate(zip(factors, levels))]}


def write_broken(d, index):
    with h5py.File(os.path.join(d, "several.h5"), "w") as f:
        f.create_dataset("raw", data=pattern((4, 5, 6), np.uint8, 9))
        f.create_dataset("labels/seg", data=pattern((4, 5, 6), np.uint8, 10))
        f.create_dataset("meta", data=np.arange(3))
    index["several_labels"] = {"file": "several.h5", "dataset": "/labels/seg", "type": "uint8",
                               "channels": 1,
                               "levels": [{"dims": [6, 5, 4], "raw": raw(d, "several_labels", 0,
                                                                       pattern((4, 5, 6), np.uint8, 10))}]}
    # Chunks never written read as the fill value: HDF5's rule, which h5py shows too.
    with h5py.File(os.path.join(d, "sparse.h5"), "w") as f:
        s = f.create_dataset("volume", shape=(16, 16, 16), dtype=np.uint16, chunks=(8, 8, 8),
                             fillvalue=7)
        s[0:8, 0:8, 0:8] = 1000
    with h5py.File(os.path.join(d, "sparse.h5"), "r") as f:
        sparse = f["volume"][...]
        assert f["volume"].id.get_num_chunks() == 1
    index["sparse"] = {"file": "sparse.h5", "type": "uint16", "channels": 1,
                       "levels": [{"dims": [16, 16, 16], "raw": raw(d, "sparse", 0, sparse)}]}
    big = pattern((64, 64, 64), np.uint16, 11)
    with h5py.File(os.path.join(d, "whole.h5"), "w") as f:
        f.create_dataset("volume", data=big, chunks=(16, 16, 16))
    size = os.path.getsize(os.path.join(d, "whole.h5"))
    with open(os.path.join(d, "whole.h5"), "rb") as src, \
            open(os.path.join(d, "truncated.h5"), "wb") as dst:
        dst.write(src.read(size // 2))
    with h5py.File(os.path.join(d, "complex.h5"), "w") as f:
        f.create_dataset("volume", data=np.zeros((4, 4, 4), dtype=np.complex64))
    with h5py.File(os.path.join(d, "int64.h5"), "w") as f:
        f.create_dataset("volume", data=np.zeros((4, 4, 4), dtype=np.int64))
    with h5py.File(os.path.join(d, "strings.h5"), "w") as f:
        f.create_dataset("volume", data=np.array([[[b"ab"] * 3] * 3] * 3))
    write_bdv(d, index, name="bad_levels", bad_level=True)
    with h5py.File(os.path.join(d, "bdv_flat.h5"), "w") as f:  # a pyramid of one 2-D level
        f["s00/resolutions"] = np.array([[1, 1, 1]], dtype=np.float64)
        f["s00/subdivisions"] = np.array([[8, 8, 1]], dtype=np.int32)
        f["t00000/s00/0/cells"] = np.zeros((8, 8), dtype=np.int16)
    with open(os.path.join(d, "not_hdf5.h5"), "w") as f:
        f.write("plain text, not HDF5\n")


def write(d):
    os.makedirs(d, exist_ok=True)
    index = {}
    write_plain(d, index)
    write_ilastik(d, index)
    write_bdv(d, index)
    write_broken(d, index)
    with open(os.path.join(d, "index.json"), "w") as f:
        json.dump(index, f, indent=1)


def mean_2x2x2(level):
    """Round-half-up mean of each 2x2x2 block (zyx), the voxels present at odd edges."""
    padded = np.pad(level, [(0, n % 2) for n in level.shape])
    z, y, x = (n // 2 for n in padded.shape)
    s = padded.reshape(z, 2, y, 2, x, 2).sum(axis=(1, 3, 5), dtype=np.int64)
    per_axis = [np.array([2] * (n // 2) + [1] * (n % 2)) for n in level.shape]
    n = per_axis[0][:, None, None] * per_axis[1][None, :, None] * per_axis[2][None, None, :]
    return (2 * s + n) // (2 * n)


def check_bdv(xml_path, reference=None):
    root = ET.parse(xml_path).getroot()
    loader = root.find("SequenceDescription/ImageLoader")
    assert loader.get("format") == "bdv.hdf5", "ImageLoader format"
    h5 = os.path.join(os.path.dirname(xml_path), loader.find("hdf5").text)
    size = [int(v) for v in root.find("SequenceDescription/ViewSetups/ViewSetup/size").text.split()]
    with h5py.File(h5, "r") as f:
        resolutions = f["s00/resolutions"][...]
        subdivisions = f["s00/subdivisions"][...]
        assert resolutions.shape == subdivisions.shape and resolutions.shape[1] == 3
        levels = []
        for k in range(resolutions.shape[0]):
            cells = f[f"t00000/s00/{k}/cells"]
            assert cells.dtype == np.int16, f"level {k} is {cells.dtype}, not int16"
            assert cells.chunks == tuple(int(v) for v in reversed(subdivisions[k])), \
                f"level {k} chunks {cells.chunks} but subdivisions {subdivisions[k]}"
            expected = [-(-n // int(r)) for n, r in zip(size, resolutions[k])]
            assert list(reversed(cells.shape)) == expected, \
                f"level {k} is {cells.shape[::-1]}, resolutions say {expected}"
            levels.append(cells[...].view(np.uint16))
        assert list(reversed(levels[0].shape)) == size, "level 0 size"
        assert max(levels[-1].shape) <= 64, "the top level is larger than 64"
        for k in range(1, len(levels)):
            if not np.array_equal(levels[k], mean_2x2x2(levels[k - 1])):
                bad = np.argwhere(levels[k] != mean_2x2x2(levels[k - 1]))[0]
                raise AssertionError(f"level {k} voxel zyx {bad} is not the mean of level {k - 1}")
    if reference:
        ref = np.fromfile(reference, dtype="<u2").reshape(levels[0].shape)
        assert np.array_equal(levels[0], ref), "level 0 differs from the reference"
    print(f"ok {len(levels)} levels")


def main():
    if len(sys.argv) == 3 and sys.argv[1] == "write":
        write(sys.argv[2])
    elif len(sys.argv) in (3, 4) and sys.argv[1] == "check-bdv":
        try:
            check_bdv(*sys.argv[2:])
        except AssertionError as e:
            print(f"check-bdv: {e}")
            sys.exit(1)
    else:
        print(__doc__)
        sys.exit(2)


if __name__ == "__main__":
    main()
