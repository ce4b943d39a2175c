#!/usr/bin/env python3
"""Full disk: every writer of mjnav on a small tmpfs.

usage: full_disk.py MJNAV WORK_DIR [--only SUBSTRING]

Builds the bad-input corpus's fixtures (tests/corpus/corpus.py), runs each writer once on the
normal disk for its reference output, then again with --out on a tmpfs that a filler file
leaves too little room for: 10%, 50% and 90% of the output's pages, so that the disk fills
early, midway and near the end. Each full-disk run must
  - exit non-zero (not by a signal) with one last line "mjnav: error: ... No space left on device" that names a
    file under the tmpfs;
  - leave no temporary, partial or staging file, and nothing that is not byte-identical to the
    reference output (complete files a resumable job keeps are fine; train may keep its log and
    the checkpoint of a finished epoch);
and after the filler is removed, rerunning the command (with --resume where the command has it,
else --force: what a failed run kept is not replaced without it) must succeed with the reference
output, byte for byte.
Needs root to mount the tmpfs; exits 77 (CTest: skipped) otherwise.
"""

import argparse
import hashlib
import os
import subprocess
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "corpus"))
import corpus  # noqa: E402  (the fixtures)

SKIP = 77
ENOSPC = "No space left on device"
FRACTIONS = (0.1, 0.5, 0.9)  # free space, of the reference output's size in pages
PAGE = 4096
FILLER = ".filler"  # at the tmpfs root; not part of the output

# name, arguments ({F}: fixtures, output under "out/"), the flag of the rerun (--resume, or
# --force to replace what the failed run kept), files a failed run may leave that differ from
# the reference (a log of finished epochs, an earlier checkpoint)
WRITERS = [
    ("generate", ["scenes", "generate", "--out", "out/scenes", "--count", "2", "--seed", "3",
                  "--catalog", "primitives", "--rooms", "3:3"], "--resume", ()),
    ("render", ["render", "{F}/scenes/house_0000", "{F}/scenes/house_0001", "--out", "out/data", "--size", "32"],
     "--resume", ()),
    ("import_avd", ["scenes", "import-avd", "{F}/avd/Home_001_1", "--out", "out/imported"], "--force", ()),
    ("export_avd", ["export", "{F}/data/house_0000.h5", "--format", "avd", "--out", "out/avd"], "--force", ()),
    ("export_thor", ["export", "{F}/data", "--format", "thor-h5", "--out", "out/thor"], "--force", ()),
    ("export_tasks", ["export-tasks", "{F}/bench/tasks.json", "--data", "{F}/data", "--split", "{F}/split.json",
                      "--out", "out/test.json.gz"], "--force", ()),
    ("split", ["split", "make", "{F}/data", "--train", "2", "--test", "1", "--targets-per-scene", "2",
               "--out", "out/split.json"], "--force", ()),
    ("train", ["train", "--data", "{F}/data", "--split", "{F}/split.json", "--preset", "cpu", "--epochs1", "1",
               "--epochs2", "2", "--optimizer", "adam", "--out", "out/run"], "--resume",
     ("run/log.csv", "run/checkpoint.pt", "run/run.json")),
    ("bench", ["bench", "--data", "{F}/data", "--split", "{F}/split.json", "--agent", "random", "--agent", "oracle",
               "--tasks-per-group", "3", "--out", "out/bench"], "--force",
     ("bench/run_info.json",)),  # records the run's wall time
    ("report", ["report", "{F}/bench", "--out", "out/report/report.md"], "--force", ()),
    ("report_html", ["report", "{F}/bench", "--out", "out/report/report.html"], "--force", ()),
    ("dataset_show", ["dataset", "show", "{F}/data/house_0000.h5", "--out", "out/sheet.png"], None, ()),
    ("scenes_map", ["scenes", "map", "{F}/scenes/house_0000", "--out", "out/map.png"], None, ()),
    ("scenes_import", ["scenes", "import", "{F}/room.obj", "--out", "out/room"], "--force", ()),
]


def listing(root):
    """Relative path -> sha1 of every file under root (but the filler)."""
    out = {}
    for base, _, files in os.walk(root):
        for f in files:
            if f == FILLER:
                continue
            p = os.path.join(base, f)
            with open(p, "rb") as fh:
                out[os.path.relpath(p, root)] = hashlib.sha1(fh.read()).hexdigest()
    return out


