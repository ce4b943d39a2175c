#!/usr/bin/env bash
# usage: train_reproducible.sh MJNAV WORKDIR: two identical training runs write byte-identical
# checkpoint.pt and log.csv, whatever OMP_NUM_THREADS says (--threads fixes torch's and OpenBLAS's
# thread counts and is part of the run's config).
set -euo pipefail
mjnav="$1"; work="$2"
rm -rf "$work"; mkdir -p "$work"; cd "$work"
"$mjnav" scenes generate --out scenes --count 3 --seed 1 --catalog primitives --rooms 3:3 >/dev/null 2>&1
"$mjnav" render scenes/house_0000 scenes/house_0001 scenes/house_0002 --out data --size 64 >/dev/null 2>&1
"$mjnav" split make data --train 2 --test 1 --targets-per-scene 2 --out split.json >/dev/null
train() {
  "$mjnav" train --data data --split split.json --preset cpu --epochs1 1 --epochs2 1 --optimizer adam \
    --threads 2 --seed 3 --out "$1" >/dev/null 2>&1
}
train a
train b
OMP_NUM_THREADS=1 train c
cmp a/checkpoint.pt b/checkpoint.pt
cmp a/checkpoint.pt c/checkpoint.pt
cmp a/log.csv c/log.csv
grep -q '"threads": 2' a/run.json
echo "ok: identical checkpoints and logs across runs and OMP_NUM_THREADS"
