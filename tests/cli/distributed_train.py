#!/usr/bin/env python3
"""Data-parallel training without a cluster: ranks started by hand with RANK, WORLD_SIZE,
MASTER_ADDR and MASTER_PORT on this machine (c10d ProcessGroupGloo over loopback).

- 2 ranks (each half of --batch) end with the weights of 1 rank within float summation
  tolerance (1e-4 of each tensor's largest magnitude after 146 SGD steps), stage 2 of NeoNav from a frozen encoder;
  their log.csv agrees with the one-rank log to 4 significant digits.
- Stage 1 (batch norm over each rank's rows, as torch DDP) and TD-A3C train on 2 ranks, in step.
- A rank killed with SIGKILL mid-training: the other exits 1 with one line, promptly; --resume on
  both ranks continues from the last checkpoint and ends with the uninterrupted run's weights.
- The ranks' store listens on MASTER_ADDR's interface only (loopback here); hostile peers (4.5 GB
  announced, half a record, a wrong secret, silence) do not keep 2 ranks from training; a rank
  with another MJNAV_DIST_SECRET is refused naming the secret.
- Refused with one line, nothing written: an unreachable rank 0, mismatched world sizes,
  ranks with other flags, RANK past WORLD_SIZE, RANK without WORLD_SIZE, --resume with another
  number of ranks.

usage: distributed_train.py MJNAV OUT_DIR"""
import os
import shutil
import signal
import socket
import subprocess
import sys
import time

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from scaleout_fixtures import check_refused, fail, last_error, make_fixtures, mjnav_run, \
    weights_close  # noqa: E402


def free_port():
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


def rank_env(rank, world, port, addr="127.0.0.1"):
    env = {k: v for k, v in os.environ.items() if not k.startswith("SLURM_")}
    env.update(RANK=str(rank), WORLD_SIZE=str(world), MASTER_ADDR=addr, MASTER_PORT=str(port))
    return env


def start_ranks(mjnav, args, world, port=None, worlds=None, extra=None):
    """Starts `world` ranks of `mjnav args`; rank r gets extra[r] appended and world size worlds[r]."""
    port = port or free_port()
    procs = []
    for r in range(world):
        cmd = [mjnav] + args + (extra[r] if extra else [])
        procs.append(subprocess.Popen(cmd, env=rank_env(r, (worlds or [world] * world)[r], port),
                                      stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True))
    return procs


def finish(procs, timeout=300):
    out = []
    for p in procs:
        stdout, stderr = p.communicate(timeout=timeout)
        out.append((p.returncode, stdout, stderr))
    return out


def all_ok(results, what):
    for r, (code, stdout, stderr) in enumerate(results):
        if code != 0:
            fail(f"{what}: rank {r} exit {code}\n{stdout[-2000:]}\n{stderr[-2000:]}")
        if "warning" in stderr and "differ" in stderr:
            fail(f"{what}: rank {r} saw the ranks' weights drift apart: {stderr[-1000:]}")


def close_logs(a, b):
    rows_a = open(os.path.join(a, "log.csv")).read().splitlines()
    rows_b = open(os.path.join(b, "log.csv")).read().splitlines()
    if len(rows_a) != len(rows_b) or rows_a[0] != rows_b[0]:
        fail(f"{b}/log.csv has {len(rows_b)} rows, {a}/log.csv {len(rows_a)}")
    for ra, rb in zip(rows_a[1:], rows_b[1:]):
        for x, y in zip(ra.split(",")[3:8], rb.split(",")[3:8]):  # loss, recon, kl, ce, pixel
            if abs(float(x) - float(y)) > 1e-4 * max(1.0, abs(float(x))):
                fail(f"log rows differ beyond float tolerance: {ra} vs {rb}")


def listening(port):
    """The local addresses listening on `port` (IPv4 and IPv6), from /proc/net/tcp*."""
    found = []
    for table in ("/proc/net/tcp", "/proc/net/tcp6"):
        for line in open(table).read().splitlines()[1:]:
            local, state = line.split()[1], line.split()[3]
            host, hex_port = local.rsplit(":", 1)
            if state == "0A" and int(hex_port, 16) == port:
                found.append(host)
    return found


