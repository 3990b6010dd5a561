#!/usr/bin/env bash
# The main job, for now (the pipeline stages land in later issues): generate the thesis's random
# test set of 5.6.2 (100 objects, seed 1) and report every object's model.
set -euo pipefail
out=${1:-build/demo}
tool=build/bin/wbgrasp
rm -rf "$out/objects"
"$tool" object random --count 100 --seed 1 --out "$out/objects"
"$tool" object info "$out"/objects/random-00{1,2,3}.json
"$tool" object info --json "$out"/objects/*.json > "$out/objects-info.json"
echo "demo: 100 random objects in $out/objects, their info in $out/objects-info.json"
