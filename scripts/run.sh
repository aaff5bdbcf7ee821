#!/usr/bin/env bash
# The main job: installs, builds, and starts volpaint on the bundled Colin27 MRI head.
# (Today it loads the head and reports it; the trainer and renderer issues make this the full job.)
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh
volume="${VOLPAINT_VOLUME:-/usr/share/mricron/templates/ch2.nii.gz}"
build/bin/volpaint-trainer --volume "$volume"
