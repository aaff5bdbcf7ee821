#!/usr/bin/env bash
# The corrective loop: Dice per round of a simulated user, errors vs suggestions.
# Every corpus task (scripts/strokes/corpus/, K10) starts from its strokes (3 s of training), then
# ROUNDS (5) rounds: the user paints up to 4 disks of radius 4 on each of 3 slices (one per axis),
# clipped to their true class, and training goes on warm for 1 s. Two users: "errors" paints the
# largest wrong regions of the slices (through the structure's bounding box) with the most wrong
# voxels; "suggestions" paints where the trainer suggests (p near 0.5, a second network disagreeing,
# far from paint, near the predicted material or its paint) and asks the ground truth only for the
# label. Ground truth masks: written from
# Debian's mricron-data (COLIN_DIR elsewhere) into build/corrective/masks by make_corpus_strokes.py.
# The trainer's training defaults (no position noise, position jitter 0.01); POSITION_NOISE=S adds
# position noise (more of it guards three painted slices against overfitting position, but holds
# the loop back). SEEDS="0 1 2" for more stroke seeds (default 0). Extra arguments go to the
# trainer.
# STROKES=drags: the drags corpus instead (scripts/strokes/drags/, the tester of each seed), and the
# error-following user drags along each wrong region instead of clicking a disk in it; figures
# corrective_drags_*.
# CSV: build/corrective/curve.csv (task, user, seed, round, Dice).
set -euo pipefail
cd "$(dirname "$0")/.."
cmake --build build -j2 --target volpaint-trainer >/dev/null
colin="${COLIN_DIR:-/usr/share/mricron/templates}"
python="${PYTHON:-/usr/bin/python3}"  # Debian's, which has python3-nibabel and scipy
out=build/corrective
rounds="${ROUNDS:-5}"
mkdir -p "$out/masks" "$out/logs"
[ -f "$out/masks/insula.nii.gz" ] ||
  "$python" scripts/strokes/make_corpus_strokes.py "$colin" --masks "$out/masks" >/dev/null
tasks="brain frontal temporal occipital thalamus caudate_putamen hippocampus insula"
users="errors suggestions" drag_flags=() prefix=corrective
[ "${STROKES:-disks}" = drags ] && users=errors drag_flags=(--round-drags) prefix=corrective_drags
strokes_of() {  # the task's stroke file for a seed
  if [ "${STROKES:-disks}" = drags ]; then ls scripts/strokes/drags/"$1"_*_seed"$2".json; else
    echo "scripts/strokes/corpus/${1}_K10_seed${2}.json"; fi
}
csv="$out/curve.csv"
echo "task,user,seed,round,dice" >"$csv"
for seed in ${SEEDS:-0}; do
  for task in $tasks; do
    for user in $users; do
      log="$out/logs/${task}_seed${seed}_${user}.log"
      ./build/bin/volpaint-trainer --headless --volume "$colin/ch2.nii.gz" \
        --strokes "$(strokes_of "$task" "$seed")" \
        --ground-truth "$out/masks/$task.nii.gz" --simulate-rounds "$rounds" "${drag_flags[@]}" \
        --simulate-user "$user" ${POSITION_NOISE:+--position-noise "$POSITION_NOISE"} "$@" >"$log" 2>&1 || { cat "$log" >&2; exit 1; }
      # "corrective round R (user): ... Dice D"
      sed -n 's/^corrective round \([0-9]*\) .* Dice \([0-9.]*\)$/\1 \2/p' "$log" |
        while read -r round dice; do echo "$task,$user,$seed,$round,$dice" >>"$csv"; done
    done
  done
done
# Per task and user: Dice per round (mean over seeds); the figures at the last round.
awk -F, -v last="$rounds" -v base="$prefix" 'NR > 1 {
    key = $1 "," $2; sum[key "," $4] += $5; n[key "," $4]++; seen[key] = 1
    if (!($1 in order)) { order[$1] = ++tasks; name[tasks] = $1 }
  }
  END {
    printf "%-16s %-11s", "task", "user"
    for (r = 0; r <= last; r++) printf " round%-2d", r
    printf "\n"
    for (t = 1; t <= tasks; t++)
      for (u = 1; u <= 2; u++) {
        user = u == 1 ? "errors" : "suggestions"; key = name[t] "," user
        if (!(key in seen)) continue
        printf "%-16s %-11s", name[t], user
        for (r = 0; r <= last; r++) printf " %7.4f", sum[key "," r] / n[key "," r]
        printf "\n"
        final = sum[key "," last] / n[key "," last]; total[user] += final
        prefix = user == "errors" ? base : base "_suggestions"
        figures = figures sprintf("figure %s_round%d_dice_%s %.4f dice\n", prefix, last, name[t], final)
      }
    printf "%s", figures
    printf "figure %s_round%d_dice_mean %.4f dice\n", base, last, total["errors"] / tasks
    if ("suggestions" in total)
      printf "figure %s_suggestions_round%d_dice_mean %.4f dice\n", base, last, total["suggestions"] / tasks
  }' "$csv"
