#!/usr/bin/env bash
# Adjusts every template on its own object (wbgrasp adjust, two at a time) and writes the feasible
# ones to examples/data/adjusted/ (the re-check test tests/simbody/adjusted_recheck_test.cpp reads
# them), printing each template's verdict. Usage: scripts/adjust-templates.sh [path/to/wbgrasp]
set -euo pipefail
cd "$(dirname "$0")/.."
tool=${1:-build/bin/wbgrasp}
data=examples/data
mkdir -p "$data/adjusted"
export tool data
ls "$data"/templates/*.sequence.json | xargs -P 2 -I{} bash -c '
  t=$(basename {} .sequence.json)
  if "$tool" adjust {} --object "$data/objects/templates/$t.json" --out "$data/adjusted/$t.adjusted.json" \
       > /dev/null 2> "/tmp/adjust-$t.err"; then
    echo "$t: feasible"
  else
    echo "$t: infeasible: $(tail -1 /tmp/adjust-$t.err)"
  fi'
