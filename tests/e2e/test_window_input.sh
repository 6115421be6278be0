#!/usr/bin/env bash
# The editor in a real GLFW window under Xvfb, every frame made 400 ms slow
# (TEXSTITCH_SLOW_FRAME_MS), driven by xdotool with key taps of 100 ms: each tap is shorter than
# a frame, and each must still reach the editor (issue 12: a 100 ms Ctrl+I did nothing at
# 400-500 ms frames). Three Ctrl+D taps duplicate the selected stitch three times, a Ctrl+S tap
# saves: the saved project has five stitches. A Ctrl+Q tap then quits (nothing unsaved).
# Usage: test_window_input.sh TEXSTITCH_EXE SAMPLE_DIR. Exit 77 (skipped) without Xvfb/xdotool.
set -u
exe=$1
sample=$2
if ! command -v Xvfb >/dev/null || ! command -v xdotool >/dev/null; then
  echo "skipped: needs Xvfb and xdotool"
  exit 77
fi
tmp=$(mktemp -d)
xpid=""
tpid=""
cleanup() {
  [ -n "$tpid" ] && kill "$tpid" 2>/dev/null
  [ -n "$xpid" ] && kill "$xpid" 2>/dev/null
  wait 2>/dev/null
  rm -rf "$tmp"
}
trap cleanup EXIT
fail() {
  echo "FAIL: $*"
  [ -f "$tmp/log" ] && sed 's/^/  texstitch: /' "$tmp/log"
  exit 1
}
cp -r "$sample" "$tmp/s"
# A display number nobody holds.
display=""
for d in $(seq 120 199); do
  if [ ! -e "/tmp/.X$d-lock" ] && [ ! -e "/tmp/.X11-unix/X$d" ]; then display=$d; break; fi
done
[ -n "$display" ] || fail "no free X display number"
Xvfb ":$display" -screen 0 1600x1000x24 -nolisten tcp >"$tmp/xvfb.log" 2>&1 &
xpid=$!
export DISPLAY=":$display"
for _ in $(seq 50); do xdotool getdisplaygeometry >/dev/null 2>&1 && break; sleep 0.1; done
xdotool getdisplaygeometry >/dev/null 2>&1 || fail "Xvfb did not start"

XDG_STATE_HOME="$tmp/state" TEXSTITCH_SLOW_FRAME_MS=400 "$exe" "$tmp/s/tattoo.json" >"$tmp/log" 2>&1 &
tpid=$!
wid=$(timeout 30 xdotool search --sync --name '^tattoo.json - texstitch$' | head -1)
[ -n "$wid" ] || fail "no editor window"
xdotool windowfocus --sync "$wid" 2>/dev/null || xdotool windowfocus "$wid"
sleep 1.2

tap() {  # tap MODIFIER KEY: both down, 100 ms, both up
  xdotool keydown "$1" keydown "$2"
  sleep 0.1
  xdotool keyup "$2" keyup "$1"
}
for _ in 1 2 3; do
  tap ctrl d
  sleep 0.7
done
tap ctrl s
# Frames may be slower still (a sanitizer build): give the save up to 15 s to land.
for _ in $(seq 75); do
  stitches=$(grep -c '"name"' "$tmp/s/tattoo.json")
  [ "$stitches" = 5 ] && break
  sleep 0.2
done
[ "$stitches" = 5 ] || fail "the saved project has $stitches stitches, not 5: a tap was lost"
tap ctrl q
for _ in $(seq 50); do kill -0 "$tpid" 2>/dev/null || break; sleep 0.1; done
kill -0 "$tpid" 2>/dev/null && fail "Ctrl+Q did not quit"
wait "$tpid"
code=$?
tpid=""
[ "$code" = 0 ] || fail "texstitch exited with $code"
echo "ok: 3 Ctrl+D taps, Ctrl+S and Ctrl+Q of 100 ms each reached the editor at 400 ms frames"
