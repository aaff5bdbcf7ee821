#!/usr/bin/env bash
# Every DICOM input pydicom ships as test data (Debian's python3-pydicom: each .dcm file, each
# file carrying DICOM's "DICM" mark, each folder of the DICOMDIR tests as a series) opened by the
# trainer (--print-volume) and by the renderer (--band 0 1 --print-shader: its loading path and a
# scene for any channel count, without GL): each loads (status 0, the summary names it) or is
# refused naming it (status 1), never a signal or a hang. Some must load (plain, big-endian, RLE,
# JPEG, JPEG 2000, JPEG-LS, 12-bit JPEG, deflated) and the ones GDCM fails an assertion on must be
# refused as unsupported DICOM, the 1-bit one as 1-bit. Prints PASS (counts, seconds) or SKIP.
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

# open PROGRAM INPUT LOG: runs one program on one input; prints "loaded", "refused" or the failure.
open() {
  local status
  if [ "$1" = trainer ]; then
    timeout 60 build/bin/volpaint-trainer --print-volume --volume "$2" >"$3" 2>&1
  else
    timeout 60 build/bin/volpaint-renderer --volume "$2" --band 0 1 --print-shader >"$3" 2>&1
  fi
  status=$?
  case $status in
    0) echo loaded ;;
    1) if grep -qF "$2" "$3"; then echo refused; else echo "refused without naming it: $(tail -1 "$3")"; fi ;;
    124) echo "hung (killed after 60 s)" ;;
    *) echo "status $status$( [ $status -gt 128 ] && echo " (signal $((status - 128)))"): $(tail -1 "$3")" ;;
  esac
}
# check INPUT: one line "INPUT: trainer RESULT, renderer RESULT"; the trainer's log kept by name.
check() {
  local relative=${1#"$files"/}
  local log=$out/trainer_${relative//\//_}.log
  echo "$1: trainer $(open trainer "$1" "$log"), renderer $(open renderer "$1" "$log.renderer")"
}
export -f open check
export out files

start=$(date +%s.%N)
printf '%s\0' "${inputs[@]}" | xargs -0 -n 1 -P "$(nproc)" bash -c 'check "$0"' | sort >"$out/results.txt"
seconds=$(echo "$(date +%s.%N) - $start" | bc)
[ "$(wc -l <"$out/results.txt")" -eq "${#inputs[@]}" ] || fail "$(wc -l <"$out/results.txt") results for ${#inputs[@]} inputs"
loaded=0 refused=0
while IFS= read -r line; do
  input=${line%%: trainer *}
  trainer=${line#*: trainer }; trainer=${trainer%%, renderer *}
  renderer=${line##*, renderer }
  [[ "$trainer" == loaded || "$trainer" == refused ]] || fail "volpaint-trainer on $input: $trainer"
  [[ "$renderer" == loaded || "$renderer" == refused ]] || fail "volpaint-renderer on $input: $renderer"
  [ "$trainer" = "$renderer" ] || fail "$input: the trainer $trainer it, the renderer $renderer it"
  if [ "$trainer" = loaded ]; then loaded=$((loaded + 1)); else refused=$((refused + 1)); fi
done <"$out/results.txt"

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