def pages(root):
    total = 0
    for base, _, files in os.walk(root):
        for f in files:
            total += -(-os.path.getsize(os.path.join(base, f)) // PAGE)
    return total


def run(mjnav, args, cwd, env):
    r = subprocess.run([mjnav] + args, cwd=cwd, capture_output=True, text=True, timeout=600, env=env)
    return r.returncode, [l for l in r.stderr.replace("\r", "\n").split("\n") if l.strip()]


def mount(point, size_bytes):
    os.makedirs(point, exist_ok=True)
    subprocess.run(["mount", "-t", "tmpfs", "-o", "size=%d" % size_bytes, "tmpfs", point], check=True)


def fill(point, leave_pages):
    """Fills the tmpfs at `point` but `leave_pages` pages."""
    st = os.statvfs(point)
    free = st.f_bavail * st.f_frsize // PAGE
    with open(os.path.join(point, FILLER), "wb") as f:
        f.write(b"\0" * (max(0, free - leave_pages) * PAGE))


def umount(point):
    subprocess.run(["umount", point], check=False, stderr=subprocess.DEVNULL)


def check_writer(mjnav, work, fix, env, name, args, resume, may_differ):
    args = [a.replace("{F}", fix) for a in args]
    ref_dir = os.path.join(work, "ref", name)
    subprocess.run(["rm", "-rf", ref_dir], check=True)
    os.makedirs(os.path.join(ref_dir, "out"))
    rc, err = run(mjnav, args, ref_dir, env)
    if rc != 0:
        return ["reference run failed: %s" % (err[-1] if err else rc)]
    ref = listing(os.path.join(ref_dir, "out"))
    need = pages(os.path.join(ref_dir, "out"))
    problems = []
    for fraction in FRACTIONS:
        case_dir = os.path.join(work, "disk", name)
        disk = os.path.join(case_dir, "out")
        umount(disk)
        subprocess.run(["rm", "-rf", case_dir], check=True)
        free = int(need * fraction)
        mount(disk, (need * 2 + 64) * PAGE)
        try:
            fill(disk, free)
            what = "%s with %d%% free (%d kB)" % (name, fraction * 100, free * PAGE // 1024)
            rc, err = run(mjnav, args, case_dir, env)
            print("    %s: exit %d: %s" % (what, rc, err[-1][:160] if err else ""), flush=True)
            if rc == 0:
                # It fitted (the output shrinks on a smaller disk only if something is missing).
                if listing(disk) != ref:
                    problems.append("%s: exit 0 but the output differs from the reference" % what)
                continue
            if rc < 0:
                problems.append("%s: killed by signal %d" % (what, -rc))
            last = err[-1] if err else ""
            if not last.startswith("mjnav: error:") or ENOSPC not in last or "out/" not in last:
                problems.append("%s: the last line is not 'mjnav: error: FILE: ... %s' naming a file in out/: %r"
                                % (what, ENOSPC, last[:300]))
            if sum(1 for l in err if l.startswith("mjnav: error:")) != 1:
                problems.append("%s: more than one error line: %r" % (what, err[-3:]))
            left = listing(disk)
            for rel, sha in sorted(left.items()):
                if any(t in os.path.basename(rel) for t in (".tmp", "partial", "staging")):
                    problems.append("%s: left the temporary file %s" % (what, rel))
                elif rel not in may_differ and ref.get(rel) != sha:
                    problems.append("%s: left %s, which is not the complete reference file" % (what, rel))
            os.remove(os.path.join(disk, FILLER))
            again = args + ([resume] if resume else [])
            rc, err = run(mjnav, again, case_dir, env)
            if rc != 0:
                problems.append("%s: the rerun after freeing space failed: %s" % (what, err[-1] if err else rc))
            else:
                got = listing(disk)
                diff = sorted(k for k in set(ref) | set(got)
                              if ref.get(k) != got.get(k) and not (k in may_differ and k in ref and k in got))
                if diff:
                    problems.append("%s: the rerun's output differs from the reference: %s" % (what, diff[:5]))
        finally:
            umount(disk)
    return problems


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("mjnav")
    parser.add_argument("work")
    parser.add_argument("--only", default="")
    a = parser.parse_args()
    if os.geteuid() != 0:
        print("full_disk: skipped: needs root to mount a tmpfs")
        return SKIP
    work = os.path.abspath(a.work)
    probe = os.path.join(work, "probe")
    try:
        mount(probe, 64 * PAGE)
    except (subprocess.CalledProcessError, OSError) as e:
        print("full_disk: skipped: cannot mount a tmpfs here (%s)" % e)
        return SKIP
    umount(probe)
    mjnav = os.path.abspath(a.mjnav)
    fix = os.path.join(work, "fixtures")
    corpus.FIX = fix
    corpus.build_fixtures(mjnav, fix)
    env = dict(os.environ, MJNAV_CACHE_DIR=os.path.join(work, "cache"))
    failed = 0
    for name, args, resume, may_differ in WRITERS:
        if a.only not in name:
            continue
        problems = check_writer(mjnav, work, fix, env, name, args, resume, may_differ)
        print("%-4s %s" % ("ok" if not problems else "FAIL", name), flush=True)
        for p in problems:
            print("    " + p, flush=True)
        failed += bool(problems)
    print("full_disk: %d writers failed" % failed)
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main())
