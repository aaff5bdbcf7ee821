#!/usr/bin/env bash
# Painting on one machine, rendering on another: two network namespaces joined by a veth pair.
# The headless trainer serves on its veth address with a token, over TLS (the default for an
# address other machines reach); the off-screen renderer in the other namespace has no copy of the
# data set and fetches the volume over the protocol. Checks: images change while training
# proceeds (the renderer pins the fingerprint the trainer printed); the final image equals one
# rendered locally from the same weights; a renderer without the token is refused; one pinning
# another fingerprint, and one without TLS, are refused with the reason; the trainer killed and
# restarted mid-run keeps its certificate, the renderer (trusting it on first use) keeps running
# and picks up the new weights.
# Prints PASS, or SKIP where namespaces cannot be created (not root, no iproute2).
set -uo pipefail
cd "$(dirname "$0")/.."
name=two_host
command -v ip >/dev/null || { echo "SKIP $name: iproute2 (ip) is not installed"; exit 0; }
volume=/usr/share/mricron/templates/ch2.nii.gz
[ -f "$volume" ] || { echo "SKIP $name: $volume missing (scripts/setup.sh installs mricron-data)"; exit 0; }
tag=vp$$
ns_t=${tag}t ns_r=${tag}r
out=${VOLPAINT_TWO_HOST_OUT:-build/two-host}
rm -rf "$out"; mkdir -p "$out"
pids=()
cleanup() {
  for p in "${pids[@]}"; do kill "$p" 2>/dev/null; done
  wait 2>/dev/null
  ip netns del "$ns_t" 2>/dev/null; ip netns del "$ns_r" 2>/dev/null
}
trap cleanup EXIT
if ! ip netns add "$ns_t" 2>"$out/netns.err" || ! ip netns add "$ns_r" 2>>"$out/netns.err"; then
  echo "SKIP $name: cannot create network namespaces ($(head -1 "$out/netns.err"))"; exit 0
fi
# The project's own test hosts: 10.77.0.1 (trainer) and 10.77.0.2 (renderer), inside namespaces
# made here; no traffic leaves them.
ip link add "${tag}a" type veth peer name "${tag}b" &&
ip link set "${tag}a" netns "$ns_t" && ip link set "${tag}b" netns "$ns_r" &&
ip -n "$ns_t" addr add 10.77.0.1/24 dev "${tag}a" && ip -n "$ns_r" addr add 10.77.0.2/24 dev "${tag}b" &&
ip -n "$ns_t" link set "${tag}a" up && ip -n "$ns_r" link set "${tag}b" up &&
ip -n "$ns_t" link set lo up && ip -n "$ns_r" link set lo up ||
  { echo "SKIP $name: cannot set up the veth pair"; exit 0; }

fail() { echo "FAIL $name: $*"; exit 1; }
token=two-host-secret
# The trainer reads its token from a file, the renderer from the environment, the restart renderer
# from the flag: every way a token arrives is used.
token_file="$out/token"; echo "$token" >"$token_file"; chmod 600 "$token_file"
listen=10.77.0.1:47800
# Each side's own config folder, as on two machines: the trainer's identity, the renderer's
# trusted trainers. Nothing is written to this user's own.
export XDG_CONFIG_HOME="$out/config"
tls_dir="$out/trainer-tls"
start_trainer() {  # $1: log file, $2: training seconds
  ip netns exec "$ns_t" build/bin/volpaint-trainer --headless --volume "$volume" \
    --strokes scripts/strokes/colin27_brain.json --train-seconds "$2" --seed "$3" \
    --serve --listen "$listen" --token-file "$token_file" --tls-dir "$tls_dir" --serve-seconds 300 >"$1" 2>&1 &
  trainer=$!; pids+=($trainer)
}
fingerprint_in() {  # the fingerprint the trainer printed in log $1
  for _ in $(seq 300); do
    fp=$(grep -oE "certificate fingerprint SHA256(:[0-9A-F]{2}){32}" "$1" | grep -oE "SHA256.*")
    [ -n "$fp" ] && { echo "$fp"; return 0; }
    sleep 0.1
  done
  fail "the trainer printed no TLS fingerprint ($(tail -2 "$1"))"
}
render() {  # render in the renderer's namespace: no --volume, so the volume comes over the wire
  VOLPAINT_TOKEN="$token" ip netns exec "$ns_r" build/bin/volpaint-renderer --offscreen --connect "$listen" --wait 60 \
    --width 256 --height 256 --azimuth 40 --elevation 20 "$@"
}
wait_for_final() {
  for _ in $(seq 600); do grep -q "serving the final weights" "$1" && return 0; sleep 0.1; done
  fail "the trainer never finished training ($(tail -2 "$1"))"
}

# 1. Images change as training proceeds.
start_trainer "$out/trainer1.log" 6 1
fingerprint=$(fingerprint_in "$out/trainer1.log")
render --frames 6 --out "$out/during" --tls-fingerprint "$fingerprint" >"$out/during.log" 2>&1 ||
  fail "renderer failed: $(tail -3 "$out/during.log")"
