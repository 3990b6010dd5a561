#!/usr/bin/env bash
# `wbgrasp demo teleop` in a virtual X server, driven by synthetic key presses (CTest label gui).
#
#   tests/tool/demo_teleop_xvfb.sh WBGRASP_TOOL [OBJECT.json]
#
# Without OBJECT.json it writes its own: a 4 cm ball on the table (a sphere needs no contact mesh,
# so the world is built in a moment, under the sanitizers too).
#
# Runs itself again inside its own `xvfb-run` (so the X server's exit ends anything left on it),
# starts the tool, waits for its window "wbgrasp teleop", focuses it and types: 2 (the right
# arm), s s s (the right palm target down 3 cm), Shift+Down (toward the robot, 1 cm: Shift+arrow
# acts as the arrow, though Simbody sends it as the letter g), space (grasp),
# p (preshape l), q (end). Then checks: exit code 0, the stream file parses as a
# wbgrasp-demonstration-stream with at least 3 samples, the right palm's z target 3 cm below its
# start and its y 1 cm nearer, a sample with "grasp": true and one with "preshape": "l", the left
# arm only in the first sample, end_time > 0; and that no simbody-visualizer is left running on
# this display. Exit 0 pass, 1 fail, 77 skip (xvfb-run or xdotool missing).
set -u

tool=${1:?usage: demo_teleop_xvfb.sh WBGRASP_TOOL [OBJECT.json]}
object=${2:-}

if [[ -z "${WBGRASP_TELEOP_IN_XVFB:-}" ]]; then
  for c in xvfb-run xdotool; do
    if ! command -v "$c" >/dev/null 2>&1; then
      echo "SKIP: $c is not installed (scripts/install-deps.sh installs it)"
      exit 77
    fi
  done
  export WBGRASP_TELEOP_IN_XVFB=1
  exec xvfb-run -a -s "-screen 0 1280x1024x24" bash "$0" "$@"
fi

start=$(date +%s%N)
elapsed() { local ms=$((($(date +%s%N) - start) / 1000000)); printf "%d.%03d" $((ms / 1000)) $((ms % 1000)); }
work=$(mktemp -d "${TMPDIR:-/tmp}/wbgrasp_teleop_xvfb.XXXXXX")
app=""
fail() {
  echo "FAIL: $*"
  for f in out err; do
    [[ -s "$work/$f.txt" ]] && { echo "--- tool std$f:"; cat "$work/$f.txt"; }
  done
  [[ -s "$work/stream.json" ]] && { echo "--- stream:"; cat "$work/stream.json"; }
  exit 1
}
# simbody-visualizer processes on this test's display (found by name, ended by pid)
visualizers() {
  local d p
  for d in /proc/[0-9]*; do
    p=${d#/proc/}
    [[ "$(cat "$d/comm" 2>/dev/null)" == simbody-visual* ]] || continue
    tr '\0' '\n' <"$d/environ" 2>/dev/null | grep -qx "DISPLAY=$DISPLAY" && echo "$p"
  done
}
cleanup() {
  [[ -n "$app" ]] && kill -0 "$app" 2>/dev/null && kill "$app" 2>/dev/null
  for p in $(visualizers); do kill "$p" 2>/dev/null; done
  rm -rf "$work"
}
trap cleanup EXIT

echo "display $DISPLAY, scratch $work"
if [[ -z "$object" ]]; then
  object="$work/ball.json"
  echo '{"name": "ball", "primitives": [{"shape": "sphere", "radius": 0.04}], "pose": {"position": [0, 0.3]}}' >"$object"
fi
"$tool" demo teleop --object "$object" --out "$work/stream.json" --max-seconds 300 \
  >"$work/out.txt" 2>"$work/err.txt" &
app=$!

wid=$(timeout 60 xdotool search --sync --name '^wbgrasp teleop$' 2>/dev/null | head -1)
[[ -n "$wid" ]] || fail "no window titled 'wbgrasp teleop' within 60 s"
echo "window $wid after $(elapsed) s"
sleep 1  # let a few frames through before typing
focused=""
for _ in $(seq 1 10); do  # the window may be found before it is mapped
  if timeout 5 xdotool windowfocus --sync "$wid" 2>/dev/null; then focused=1; break; fi
  sleep 0.5
done
[[ -n "$focused" ]] || fail "could not focus the window"
xdotool key --delay 200 2 s s s shift+Down space p
sleep 0.5
xdotool key q

# the tool writes the stream and ends; give it 60 s
for _ in $(seq 1 600); do
  kill -0 "$app" 2>/dev/null || break
  sleep 0.1
done
if kill -0 "$app" 2>/dev/null; then
  fail "the tool did not end within 60 s of q"
fi
wait "$app"
rc=$?
app=""
[[ $rc -eq 0 ]] || fail "exit code $rc (0 expected)"
[[ -f "$work/stream.json" ]] || fail "no stream file written"

python3 - "$work/stream.json" <<'EOF' || fail "the stream is not what the keys asked for"
import json, sys
s = json.load(open(sys.argv[1]))
def check(ok, what):
    if not ok:
        print("check failed:", what)
        sys.exit(1)
check(s.get("format") == "wbgrasp-demonstration-stream", "format")
samples = s["samples"]
check(len(samples) >= 3, "at least 3 samples, got %d" % len(samples))
check(s["end_time"] > 0, "end_time > 0")
check(s["end_time"] >= samples[-1]["t"], "end_time at least the last sample's t")
ts = [x["t"] for x in samples]
check(ts == sorted(ts) and ts[0] == 0, "times start at 0 and never decrease")
first = samples[0]
check("left" in first and "right" in first, "the first sample holds both arms")
for side in ("left", "right"):
    for k in ("palm", "palm_rpy_deg", "elbow"):
        check(k in first[side], "first sample %s.%s" % (side, k))
check(all("left" not in x for x in samples[1:]), "the left arm is not touched after t = 0")
palms = [x["right"]["palm"] for x in samples if "right" in x and "palm" in x["right"]]
dz = palms[-1][2] - palms[0][2]
dy = palms[-1][1] - palms[0][1]
dx = palms[-1][0] - palms[0][0]
check(abs(dz + 0.03) < 1e-6, "right palm z down 3 cm, got %.6f m" % dz)
check(abs(dy + 0.01) < 1e-6, "right palm y down 1 cm, got %.6f m" % dy)
check(abs(dx) < 1e-9, "right palm x unchanged, got %.6f m" % dx)
check(any(x.get("right", {}).get("grasp") is True for x in samples), "a sample with right grasp true")
check(any(x.get("right", {}).get("preshape") == "l" for x in samples), "a sample with right preshape l")
print("stream ok: %d samples, end_time %.2f s" % (len(samples), s["end_time"]))
EOF

sleep 0.2
left=$(visualizers)
[[ -z "$left" ]] || fail "simbody-visualizer still running after the tool ended (pids $left)"
echo "--- tool stdout (last lines):"
tail -n 2 "$work/out.txt"
echo "PASS in $(elapsed) s"
exit 0
