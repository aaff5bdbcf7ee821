#!/usr/bin/env bash
# Small hostile files (scripts/volumes/hostile_files.py) that claim, or inflate to, far more than
# they hold are refused by the trainer (headless) and the renderer with a message naming the file
# and the byte counts, a non-zero status, and bounded memory and time: peak RSS and CPU and wall
# seconds measured with GNU time. A 256^3 float MetaImage loads holding the volume about once.
# Measured: every refusal peaks at 50 MB (the renderer 74 MB) after 0.1 CPU seconds, where the
# readers used to inflate or allocate gigabytes for 17 to 50 s (docs/benchmarks.md, "Bounded
# reading"); the bounds below are those figures with headroom: 100 MB (renderer 150 MB), 1 CPU
# second, and a loose 15 s of wall time for a shared machine. Prints PASS or SKIP.
set -uo pipefail
cd "$(dirname "$0")/.."
name=bounded_reading
[ -x /usr/bin/time ] || { echo "SKIP $name: GNU time (/usr/bin/time) is not installed"; exit 0; }
trainer=build/bin/volpaint-trainer renderer=build/bin/volpaint-renderer
out=${VOLPAINT_TEST_OUT:-build/test-out}/$name
rm -rf "$out"; mkdir -p "$out"
fail() { echo "FAIL $name: $*"; exit 1; }
trap 'rm -f "$out/meta_256.mha"' EXIT  # the one large file (64 MiB)
python3 scripts/volumes/hostile_files.py "$out" --trailing-gib 1 --members 1500 --cap-members 40 \
  --meta 4 --meta 256 || fail "could not write the hostile files"

# run LABEL -- COMMAND...: runs it under GNU time; sets status, rss_mb, cpu_s, wall_s, text.
run() {
  local label=$1; shift 2
  /usr/bin/time -o "$out/$label.time" -f '%M %U %S %e' "$@" >"$out/$label.log" 2>&1
  status=$?
  read -r rss_kb user_s sys_s wall_s < <(tail -1 "$out/$label.time")
  rss_mb=$((rss_kb / 1024))
  cpu_s=$(awk "BEGIN { print $user_s + $sys_s }")
  text=$(cat "$out/$label.log")
  echo "  $label: status $status, peak ${rss_mb} MB, cpu ${cpu_s} s, wall ${wall_s} s"
}

# expect LABEL TEXT MAX_MB MAX_CPU_S MAX_WALL_S: the last run failed naming TEXT within the bounds.
expect() {
  [ "$status" -ne 0 ] || fail "$1: exit status 0: $text"
  [[ "$text" == *"$2"* ]] || fail "$1: no \"$2\" in: $text"
  [ "$rss_mb" -le "$3" ] || fail "$1: peak RSS $rss_mb MB over $3 MB"
  awk "BEGIN { exit !($cpu_s <= $4) }" || fail "$1: $cpu_s CPU seconds, over $4"
  awk "BEGIN { exit !($wall_s <= $5) }" || fail "$1: $wall_s s wall, over $5"
}

headless=("$trainer" --headless --volume)

# A 32^3 volume and 1 GiB of zeros in one gzip member (1 MB on disk): refused after its voxels.
trailing="trailing data: more than 1048576 bytes follow the 131072 bytes of voxel data"
run trailing -- "${headless[@]}" "$out/nifti_trailing.nii.gz"
expect trailing "nifti_trailing.nii.gz: $trailing" 100 1 15
run trailing_256mb -- "${headless[@]}" "$out/nifti_trailing.nii.gz" --max-memory-mb 256
expect trailing_256mb "$trailing" 100 1 15
# The same volume, then 1,500 gzip members of 1 MiB of zeros (1.6 MB on disk).
run members -- "${headless[@]}" "$out/nifti_members.nii.gz"
expect members "nifti_members.nii.gz: $trailing" 100 1 15
# 40 members of 64 MiB of zeros (2.6 MB on disk, 2.5 GiB inflated).
run cap -- "${headless[@]}" "$out/nifti_cap.nii.gz"
expect cap "nifti_cap.nii.gz: $trailing" 100 1 15
# 900 KB of gzip named as a session: refused by its first bytes, never inflated. Sessions are
# the window's: a display that cannot be opened gives window mode, which reads the session
# before any window opens, and ends when the error dialog cannot open either.
run session -- env DISPLAY=:unreachable "$trainer" --volume "$out/meta_4.mha" --session "$out/session.vps"
expect session "session.vps: not a volpaint session file (no VPSESS01 header)" 100 1 15
# 32 KB of NRRD claiming 800^3 doubles (4 GB): refused before a buffer is allocated.
run nrrd -- "${headless[@]}" "$out/nrrd_double.nrrd"
nrrd_text="nrrd_double.nrrd: truncated: the header declares 4096000000 bytes of raw voxel data, the file holds 32768 bytes"
expect nrrd "$nrrd_text" 100 1 15

if [ -x "$renderer" ]; then
  run renderer_trailing -- "$renderer" --offscreen --volume "$out/nifti_trailing.nii.gz"
  expect renderer_trailing "nifti_trailing.nii.gz: $trailing" 150 1 15
  run renderer_nrrd -- "$renderer" --offscreen --volume "$out/nrrd_double.nrrd"
  expect renderer_nrrd "$nrrd_text" 150 1 15
fi

# A float MetaImage holds its voxels about once (ITK read into the volume's own buffer, axes
# flipped in place): peak RSS over a 4^3 file's stays under 1.3 x the 64 MiB of voxels.
run meta_small -- "${headless[@]}" "$out/meta_4.mha"
small_mb=$rss_mb
run meta_256 -- "${headless[@]}" "$out/meta_256.mha"
[[ "$text" == *"256 x 256 x 256 voxels"* ]] || fail "meta_256: the volume did not load: $text"
extra=$((rss_mb - small_mb))
[ "$extra" -le $((64 * 13 / 10)) ] || fail "meta_256: $extra MB over the small file's peak, more than 1.3 x 64 MiB"
echo "PASS $name (meta 256^3: +$extra MB for 64 MiB of voxels)"
