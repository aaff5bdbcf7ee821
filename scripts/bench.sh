#!/usr/bin/env bash
# scripts/bench.sh NAME runs benchmark NAME (scripts/bench_NAME.sh); with no NAME, lists them.
# Every benchmark prints its headline figures as lines `figure NAME VALUE UNIT`.
set -euo pipefail
here="$(cd "$(dirname "$0")" && pwd)"
if [ $# -eq 0 ]; then
  echo "benchmarks (scripts/bench.sh NAME):"
  for f in "$here"/bench_*.sh; do
    name=$(basename "$f" .sh); name=${name#bench_}
    printf '  %-16s %s\n' "$name" "$(sed -n 2p "$f" | sed 's/^# *//')"
  done
  exit 0
fi
script="$here/bench_$1.sh"
[ -x "$script" ] || { echo "bench.sh: no benchmark '$1' (run scripts/bench.sh to list them)" >&2; exit 2; }
shift
bash "$here/setup.sh" >/dev/null
exec "$script" "$@"
