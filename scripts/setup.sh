#!/usr/bin/env bash
# Installs the Debian packages volpaint needs (idempotent), then configures and builds.
# Usage: scripts/setup.sh [--no-build]
set -euo pipefail
cd "$(dirname "$0")/.."

# Why each package: GLFW/GL/OSMesa/GLM for the renderer (windowed and off-screen), Asio for the
# wire, nlohmann-json for SCENE messages and sidecars, CLI11 for the command lines, zlib for .nii.gz, GoogleTest and Google
# Benchmark for tests and figures, Dear ImGui for the trainer's window, mricron-data for the
# Colin27 MRI head (the bundled real data set), clang for the libFuzzer targets, Xvfb and xdotool
# so the trainer window is tested as a person uses it (scripts/trainer_window_test.sh), iproute2
# for the two-host test in network namespaces (scripts/two_host_test.sh), libxxhash for the
# volume hash (XXH64, part of the protocol) instead of a hand-kept copy of the algorithm, OpenSSL
# under Asio's SSL layer for trainers reachable from other machines (TLS, certificate fingerprints),
# libegl-dev for the EGL context (--context egl): GPU render nodes and machines without an X server;
# numpy, scipy, nibabel and scikit-learn for the corpus's stroke generator and its random-forest
# reference (scripts/bench_corpus.sh; Debian's python3, never the product); libdeflate for fast
# parallel gzip of exported volumes (a 512^3 probability in seconds, not a minute and a half);
# help2man for the man pages made from each program's --help at build time; ITK's image I/O
# (libinsighttoolkit5-dev: GDCM for DICOM, NRRD, MetaImage, NIfTI-2, Analyze, TIFF) behind one
# adapter; dcm2niix as the outside referee for DICOM geometry and pydicom to write the DICOM test
# series (tests/data/write_colin27_formats.py) and the odd inputs, its test files the DICOM corpus
# (scripts/dicom_corpus_test.sh); dcmtk's dcmdjpeg the outside referee for 12-bit JPEG; VTK's
# filters (libvtk9-dev) for the surface meshes of each material (--export-mesh: flying edges,
# smoothing, STL and OBJ) behind one adapter; GTK 3 (libgtk-3-dev) for the window's native file
# choosers, behind one adapter; DejaVu Sans (fonts-dejavu-core), the window's text, sharp at any
# UI scale; xrdb (x11-xserver-utils) and ImageMagick's import so the window test sets a HiDPI scale and photographs the open dialog;
# python3-xlib for the test's drag and drop (tests/gui/xdnd_drop.py speaks XDND); libtiff-dev so
# every page of a TIFF stack is checked before ITK reads it; GNU time (time) for the peak memory
# the tests of hostile files (scripts/bounded_reading_test.sh, scripts/limits_test.sh) and the
# benchmarks measure; libhdf5-dev (serial) for HDF5 volumes, ilastik exports and BigDataViewer
# pyramids behind one adapter (common/volume/hdf5_file.cpp), and h5py to write the HDF5 test files
# and check what volpaint writes (tests/data/write_hdf5_volumes.py).
packages=(
  build-essential cmake pkg-config
  libglfw3-dev libglm-dev libasio-dev nlohmann-json3-dev libcli11-dev
  libgl-dev libosmesa6-dev libegl-dev libimgui-dev
  zlib1g-dev libxxhash-dev libssl-dev libgtest-dev libbenchmark-dev
  mricron-data clang
  xvfb xdotool python3 iproute2
  python3-numpy python3-scipy python3-nibabel python3-sklearn
  libdeflate-dev help2man libinsighttoolkit5-dev dcm2niix python3-pydicom dcmtk libvtk9-dev
  libgtk-3-dev fonts-dejavu-core x11-xserver-utils imagemagick python3-xlib libtiff-dev time
  libhdf5-dev python3-h5py
)

missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if ((${#missing[@]})); then
  echo "setup: installing ${missing[*]}"
  sudo_cmd=()
  [ "$(id -u)" -eq 0 ] || sudo_cmd=(sudo)
  "${sudo_cmd[@]}" apt-get update -qq
  DEBIAN_FRONTEND=noninteractive "${sudo_cmd[@]}" apt-get install -y -qq --no-install-recommends "${missing[@]}"
fi

[ "${1:-}" = "--no-build" ] && exit 0
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release >/dev/null
cmake --build build -j"$(nproc)"
