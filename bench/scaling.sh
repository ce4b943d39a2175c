#!/usr/bin/env bash
# Scale-out figures of docs/SCALING.md on this machine: each step once as one process and once
# split in two (two shards side by side, or two ranks), the ratio against the single process
# measured in the same run; last the tiny study in one process and in two shards.
# usage: bench/scaling.sh MJNAV WORK_DIR [HOUSES]
set -euo pipefail
mjnav=$(realpath "$1"); work=$2; houses=${3:-8}
tiny=$(realpath "$(dirname "$0")/../studies/tiny.json")
rm -rf "$work"; mkdir -p "$work"; cd "$work"
now() { date +%s.%N; }
ratio() { python3 -c "import sys; a, b = map(float, sys.argv[1:]); print(f'{a:.1f} s vs {b:.1f} s: {a / b:.2f}x')" "$1" "$2"; }
unset SLURM_ARRAY_TASK_ID RANK WORLD_SIZE

# The same houses once, untimed: the model cache then holds every model both timed runs load.
"$mjnav" scenes generate --count "$houses" --seed 0 --out warm >/dev/null 2>&1
t0=$(now); "$mjnav" scenes generate --count "$houses" --seed 0 --out one >/dev/null 2>&1; t1=$(now)
"$mjnav" scenes generate --count "$houses" --seed 0 --out two --shard 0/2 >/dev/null 2>&1 &
"$mjnav" scenes generate --count "$houses" --seed 0 --out two --shard 1/2 >/dev/null 2>&1; wait; t2=$(now)
diff -r one two >/dev/null && same=same || same=DIFFERENT
echo "generate $houses houses: one process vs 2 shards: $(ratio "$(echo "$t1 - $t0" | bc)" "$(echo "$t2 - $t1" | bc)") ($same bytes)"

t0=$(now); "$mjnav" render one/*/ --out data1 --size 64 --jobs 1 >/dev/null 2>&1; t1=$(now)
"$mjnav" render one/*/ --out data2 --size 64 --jobs 2 >/dev/null 2>&1; t2=$(now)
"$mjnav" render one/*/ --out datas --size 64 --jobs 1 --shard 0/2 >/dev/null 2>&1 &
"$mjnav" render one/*/ --out datas --size 64 --jobs 1 --shard 1/2 >/dev/null 2>&1; wait; t3=$(now)
diff -r data1 datas >/dev/null && same=same || same=DIFFERENT
views=0
for f in data1/*.h5; do
  views=$((views + $("$mjnav" dataset info "$f" --json | python3 -c "import json, sys; print(json.load(sys.stdin)['states'])")))
done
echo "render $houses houses ($views views, 64x64): 1 thread vs 2 shards of 1 thread: $(ratio "$(echo "$t1 - $t0" | bc)" "$(echo "$t3 - $t2" | bc)") ($same bytes); 1 process of 2 threads: $(echo "$t2 - $t1" | bc) s"

"$mjnav" split make data1 --train $((houses - 2)) --test 2 --targets-per-scene 15 --seed 0 --out split.json >/dev/null
"$mjnav" train --data data1 --split split.json --preset cpu --optimizer adam --epochs1 1 --epochs2 0 \
  --stage1-samples 2000 --seed 0 --out stage1 >/dev/null 2>&1
train() { "$mjnav" train --data data1 --split split.json --preset cpu --encoder stage1 --epochs2 2 --optimizer sgd \
  --lr2 0.01 --seed 0 "$@" 2>/dev/null | grep -o "[0-9]* samples/s" | tail -1; }
echo "train stage 2, 1 rank x 2 threads: $(train --threads 2 --out r1t2)"
echo "train stage 2, 1 rank x 1 thread:  $(train --threads 1 --out r1t1)"
port=$((20000 + RANDOM % 20000))
RANK=1 WORLD_SIZE=2 MASTER_ADDR=127.0.0.1 MASTER_PORT=$port train --threads 1 --out r2t1 >/dev/null &
echo "train stage 2, 2 ranks x 1 thread: $(RANK=0 WORLD_SIZE=2 MASTER_ADDR=127.0.0.1 MASTER_PORT=$port train --threads 1 --out r2t1)"
wait
port=$((port + 1))
RANK=1 WORLD_SIZE=2 MASTER_ADDR=127.0.0.1 MASTER_PORT=$port train --threads 1 --batch 512 --out r2b512 >/dev/null &
echo "train stage 2, --batch 512: 1 rank x 1 thread $(train --threads 1 --batch 512 --out r1b512), 2 ranks x 1 thread $(RANK=0 WORLD_SIZE=2 MASTER_ADDR=127.0.0.1 MASTER_PORT=$port train --threads 1 --batch 512 --out r2b512)"
wait

agents=(--agent random --agent oracle --agent neonav:r1t1)
t0=$(now); "$mjnav" bench --data data1 --split split.json "${agents[@]}" --tasks-per-group 200 --out b1 >/dev/null 2>&1; t1=$(now)
"$mjnav" bench --data data1 --split split.json "${agents[@]}" --tasks-per-group 200 --shard 0/2 --out bs0 >/dev/null 2>&1 &
"$mjnav" bench --data data1 --split split.json "${agents[@]}" --tasks-per-group 200 --shard 1/2 --out bs1 >/dev/null 2>&1; wait
t2=$(now); "$mjnav" bench merge bs0 bs1 --out bm >/dev/null; t3=$(now)
diff -r -x run_info.json b1 bm >/dev/null && same=same || same=DIFFERENT
echo "bench (3 agents, 200 tasks per group): one process vs 2 shards + merge: $(ratio "$(echo "$t1 - $t0" | bc)" "$(echo "$t3 - $t1" | bc)") (merge $(echo "$t3 - $t2" | bc) s; $same bytes)"

# A whole study (studies/tiny.json, 10 jobs) in one process, then in 2 shards sharing a folder.
cp "$tiny" tiny.json
t0=$(now); "$mjnav" study tiny.json --out study1 >/dev/null 2>&1; t1=$(now)
"$mjnav" study tiny.json --out study2 --shard 1/2 >/dev/null 2>&1 &
"$mjnav" study tiny.json --out study2 --shard 0/2 >/dev/null 2>&1; wait; t2=$(now)
cmp -s study1/tables.md study2/tables.md && cmp -s study1/summary.json study2/summary.json && same=same || same=DIFFERENT
echo "study tiny (10 jobs): one process vs 2 shards: $(ratio "$(echo "$t1 - $t0" | bc)" "$(echo "$t2 - $t1" | bc)") ($same tables.md and summary.json)"