distinct=$(md5sum "$out"/during_*.png | awk '{print $1}' | sort -u | wc -l)
[ "$distinct" -ge 2 ] || fail "the renderer's images did not change while training ($distinct distinct of 6)"

# 2. The final remote image equals the one rendered locally from the same weights.
wait_for_final "$out/trainer1.log"
render --frames 1 --out "$out/final_remote" --save-weights "$out/final.json" >"$out/final_remote.log" 2>&1 ||
  fail "final remote render failed: $(tail -3 "$out/final_remote.log")"
build/bin/volpaint-renderer --offscreen --volume "$volume" --weights "$out/final.json" --width 256 --height 256 \
  --azimuth 40 --elevation 20 --frames 1 --out "$out/final_local" >"$out/final_local.log" 2>&1 ||
  fail "local render failed: $(tail -3 "$out/final_local.log")"
cmp -s "$out/final_remote_0000.png" "$out/final_local_0000.png" ||
  fail "the remote image differs from the loopback one rendered from the same weights"

# 3. A renderer without the token is refused, with a reason.
if env -u VOLPAINT_TOKEN ip netns exec "$ns_r" build/bin/volpaint-renderer --offscreen --connect "$listen" --wait 5 --frames 1 \
    --out "$out/no_token" >"$out/no_token.log" 2>&1; then
  fail "a renderer without the token was served"
fi
grep -qi "token" "$out/no_token.log" || fail "the refusal does not name the token: $(tail -2 "$out/no_token.log")"

# 3b. A renderer pinning another fingerprint is refused, and says which it was shown.
wrong=$(echo "$fingerprint" | sed 's/.$/0/')
[ "$wrong" = "$fingerprint" ] && wrong=$(echo "$fingerprint" | sed 's/.$/1/')
if render --frames 1 --wait 5 --out "$out/wrong_fp" --tls-fingerprint "$wrong" >"$out/wrong_fp.log" 2>&1; then
  fail "a renderer pinning another fingerprint was served"
fi
grep -q "not the pinned $wrong" "$out/wrong_fp.log" && grep -q "the token was not sent" "$out/wrong_fp.log" ||
  fail "the wrong-fingerprint refusal does not say why: $(tail -2 "$out/wrong_fp.log")"
# 3c. And one without TLS is refused, with a hint, while the trainer logs the failed handshake.
if render --frames 1 --wait 5 --out "$out/plain" --tls off >"$out/plain.log" 2>&1; then
  fail "a renderer without TLS was served"
fi
grep -q "tls on" "$out/plain.log" || fail "the plain renderer was not told about TLS: $(tail -2 "$out/plain.log")"
grep -q "TLS handshake with 10.77.0.2" "$out/trainer1.log" || fail "the trainer did not log the plain peer"

# 4. Kill the trainer mid-run and restart it: the renderer keeps going and takes the new weights.
# The renderer runs until it shows them (or 60 s pass), however long the restart takes here.
# Started directly, not through render(): a backgrounded function is a subshell, and killing it
# would leave the renderer running. ip netns exec replaces itself with the program.
ip netns exec "$ns_r" build/bin/volpaint-renderer --offscreen --connect "$listen" --token "$token" \
  --wait 60 --width 256 --height 256 --frames 600 --out "$out/restart" >"$out/restart.log" 2>&1 &
renderer=$!; pids+=($renderer)
sleep 4
kill "$trainer"; wait "$trainer" 2>/dev/null
sleep 3
start_trainer "$out/trainer2.log" 4 2
[ "$(fingerprint_in "$out/trainer2.log")" = "$fingerprint" ] || fail "the restarted trainer changed its certificate"
last_before="" last_after=""
for _ in $(seq 600); do
  kill -0 "$renderer" 2>/dev/null || fail "the renderer died when the trainer went away: $(tail -3 "$out/restart.log")"
  last_before=$(grep -m1 -iE "reconnecting" "$out/restart.log" | grep -oE "weights v[0-9]+" | head -1)
  last_after=$(grep -E "connected" "$out/restart.log" | tail -1 | grep -oE "weights v[0-9]+")
  [ -n "$last_before" ] && [ -n "$last_after" ] && [ "$last_after" != "$last_before" ] && break
  sleep 0.1
done
kill "$renderer"; wait "$renderer" 2>/dev/null
grep -qiE "reconnecting|stale|connecting" "$out/restart.log" || fail "the renderer never reported the lost trainer"
[ -n "$last_after" ] && [ "$last_after" != "$last_before" ] ||
  fail "no new weights within 60 s of the restart (before: $last_before, after: $last_after)"
grep -q "on first use" "$out/final_remote.log" || fail "the unpinned renderer did not trust on first use: $(head -3 "$out/final_remote.log")"
echo "PASS $name (TLS; images in $out; ${last_before:-?} before the restart, $last_after after)"
