#!/usr/bin/env bash
# Bounded reading: peak RSS and CPU seconds of the trainer on small hostile files and a 600^3 MetaImage.
# The files come from scripts/volumes/hostile_files.py (a 3 GiB-inflating .nii.gz of 3 MB, 1,500
# gzip members, an 11 MB file inflating to 10.6 GiB, a gzip named .vps, a NRRD claiming 4 GB of
# doubles). VOLPAINT_TRAINER=PATH measures another build of the trainer (e.g. an older one).
set -euo pipefail
cd "$(dirname "$0")/.."
trainer=${VOLPAINT_TRAINER:-build/bin/volpaint-trainer}
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
python3 scripts/volumes/hostile_files.py "$out" --trailing-gib 3 --members 1500 --cap-members 170 \
  --meta 4 --meta 600
# measure NAME COMMAND...: prints NAME's peak RSS (MB) and CPU seconds (user + system).
measure() {
  local name=$1; shift
  /usr/bin/time -o "$out/time" -f '%M %U %S %e' "$@" >"$out/log" 2>&1 || true
  read -r kb user sys wall < <(tail -1 "$out/time")
  echo "  $name: $(grep -v '^Command' "$out/log" | tail -1)"
  echo "figure ${name}_peak_mb $((kb / 1024)) MB"
  echo "figure ${name}_cpu_s $(awk "BEGIN { print $user + $sys }") s"
  echo "figure ${name}_wall_s $wall s"
}
measure nifti_trailing_3gib "$trainer" --headless --volume "$out/nifti_trailing.nii.gz"
measure nifti_trailing_3gib_256mb "$trainer" --headless --volume "$out/nifti_trailing.nii.gz" \
  --max-memory-mb 256
measure nifti_1500_members "$trainer" --headless --volume "$out/nifti_members.nii.gz"
measure nifti_11mb_cap "$trainer" --headless --volume "$out/nifti_cap.nii.gz" --max-memory-mb 1024
measure session_gzip "env" DISPLAY=:unreachable "$trainer" --volume "$out/meta_4.mha" \
  --session "$out/session.vps"
measure nrrd_4gb_claim "$trainer" --headless --volume "$out/nrrd_double.nrrd"
measure metaimage_600_float "$trainer" --headless --volume "$out/meta_600.mha"
