#!/usr/bin/env bash
# README Quick start (a): install what is missing, build in Release, run the main job: the
# probability of roll lock-in over fin count x cant (configs/studies/lock-in-probability.json ->
# results/lock-in-probability, summary.csv + plot.png), then the cone shock-angle map
# (results/default) and the paper's figures (results/paper).
set -euo pipefail
cd "$(dirname "$0")/.."
bash tools/setup.sh
bash tools/build.sh
# Fresh runs each time: the studies are small, and an edited study must not be refused.
echo "== Main job: P(lock-in) over fin count x cant -> results/lock-in-probability ==" >&2
rm -rf results/lock-in-probability
./build/spinfin study configs/studies/lock-in-probability.json --out results/lock-in-probability
./build/spinfin plot results/lock-in-probability
echo "== Cone shock-angle map: configs/studies/default.json -> results/default ==" >&2
rm -rf results/default
./build/spinfin study configs/studies/default.json --out results/default
./build/spinfin plot results/default
echo "== Paper figures (Kryvoruka & Ashurst 1974) -> results/paper ==" >&2
./build/spinfin report --out results/paper
echo "done: results/lock-in-probability/plot.png (P(lock-in) per design; summary.csv), results/default/, results/paper/*.png" >&2
