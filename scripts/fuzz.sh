#!/usr/bin/env bash
# Builds the libFuzzer target (tests/fuzz: one for every file format, ASan and UBSan on) with clang
# in build/fuzz and runs it for each format for SECONDS (default 15) on a corpus seeded with the
# shipped files of that format. A crash, a hang (over 10 s on one input) or a sanitizer report stops that target and fails
# the script; its input is kept in build/fuzz/artifacts/ to become a test case.
#   scripts/fuzz.sh [SECONDS] [FORMAT...]   FORMAT: object stream sequence robot database labels
#                                           coefficients urdf (default: all)
set -euo pipefail
cd "$(dirname "$0")/.."
seconds=${1:-15}
shift || true
formats=("$@")
((${#formats[@]})) || formats=(object stream sequence robot database labels coefficients urdf)

scripts/install-deps.sh --fuzz
cmake -S . -B build/fuzz -DCMAKE_CXX_COMPILER=clang++ -DCMAKE_BUILD_TYPE=RelWithDebInfo -DWBGRASP_BUILD_FUZZERS=ON \
  -DWBGRASP_BUILD_TESTS=OFF -DWBGRASP_BUILD_EXAMPLES=OFF -DWBGRASP_BUILD_SIMBODY=OFF -DWBGRASP_INSTALL=OFF >/dev/null
cmake --build build/fuzz -j "${JOBS:-2}" --target fuzz_formats

data=examples/data
seeds() {
  case $1 in
    object) find "$data/objects" -name '*.json' ;;
    stream) find "$data/templates" -name '*.stream.json' ;;
    sequence) find "$data/templates" -name '*.sequence.json' ;;
    robot) echo "$data/robot/humanoid.json" ;;
    database) echo "$data/database.json" ;;
    labels) echo "$data/adaptation/labels.json" ;;
    coefficients) echo "$data/adaptation/coefficients.json" ;;
    urdf) echo "$data/robot/humanoid.urdf" ;;
  esac
}

mkdir -p build/fuzz/artifacts
failed=()
for f in "${formats[@]}"; do
  corpus=build/fuzz/corpus/$f
  mkdir -p "$corpus"
  seeds "$f" | while read -r s; do cp "$s" "$corpus/"; done
  echo "== fuzz_$f: $seconds s"
  if ! WBGRASP_FUZZ_FORMAT="$f" build/fuzz/bin/fuzz_formats -max_total_time="$seconds" -timeout=10 -rss_limit_mb=4096 -max_len=65536 \
    -artifact_prefix=build/fuzz/artifacts/"$f"- -print_final_stats=1 "$corpus" 2>build/fuzz/"$f".log; then
    failed+=("$f")
    tail -40 build/fuzz/"$f".log >&2
  fi
  grep -E "^#[0-9]+ *DONE|stat::number_of_executed_units|stat::average_exec_per_sec" build/fuzz/"$f".log || true
done
if ((${#failed[@]})); then
  echo "fuzz: ${failed[*]} failed; inputs in build/fuzz/artifacts/" >&2
  exit 1
fi
echo "fuzz: ${#formats[@]} targets, $seconds s each, no crash, hang or sanitizer report"
