#!/usr/bin/env bash
# Write the release CLI's result (and --sensitivity result) of every file of
# examples/ and tests/data/validation/ (and the benchmark cases, when written)
# to DIR, and compare them with those saved in BASE by the same script
# (scripts/compare-results.py). Usage: scripts/compare-to-saved.sh BASE DIR
set -euo pipefail
base=$1 out=$2
bin=${PKFLUTTER_BIN:-target/release/pkflutter}
mkdir -p "$out"
for f in examples/*.json tests/data/validation/*.json target/bench-cases/[abcd]-*.json; do
  [ -f "$f" ] || continue
  n=$(echo "$f" | tr / _)
  "$bin" --threads 1 "$f" > "$out/$n"
  case "$f" in target/*) ;; *) "$bin" --threads 1 --sensitivity "$f" > "$out/sens_$n" ;; esac
done
python3 scripts/compare-results.py "$base" "$out"
