#!/usr/bin/env bash
# Adjusts objects under their selected template (wbgrasp adjust OBJECT.json: selection, adaptation
# and adjustment), JOBS at a time, each in its own process under a time limit, and prints one line
# per object (verdict, failing keyframe and reason, wall seconds) and the count of feasible ones.
# Every object's adjusted sequence, --json report and stderr go to OUT_DIR.
# Usage: scripts/adjust-objects.sh OUT_DIR OBJECT.json...
#   env: TOOL (build/bin/wbgrasp), JOBS (2), TIME_LIMIT (s per object, 1800), ARGS (extra adjust
#   arguments, e.g. "--force high"), TRACE (1: also write each object's control-step trace,
#   OUT_DIR/NAME.trace.jsonl)
# The 35 example and training objects of issue 14's count:
#   scripts/adjust-objects.sh /tmp/adjust35 examples/data/objects/{examples,training}/*.json
set -euo pipefail
[[ $# -ge 2 ]] || { echo "usage: $0 OUT_DIR OBJECT.json..." >&2; exit 2; }
out=$1
shift
mkdir -p "$out"
export TOOL=${TOOL:-build/bin/wbgrasp} TIME_LIMIT=${TIME_LIMIT:-1800} ARGS=${ARGS:-} TRACE=${TRACE:-} out
printf '%s\n' "$@" | xargs -P "${JOBS:-2}" -I{} bash -c '
  f={}
  n=$(basename "$f" .json)
  t0=$(date +%s)
  trace=()
  [[ -n $TRACE ]] && trace=(--trace "$out/$n.trace.jsonl")
  set +e
  # shellcheck disable=SC2086
  timeout "$TIME_LIMIT" "$TOOL" adjust "$f" --out "$out/$n.adjusted.json" --json "${trace[@]}" $ARGS > "$out/$n.json" 2> "$out/$n.err"
  rc=$?
  set -e
  s=$(( $(date +%s) - t0 ))
  case $rc in
    0) v=feasible ;;
    1) v="infeasible: $(tail -1 "$out/$n.err")" ;;
    124) v="timed out after $TIME_LIMIT s" ;;
    *) v="exit $rc: $(tail -1 "$out/$n.err")" ;;
  esac
  printf "%-22s %5s s  %s\n" "$n" "$s" "$v"' | tee "$out/summary.txt"
echo "feasible: $(grep -c ' feasible$' "$out/summary.txt" || true) of $#" | tee -a "$out/summary.txt"