def check_store(mjnav, fx, W):
    """The ranks' store (issue 25): rank 0 listens on MASTER_ADDR's interface only; peers without
    the secret, announcing 4.5 GB or sending half a record neither join nor hold the ranks; a rank
    with another secret is refused by name."""
    port = free_port()
    run = W("store")
    rank0 = start_ranks(mjnav, fx.stage2_args(run, "--dist-timeout", "60"), 1, port=port, worlds=[2])[0]
    deadline = time.time() + 60
    while not listening(port) and time.time() < deadline and rank0.poll() is None:
        time.sleep(0.1)
    hosts = listening(port)
    if hosts != ["0100007F"]:
        fail(f"rank 0 with MASTER_ADDR=127.0.0.1 listens on {hosts}, expected loopback only (0100007F)")
    peers = []
    for payload in (b"\xff\xff\xff\xf0\x01", b"\x00\x00\x00\x20\x01abc", b"\x00\x00\x00\x06\x01\x00\x00\x00\x01x", b""):
        c = socket.create_connection(("127.0.0.1", port))
        c.sendall(payload)
        peers.append(c)
    env = rank_env(1, 2, port)
    rank1 = subprocess.Popen([mjnav] + fx.stage2_args(run, "--dist-timeout", "60"), env=env,
                             stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    all_ok(finish([rank0, rank1]), "2 ranks beside hostile peers of the store")
    for c in peers:
        c.close()
    print("ok: the store listens on 127.0.0.1 only; 4 hostile peers (4.5 GB announced, half a record, a wrong "
          "secret, silence) did not keep 2 ranks from training")
    bad = W("bad_secret")
    port = free_port()
    procs = start_ranks(mjnav, fx.stage2_args(bad, "--dist-timeout", "5"), 1, port=port, worlds=[2])
    other = dict(rank_env(1, 2, port), MJNAV_DIST_SECRET="another secret, long enough")
    procs.append(subprocess.Popen([mjnav] + fx.stage2_args(bad, "--dist-timeout", "5"), env=other,
                                  stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True))
    check_refused("other_secret", finish(procs), "refused this rank's secret", bad)


def main():
    mjnav, out = sys.argv[1:3]
    shutil.rmtree(out, ignore_errors=True)
    os.makedirs(out)
    fx = make_fixtures(mjnav, out)
    W = lambda *p: os.path.join(out, *p)  # noqa: E731

    # Equivalence: stage 2 on 1 and on 2 ranks, the same --batch.
    mjnav_run(mjnav, fx.stage2_args(W("one")))
    t0 = time.time()
    all_ok(finish(start_ranks(mjnav, fx.stage2_args(W("two")), 2)), "2 ranks")
    worst, name = weights_close(W("one", "checkpoint.pt"), W("two", "checkpoint.pt"))
    close_logs(W("one"), W("two"))
    for f in os.listdir(W("two")):
        if f not in os.listdir(W("one")):
            fail(f"the 2-rank run wrote {f}, which a 1-rank run does not")
    print(f"ok: 2 ranks equal 1 rank: largest relative weight difference {worst:.2g} ({name}), "
          f"logs agree; 2 ranks took {time.time() - t0:.1f} s")

    # Stage 1 (batch norm on each rank's rows) and an actor-critic baseline, on 2 ranks.
    all_ok(finish(start_ranks(mjnav, fx.train_args(W("stage1_two")), 2)), "stage 1 on 2 ranks")
    ac = ["train", "--agent", "td-a3c", "--data", fx.data, "--split", fx.split, "--schedule", "cpu", "--encoder",
          fx.run, "--bc-updates", "20", "--updates", "20", "--chunk", "10", "--seed", "0", "--threads", "1"]
    all_ok(finish(start_ranks(mjnav, ac + ["--out", W("td_a3c_two")], 2)), "TD-A3C on 2 ranks")
    for f in ("best.pt", "checkpoint.pt", "log.csv"):
        if not os.path.exists(W("td_a3c_two", f)):
            fail(f"TD-A3C on 2 ranks wrote no {f}")
    print("ok: stage 1 and TD-A3C train on 2 ranks with the ranks in step")

    # A rank killed mid-training; the other stops with one line; --resume on both continues.
    long = fx.stage2_args(W("killed"), "--dist-timeout", "30")
    long[long.index("--epochs2") + 1] = "6"
    ref = fx.stage2_args(W("straight"))
    ref[ref.index("--epochs2") + 1] = "6"
    all_ok(finish(start_ranks(mjnav, ref, 2)), "the uninterrupted 2-rank run")
    procs = start_ranks(mjnav, long, 2)
    deadline = time.time() + 120
    while time.time() < deadline and not os.path.exists(W("killed", "run.json")):
        time.sleep(0.05)
    time.sleep(0.3)
    if procs[1].poll() is not None:
        fail("rank 1 ended before it could be killed")
    procs[1].send_signal(signal.SIGKILL)
    t0 = time.time()
    code, _, stderr = finish([procs[0]], timeout=60)[0]
    waited = time.time() - t0
    procs[1].wait()
    if code != 1 or "lost contact with the other ranks" not in last_error(stderr):
        fail(f"rank 0 after rank 1's death: exit {code}: {stderr[-1500:]}")
    print(f"ok: rank 1 killed: rank 0 stopped after {waited:.1f} s: {last_error(stderr)}")
    resumed = finish(start_ranks(mjnav, long + ["--resume"], 2))
    all_ok(resumed, "--resume on 2 ranks")
    if "resuming from stage 2" not in resumed[0][1]:
        fail(f"rank 0 did not resume from the checkpoint:\n{resumed[0][1]}")
    worst, name = weights_close(W("straight", "checkpoint.pt"), W("killed", "checkpoint.pt"))
    print(f"ok: --resume continued from the last epoch and ends with the uninterrupted run's weights "
          f"(largest relative difference {worst:.2g})")

    # Refusals.
    bad = W("bad")
    port = free_port()  # nobody listens there
    p = subprocess.run([mjnav] + fx.stage2_args(bad, "--dist-timeout", "3"), env=rank_env(1, 2, port),
                       capture_output=True, text=True, timeout=60)
    check_refused("unreachable_rank_0", [(p.returncode, p.stdout, p.stderr)], "no rank 0 answered", bad)
    check_refused("world_sizes_differ",
                  finish(start_ranks(mjnav, fx.stage2_args(bad, "--dist-timeout", "5"), 2, worlds=[2, 3])),
                  "was started with a world size of", bad)
    check_refused("other_flags",
                  finish(start_ranks(mjnav, fx.stage2_args(bad, "--dist-timeout", "5"), 2,
                                     extra=[[], ["--batch", "32"]])),
                  "trains another configuration (batch: 64 here, 32 there)", bad)
    for name, env, pattern in [
            ("rank_past_world", rank_env(2, 2, port), "RANK=2: not a rank of WORLD_SIZE=2"),
            ("rank_without_world", {k: v for k, v in rank_env(0, 2, port).items() if k != "WORLD_SIZE"},
             "RANK is set without WORLD_SIZE"),
            ("bad_port", dict(rank_env(0, 2, port), MASTER_PORT="70000"), "MASTER_PORT=70000")]:
        p = subprocess.run([mjnav] + fx.stage2_args(bad), env=env, capture_output=True, text=True, timeout=60)
        check_refused(name, [(p.returncode, p.stdout, p.stderr)], pattern, bad)
    check_store(mjnav, fx, W)
    alone = {k: v for k, v in os.environ.items() if not k.startswith("SLURM_")}
    p = subprocess.run([mjnav] + long + ["--resume"], env=alone, capture_output=True, text=True, timeout=120)
    check_refused("resume_other_world", [(p.returncode, p.stdout, p.stderr)], "world_size", None)


if __name__ == "__main__":
    main()
