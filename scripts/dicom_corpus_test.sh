#!/usr/bin/env bash
# Every DICOM input pydicom ships as test data (Debian's python3-pydicom: each .dcm file, each
# file carrying DICOM's "DICM" mark, each folder of the DICOMDIR tests as a series) opened by the
# trainer (--print-volume) and by the renderer (--print-shader, its loading path without GL): each
# loads (status 0, the summary names it) or is refused naming it (status 1), never a signal or a
# hang. Some must load (plain, RLE, JPEG, JPEG 2000, JPEG-LS, 12-bit JPEG) and the ones GDCM fails
# an assertion on must be refused as unsupported. Prints PASS (with the counts and seconds) or SKIP.
set -uo pipefail
cd "$(dirname "$0")/.."
name=dicom_corpus
files=/usr/lib/python3/dist-packages/pydicom/data/test_files
[ -f "$files/CT_small.dcm" ] || { echo "SKIP $name: $files missing (scripts/setup.sh installs python3-pydicom)"; exit 0; }
fail() { echo "FAIL $name: $*"; exit 1; }
out=build/dicom-corpus-test
rm -rf "$out"; mkdir -p "$out"
has_dicom_mark() { [ "$(dd if="$1" bs=1 skip=128 count=4 2>/dev/null)" = DICM ]; }
inputs=()
while IFS= read -r f; do
  if [[ "$f" == *.dcm ]] || has_dicom_mark "$f"; then inputs+=("$f"); fi
done < <(find "$files" -type f | sort)
while IFS= read -r d; do
  [ -n "$(find "$d" -maxdepth 1 -type f -print -quit)" ] && inputs+=("$d")
done < <(find "$files/dicomdirtests" -type d | sort)

# open PROGRAM INPUT: runs one program on one input; prints "loaded", "refused" or the failure.
open() {
  local log=$out/run.log status
  if [ "$1" = trainer ]; then
    timeout 60 build/bin/volpaint-trainer --print-volume --volume "$2" >"$log" 2>&1
  else
    timeout 60 build/bin/volpaint-renderer --volume "$2" --print-shader >"$log" 2>&1
  fi
  status=$?
  case $status in
    0) echo loaded ;;
    1) if grep -qF "$2" "$log"; then echo refused; else echo "refused without naming it: $(tail -1 "$log")"; fi ;;
    124) echo "hung (killed after 60 s)" ;;
    *) echo "status $status$( [ $status -gt 128 ] && echo " (signal $((status - 128)))"): $(tail -1 "$log")" ;;
  esac
  [ "$1" = trainer ] && cp "$log" "$out/trainer_$(basename "$2").log"
}

start=$(date +%s.%N)
loaded=0 refused=0
for input in "${inputs[@]}"; do
  trainer=$(open trainer "$input")
  renderer=$(open renderer "$input")
  echo "$input: trainer $trainer, renderer $renderer" >>"$out/results.txt"
  [[ "$trainer" == loaded || "$trainer" == refused ]] || fail "volpaint-trainer on $input: $trainer"
  [[ "$renderer" == loaded || "$renderer" == refused ]] || fail "volpaint-renderer on $input: $renderer"
  [ "$trainer" = "$renderer" ] || fail "$input: the trainer $trainer it, the renderer $renderer it"
  if [ "$trainer" = loaded ]; then loaded=$((loaded + 1)); else refused=$((refused + 1)); fi
done
seconds=$(echo "$(date +%s.%N) - $start" | bc)

for must in CT_small MR_small MR_small_RLE MR_small_bigendian MR_small_implicit JPEG2000 \
  MR_small_jp2klossless MR_small_jpeg_ls_lossless JPEG-lossy JPGExtended SC_rgb_jpeg_dcmtk \
  SC_rgb_rle_16bit rtdose image_dfl; do
  grep -q "^$files/$must.dcm: trainer loaded" "$out/results.txt" || fail "$must.dcm did not load: $(grep "/$must.dcm:" "$out/results.txt")"
done
for dose in rtdose_1frame rtdose_expb_1frame rtdose_rle_1frame; do
  grep -q "unsupported DICOM: an RT Dose without NumberOfFrames" "$out/trainer_$dose.dcm.log" ||
    fail "$dose.dcm was not refused as unsupported: $(tail -1 "$out/trainer_$dose.dcm.log")"
done
grep -q "unsupported DICOM: 1-bit pixels" "$out/trainer_liver_1frame.dcm.log" ||
  fail "liver_1frame.dcm (1-bit) was not refused as 1-bit: $(tail -1 "$out/trainer_liver_1frame.dcm.log")"
echo "PASS $name (${#inputs[@]} inputs, each through trainer and renderer: $loaded load, $refused refused by name; ${seconds%.*} s; $out/results.txt)"
