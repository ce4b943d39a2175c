#!/usr/bin/env python3
"""The registry of learned agents as the executable shows it: every agent `train --agent` takes
(its choices come from agent/agent_registry.h) is in train's and bench's --help, bench's list is
the same, and an unknown agent is refused by train and bench, never taken for another."""
import re
import subprocess
import sys

mjnav = sys.argv[1]


def run(*args):
    return subprocess.run([mjnav, *args], capture_output=True, text=True, timeout=60)


train = run("train", "--help")
assert train.returncode == 0, train.stderr
m = re.search(r"--agent TEXT:\{([^}]*)\}=neonav\s*\n\s*(.*)\n", train.stdout)
assert m, train.stdout
names = m.group(1).split(",")
train_text = m.group(2)
# NeoNav, NeoNav-Semantic and the paper's five actor-critic baselines at least.
for expected in ["neonav", "neonav-semantic", "td-a3c", "td-a3c-u", "gated-lstm-a3c", "i2a", "td-semantic"]:
    assert expected in names, (expected, names)
assert len(set(names)) == len(names), names
for name in names:
    assert re.search(r"(^|[ ,])" + re.escape(name) + r"([ ,(]|$)", train_text), (name, train_text)

bench = run("bench", "--help")
assert bench.returncode == 0, bench.stderr
k = re.search(r"with KIND (.*?) \(several runs = seeds\)", bench.stdout)
assert k, bench.stdout
kinds = re.split(r", | or ", k.group(1))
assert kinds == names, (kinds, names)

# Unknown agents: refused with a line naming them, not labelled as another agent.
r = run("train", "--agent", "my-agent", "--data", "d", "--split", "s.json", "--out", "o")
assert r.returncode != 0 and "my-agent" in r.stderr and "neonav" in r.stderr, r.stderr
r = run("bench", "--data", "d", "--split", "s.json", "--out", "o", "--agent", "my-agent:run")
assert r.returncode != 0 and "--agent my-agent:run: expected random, oracle" in r.stderr, r.stderr
print(f"agent_help: {len(names)} registered agents in train and bench --help; unknown agents refused")
