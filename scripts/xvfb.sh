# Sourced by the scripts that drive the trainer window: starts a virtual X server on a display
# number it picks itself (-displayfd), so two runs, or a real X server, never collide.
# XVFB_SCREEN (default 1280x800x24) sets the screen. -noreset: X resources set with xrdb (Xft.dpi,
# the HiDPI scale GLFW reads) outlive the xrdb client.
# start_xvfb LOG: sets DISPLAY and xvfb (its pid); returns 1 when Xvfb does not come up in 10 s.
start_xvfb() {
  local number_file
  number_file=$(mktemp)
  Xvfb -displayfd 3 -screen 0 "${XVFB_SCREEN:-1280x800x24}" -nolisten tcp -noreset 3>"$number_file" >"$1" 2>&1 &
  xvfb=$!
  for _ in $(seq 100); do
    if [ -s "$number_file" ]; then
      DISPLAY=:$(tr -d '[:space:]' <"$number_file")
      export DISPLAY
      rm -f "$number_file"
      return 0
    fi
    kill -0 "$xvfb" 2>/dev/null || break
    sleep 0.1
  done
  rm -f "$number_file"
  return 1
}

# skip_without NAME TOOL...: ends the test NAME with "SKIP NAME: TOOL is not installed" (exit
# status 0) at the first TOOL not on PATH. The window tests skip rather than fail without them.
skip_without() {
  local name=$1 tool
  shift
  for tool in "$@"; do
    command -v "$tool" >/dev/null || { echo "SKIP $name: $tool is not installed"; exit 0; }
  done
}

# find_window NAME SECONDS: prints the id of the first window whose name matches NAME, waiting up
# to SECONDS. Each try is one pass of xdotool search, retried: a window closing while xdotool walks
# the tree makes that pass die on X's BadWindow (as `search --sync` then does, for good).
find_window() {
  local id _
  for _ in $(seq $(($2 * 4))); do
    id=$(xdotool search --name "$1" 2>/dev/null | head -1)
    [ -n "$id" ] && { echo "$id"; return 0; }
    sleep 0.25
  done
  return 1
}

# wait_for_line LOG PATTERN SECONDS: returns 0 as soon as a line of LOG matches PATTERN (grep),
# 1 when none has after SECONDS.
wait_for_line() {
  for _ in $(seq $(($3 * 10))); do grep -q "$2" "$1" && return 0; sleep 0.1; done
  return 1
}

# fail MESSAGE...: ends the test named $name with "FAIL $name: MESSAGE" and exit status 1.
fail() { echo "FAIL $name: $*"; exit 1; }

# stop_watching PID...: the cleanup every window test traps on EXIT: kills the named pids
# (empty ones skipped) and Xvfb, and reaps them.
stop_watching() {
  local pid
  for pid in "$@" "${xvfb:-}"; do [ -n "$pid" ] && kill "$pid" 2>/dev/null; done
  wait 2>/dev/null
}
