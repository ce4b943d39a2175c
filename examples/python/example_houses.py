"""What the examples share: where the data is (--data/--split, or two small houses generated and
rendered with the `mjnav` command into --work), and the mjnav package on sys.path."""
import argparse
import os
import shutil
import subprocess
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
BUILD_PYTHON = os.path.join(HERE, "..", "..", "build", "python")


def arguments(description, extra=None):
    """The examples' common flags, plus those `extra(parser)` adds; returns the parsed flags."""
    parser = argparse.ArgumentParser(description=description)
    parser.add_argument("--data", help="dataset folder (default: two small houses generated into --work)")
    parser.add_argument("--split", help="split.json (with --data)")
    parser.add_argument("--mjnav", default=shutil.which("mjnav") or os.path.join(HERE, "..", "..", "build", "bin", "mjnav"),
                        help="the mjnav executable (default: on PATH, else build/bin/mjnav)")
    parser.add_argument("--work", default="example_out", help="folder for generated houses and outputs")
    parser.add_argument("--seed", type=int, default=0, help="drives the tasks, the order and the agent")
    if extra:
        extra(parser)
    args = parser.parse_args()
    if bool(args.data) != bool(args.split):
        parser.error("--data and --split go together")
    return args


def import_mjnav():
    """The installed package, else the one in the build tree."""
    try:
        import mjnav
    except ImportError:
        sys.path.insert(0, BUILD_PYTHON)
        import mjnav
    return mjnav


def run(args, *command):
    """`mjnav COMMAND...`; stops with its error on failure."""
    r = subprocess.run([args.mjnav, *command], capture_output=True, text=True)
    if r.returncode != 0:
        sys.exit(f"mjnav {' '.join(command)}: {r.stderr.strip()}")
    return r.stdout


def data_and_split(args):
    """(data folder, split.json): the given ones, or two houses (16 x 16 views) made in --work
    (1 training house with 3 trained targets, 1 test house)."""
    if args.data:
        return args.data, args.split
    houses = os.path.join(args.work, "houses")
    if not os.path.exists(os.path.join(houses, "split.json")):
        shutil.rmtree(houses, ignore_errors=True)
        run(args, "scenes", "generate", "--out", f"{houses}/scenes", "--count", "2", "--seed", "5", "--catalog",
            "primitives", "--style", "flat")
        run(args, "render", f"{houses}/scenes", "--out", f"{houses}/data", "--size", "16", "--jobs", "2")
        run(args, "split", "make", f"{houses}/data", "--train", "1", "--test", "1", "--targets-per-scene", "3",
            "--seed", "0", "--out", f"{houses}/split.json")
    return f"{houses}/data", f"{houses}/split.json"
