#!/usr/bin/env bash
# The main job, for now (the pipeline stages land in later issues):
#  1. the thesis's random test set of 5.6.2 (100 objects, seed 1), every object's model reported;
#  2. a demonstration (ch. 4): the palm-top template's stream replayed in the Simbody world and its
#     grasp sequence recorded (about 1-2 minutes), then the seven shipped template sequences shown;
#  3. selection and adaptation (ch. 5-6): for the five sample objects and the first ten random ones,
#     the ranked templates, then the ranked candidates of the chosen template and the mapped
#     sequence of the best (written to $out/adapted/); and the coefficients relearned from the labels.
set -euo pipefail
out=${1:-build/demo}
tool=build/bin/wbgrasp
data=examples/data
rm -rf "$out/objects"
mkdir -p "$out"
"$tool" object random --count 100 --seed 1 --out "$out/objects"
"$tool" object info "$out"/objects/random-00{1,2,3}.json
"$tool" object info --json "$out"/objects/*.json > "$out/objects-info.json"
echo "demo: 100 random objects in $out/objects, their info in $out/objects-info.json"

"$tool" demo record "$data/templates/3-palm-top.stream.json" --object "$data/objects/templates/3-palm-top.json" \
  --out "$out/palm-top.sequence.json" --mesh-edge 0.003
for s in "$data"/templates/*.sequence.json; do "$tool" demo show "$s"; done
echo "demo: the palm-top demonstration recorded to $out/palm-top.sequence.json"

mkdir -p "$out/adapted"
for f in "$data"/objects/*.json "$out"/objects/random-00{1..9}.json "$out"/objects/random-010.json; do
  "$tool" select "$f"
  "$tool" adapt "$f" --top 5 --out "$out/adapted/$(basename "$f" .json).sequence.json"
done
"$tool" learn --out "$out/coefficients.json"
echo "demo: adapted sequences in $out/adapted, relearned coefficients in $out/coefficients.json"
