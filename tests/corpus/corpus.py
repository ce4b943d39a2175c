#!/usr/bin/env python3
"""The bad-input corpus: every reader and command of mjnav fed inputs it must refuse.

usage: corpus.py MJNAV WORK_DIR [--only SUBSTRING] [--list] [--seeds DIR] [--jobs N]

Builds valid fixtures with mjnav itself (three primitive houses, their 64 px datasets, a split,
a tasks.json, a one-epoch NeoNav run, an AVD export), then writes each case's inputs into its
own folder WORK_DIR/cases/NAME by mutating copies of the fixtures (json, h5py, scipy.io, zipfile)
or from the small files below, and runs mjnav there. A bad case passes when mjnav
  - exits non-zero, by exit() and not by a signal, within 30 s;
  - prints exactly one line starting "mjnav: error:", as the last line of stderr, and that line
    names the file (and the field, where there is one) the case expects;
  - leaves the case folder exactly as it was (every file's bytes, every folder): no output, no
    temporary file, no input changed or deleted, nothing written outside --out.
A control case (valid input) passes when mjnav exits 0. An interrupt case is sent SIGINT or
SIGTERM while it works and passes when mjnav exits 130 or 143 (not killed by the signal), its last
line starts "mjnav: interrupted (SIGINT):" (or "stopped (SIGTERM):") and names what it expects,
and the case folder is as it was (no partial file, no empty output folder).

--seeds DIR writes the inputs of the reader cases (scene.json, navgraph.json, split.json,
tasks.json, AVD annotations.json, Sweet Home 3D .properties) and the valid fixtures into
DIR/<reader>/ as seeds for the libFuzzer targets (tests/fuzz/run_fuzzers.sh), without running mjnav
on them.
"""

import argparse
import concurrent.futures
import hashlib
import json
import os
import shutil
import signal
import stat
import struct
import subprocess
import sys
import tempfile
import threading
import time
import zipfile
import zlib

import h5py
import numpy as np
import scipy.io

TIMEOUT_S = 30
MAX_RSS_MB = 2048  # no case may take more memory than this (--max-rss-mb; the sanitizer build sets more)
ERROR_PREFIX = "mjnav: error:"


class Case:
    def __init__(self, name, args, expect=(), setup=None, control=False, interrupt=None):
        self.group = None         # the function that made it (set in main)
        self.name = name
        self.args = args          # mjnav arguments; "{W}" is the case folder
        self.expect = list(expect)  # substrings the error line must hold
        self.setup = setup        # fn(case_dir) that writes the inputs
        self.control = control
        self.interrupt = interrupt  # (signal, seconds after the start) for an interrupt case


CASES = []


def case(name, args, expect=(), setup=None, control=False, interrupt=None):
    name = name.replace("/", "_")  # a case is a folder
    assert all(c.name != name for c in CASES), name
    CASES.append(Case(name, args, expect, setup, control, interrupt))


# ---------------------------------------------------------------- fixtures

FIX = None  # the fixtures folder, set in main()
FIXTURES_DONE = "done.v8"
# A baseline run of a few updates (the fixture ac_run and its --resume cases).
AC_SHORT = ["--bc-updates", "2", "--updates", "2", "--chunk", "1", "--envs", "2"]  # a new name when the fixtures change, so old folders are rebuilt


def run_mjnav(mjnav, args, cwd):
    r = subprocess.run([mjnav] + args, cwd=cwd, capture_output=True, text=True)
    if r.returncode != 0:
        sys.exit("fixture failed: mjnav %s\n%s" % (" ".join(args), r.stderr[-2000:]))


def build_fixtures(mjnav, fix):
    if os.path.exists(os.path.join(fix, FIXTURES_DONE)):
        return
    shutil.rmtree(os.path.realpath(fix), ignore_errors=True)  # fix may be a link (./run.sh fuzz)
    os.makedirs(os.path.realpath(fix))
    run_mjnav(mjnav, ["scenes", "generate", "--out", "scenes", "--count", "3", "--seed", "1",
                      "--catalog", "primitives", "--rooms", "3:3"], fix)
    run_mjnav(mjnav, ["render"] + ["scenes/house_%04d" % k for k in range(3)] +
              ["--out", "data", "--size", "64"], fix)
    run_mjnav(mjnav, ["split", "make", "data", "--train", "2", "--test", "1",
                      "--targets-per-scene", "2", "--out", "split.json"], fix)
    run_mjnav(mjnav, ["bench", "--data", "data", "--split", "split.json", "--agent", "random",
                      "--tasks-per-group", "3", "--out", "bench"], fix)
    run_mjnav(mjnav, ["train", "--data", "data", "--split", "split.json", "--preset", "cpu",
                      "--epochs1", "1", "--epochs2", "1", "--optimizer", "adam", "--out", "run"], fix)
    run_mjnav(mjnav, ["train", "--agent", "td-a3c", "--data", "data", "--split", "split.json", "--encoder", "run",
                      "--schedule", "cpu"] + AC_SHORT + ["--out", "ac_run"], fix)
    for k in range(2):  # the two shards of one bench, for bench merge
        run_mjnav(mjnav, ["bench", "--data", "data", "--split", "split.json", "--agent", "random",
                          "--tasks-per-group", "3", "--shard", "%d/2" % k, "--out", "shard%d" % k], fix)
    run_mjnav(mjnav, ["export", "data/house_0000.h5", "--format", "avd", "--out", "avd"], fix)
    write(os.path.join(fix, "room.obj"), room_obj(4, 3))
    # A one-room scan, small enough (tens of kB of annotations) for the AVD fuzz target.
    run_mjnav(mjnav, ["scenes", "generate", "--out", "small", "--kind", "bathroom", "--seed", "1",
                      "--catalog", "primitives"], fix)
    run_mjnav(mjnav, ["render", "small/bathroom_0000", "--out", "small_data", "--size", "16"], fix)
    run_mjnav(mjnav, ["export", "small_data/bathroom_0000.h5", "--format", "avd", "--out", "avd_small"], fix)
    open(os.path.join(fix, FIXTURES_DONE), "w").close()


def copy(what, case_dir, as_name=None):
    src = os.path.join(FIX, what)
    dst = os.path.join(case_dir, as_name or os.path.basename(what))
    if os.path.isdir(src):
        shutil.copytree(src, dst)
    else:
        os.makedirs(os.path.dirname(dst), exist_ok=True)
        shutil.copyfile(src, dst)
    return dst


def write(path, content):
    os.makedirs(os.path.dirname(path) or ".", exist_ok=True)
    with open(path, "wb") as f:
        f.write(content.encode() if isinstance(content, str) else content)


# ---------------------------------------------------------------- small files

def room_obj(w, d, z=0.0):
    """A floor and four walls, as an OBJ."""
    v = ["v 0 0 %g" % z, "v %g 0 %g" % (w, z), "v %g %g %g" % (w, d, z), "v 0 %g %g" % (d, z)]
    f = ["f 1 2 3", "f 1 3 4"]
    base = 5
    for (x0, y0, x1, y1) in [(0, 0, w, 0), (w, 0, w, d), (w, d, 0, d), (0, d, 0, 0)]:
        v += ["v %g %g 0" % (x0, y0), "v %g %g 0" % (x1, y1), "v %g %g 2.5" % (x1, y1),
              "v %g %g 2.5" % (x0, y0)]
        f += ["f %d %d %d" % (base, base + 1, base + 2), "f %d %d %d" % (base, base + 2, base + 3)]
        base += 4
    return "\n".join(v + f) + "\n"


def box_obj(extra=""):
    return ("v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nv 0 0 1\nv 1 0 1\nv 1 1 1\nv 0 1 1\n" + extra +
            "f 1 2 3\nf 1 3 4\nf 5 6 7\nf 5 7 8\nf 1 2 6\nf 1 6 5\n")


def png_bytes(width, height, gray16=False):
    """A minimal PNG (8-bit RGB or 16-bit grey) of zeros, without PIL."""
    depth, colour, bpp = (16, 0, 2) if gray16 else (8, 2, 3)
    raw = b"".join(b"\x00" + b"\x00" * (width * bpp) for _ in range(height))

    def chunk(kind, data):
        return struct.pack(">I", len(data)) + kind + data + struct.pack(">I", zlib.crc32(kind + data))
    return (b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", struct.pack(">IIBBBBB", width, height, depth, colour, 0, 0, 0)) +
            chunk(b"IDAT", zlib.compress(raw)) + chunk(b"IEND", b""))


def sh3f(path, props, entries=None, raw_entries=None):
    """A Sweet Home 3D catalog archive with PluginFurnitureCatalog.properties."""
    with zipfile.ZipFile(path, "w") as z:
        if props is not None:
            z.writestr("PluginFurnitureCatalog.properties", props)
        for name, data in (entries if entries is not None else {"box.obj": box_obj()}).items():
            z.writestr(name, data)
        for info, data in raw_entries or []:
            z.writestr(info, data)


SH3F_OK = ("name#1=Dining table\ncategory#1=Kitchen\nmodel#1=box.obj\nwidth#1=120\ndepth#1=80\n"
           "height#1=75\ncreator#1=someone\nlicense=CC0\n")


def deep_json(depth):
    return "[" * depth + "]" * depth


# ---------------------------------------------------------------- mutations

def json_edit(rel, fn, also=()):
    """Setup: copy the fixture holding `rel` (and the fixtures `also`), then fn(parsed json)
    edits it (returns the new document or text, or None)."""
    def setup(w):
        for other in also:
            copy(other, w)
        top = rel.split("/")[0]
        copy(top, w)
        path = os.path.join(w, rel)
        with open(path) as f:
            doc = json.load(f)
        out = fn(doc)
        doc = doc if out is None else out
        with open(path, "w") as f:
            f.write(doc if isinstance(doc, str) else json.dumps(doc))
    return setup


def set_path(doc, path, value):
    """doc[path] = value, with path like 'objects.0.size.1'; '-' deletes the key."""
    keys = path.split(".")
    cur = doc
    for k in keys[:-1]:
        cur = cur[int(k)] if isinstance(cur, list) else cur[k]
    last = keys[-1]
    if value == "-":
        del cur[int(last) if isinstance(cur, list) else last]
    elif isinstance(cur, list):
        cur[int(last)] = value
    else:
        cur[last] = value


class Raw:
    """A JSON value written verbatim (1e400, NaN)."""
    def __init__(self, text):
        self.text = text


def json_field(rel, path, value):
    def fn(doc):
        if isinstance(value, Raw):
            set_path(doc, path, "__RAW__")
            return json.dumps(doc).replace('"__RAW__"', value.text)
        set_path(doc, path, value)
    return json_edit(rel, fn)


def text_file(rel, content, base=None):
    def setup(w):
        if base:
            copy(base, w)
        write(os.path.join(w, rel), content)
    return setup


def h5_edit(fn, name="d.h5", src="data/house_0000.h5"):
    def setup(w):
        path = copy(src, w, name)
        with h5py.File(path, "r+") as f:
            fn(f, w)
    return setup


def h5_replace(dataset, make):
    def fn(f, w):
        old = f[dataset][()]
        del f[dataset]
        f.create_dataset(dataset, data=make(old))
    return h5_edit(fn)


def h5_attr(name, value):
    def fn(f, w):
        f.attrs[name] = value
    return h5_edit(fn)


def avd_json(fn, name="annotations.json"):
    """Setup: a copy of the fixtures' scan as {W}/scan, with fn(parsed json) editing its file
    `name` (returns the new document or text, or None)."""
    def setup(w):
        copy("avd/Home_001_1", w, "scan")
        path = os.path.join(w, "scan", name)
        with open(path) as f:
            doc = json.load(f)
        doc = fn(doc) or doc
        with open(path, "w") as f:
            f.write(doc if isinstance(doc, str) else json.dumps(doc))
    return setup


def first_image(doc):
    """The first image's key in annotations.json ("NAME.jpg", as AVD writes it)."""
    return sorted(doc)[0]


def image_stem(key):
    return key[:-4] if key.endswith(".jpg") else key


def avd_mat(fn):
    def setup(w):
        copy("avd/Home_001_1", w, "scan")
        path = os.path.join(w, "scan", "image_structs.mat")
        m = scipy.io.loadmat(path)
        out = {"image_structs": m["image_structs"], "scale": m["scale"]}
        fn(out)
        scipy.io.savemat(path, out)
    return setup


def mat_field(field, value):
    def fn(m):
        s = m["image_structs"]
        s[0, 0][field] = value
    return fn


def checkpoint_meta(fn, run_name="run", file="checkpoint.pt"):
    """Setup: a fixture run with its checkpoint's meta JSON rewritten by fn(meta) -> text."""
    def setup(w):
        run = copy(run_name, w)
        path = os.path.join(run, file)
        with zipfile.ZipFile(path) as z:
            items = [(i, z.read(i.filename)) for i in z.infolist()]
        out = []
        for info, data in items:
            if info.filename.endswith("data.pkl"):
                data = replace_pickled_meta(data, fn)
            out.append((info, data))
        with zipfile.ZipFile(path, "w", zipfile.ZIP_STORED) as z:
            for info, data in out:
                z.writestr(info.filename, data)
    return setup


def replace_pickled_meta(pkl, fn):
    """Replaces the BINUNICODE string holding the meta JSON in a torch archive's data.pkl.
    Pickle memo references are by index, not offset, so one op can change length."""
    at = max(pkl.find(b"mjnav-neonav-checkpoint"), pkl.find(b"mjnav-agent-checkpoint"))
    assert at >= 0, "no meta in the checkpoint"
    op = pkl.rfind(b"X", 0, at)  # BINUNICODE: 'X' + uint32 length + utf-8
    while True:
        length = struct.unpack("<I", pkl[op + 1:op + 5])[0]
        if op + 5 <= at < op + 5 + length:
            break
        op = pkl.rfind(b"X", 0, op)
    text = pkl[op + 5:op + 5 + length].decode()
    new = fn(json.loads(text)).encode()
    return pkl[:op] + b"X" + struct.pack("<I", len(new)) + new + pkl[op + 5 + length:]


def meta_set(path, value):
    def fn(meta):
        if value == "-":
            set_path(meta, path, "-")
        else:
            set_path(meta, path, value)
        return json.dumps(meta)
    return fn


# ---------------------------------------------------------------- the cases

def cli_cases():
    gen = ["scenes", "generate", "--out", "{W}/out", "--catalog", "primitives", "--kind", "kitchen"]
    for flag, value in [("--cell", "0.6"), ("--cell", "nan"), ("--cell", "inf"), ("--cell", "-0.3"),
                        ("--views", "5"), ("--views", "0"), ("--count", "0"), ("--count", "-1"),
                        ("--count", "1e3"), ("--seed", "-1"), ("--seed", "1.5"),
                        ("--seed", "18446744073709551616"), ("--seed", "abc"), ("--rooms", "2:9"),
                        ("--rooms", "5:3"), ("--rooms", "x"), ("--kind", "castle"),
                        ("--agent-radius", "nan"), ("--agent-radius", "0"), ("--agent-radius", "5"),
                        ("--camera-height", "nan"), ("--camera-height", "-1"),
                        ("--triangle-budget", "5"), ("--triangle-budget", "4294967299"),
                        ("--catalog", "/nonexistent")]:
        case("flag_generate%s_%s" % (flag.replace("-", "_"), value), gen + [flag, value], [flag])
    render = ["render", "{W}/scenes/house_0000", "--out", "{W}/out"]
    for flag, value in [("--size", "0"), ("--size", "5000"), ("--size", "nan"), ("--jobs", "0"),
                        ("--jobs", "1000"), ("--compression", "10"), ("--compression", "-1"),
                        ("--lod", "nan"), ("--lod", "-1"), ("--lod", "inf"), ("--shard", "2/2"),
                        ("--shard", "1/0"), ("--shard", "a/b"), ("--modalities", "normals"),
                        ("--modalities", "")]:
        case("flag_render%s_%s" % (flag.replace("-", "_"), value or "empty"), render + [flag, value], [flag],
             setup=lambda w: copy("scenes", w))
    bench = ["bench", "--data", "{W}/data", "--split", "{W}/split.json", "--agent", "random",
             "--tasks-per-group", "3", "--out", "{W}/out"]
    def bench_inputs(w):
        copy("data", w)
        copy("split.json", w)
    for flag, value in [("--success-distance", "nan"), ("--success-distance", "inf"),
                        ("--success-distance", "-1"), ("--success-angle", "nan"),
                        ("--success-angle", "200"), ("--max-steps", "0"), ("--tasks-per-group", "0"),
                        ("--seed", "-1"), ("--stop", "maybe"), ("--suite", "nope"), ("--agent", "bogus"),
                        ("--semantic-steps", "-1"), ("--threshold-steps", "0"), ("--maps", "-1")]:
        case("flag_bench%s_%s" % (flag.replace("-", "_"), value), bench + [flag, value], [flag],
             setup=bench_inputs)
    case("flag_bench_agent_missing_run", bench + ["--agent", "neonav:{W}/nonexistent"],
         ["nonexistent"], setup=bench_inputs)
    train = ["train", "--data", "{W}/data", "--split", "{W}/split.json", "--preset", "cpu",
             "--epochs1", "1", "--epochs2", "1", "--out", "{W}/out"]
    for flag, value in [("--stage1-accuracy", "nan"), ("--stage1-accuracy", "1.5"), ("--lr1", "nan"),
                        ("--lr1", "0"), ("--lr2", "-1"), ("--lr2", "inf"), ("--batch", "0"),
                        ("--epochs1", "-3"), ("--threads", "0"), ("--seed", "-1"), ("--views", "13"),
                        ("--modality", "x"), ("--preset", "huge"), ("--optimizer", "x"),
                        ("--device", "tpu"), ("--stop-label", "x"), ("--prior", "x")]:
        case("flag_train%s_%s" % (flag.replace("-", "_"), value), train + [flag, value], [flag],
             setup=bench_inputs)
    for flag, value in [("--checker-precision", "1.5"), ("--checker-precision", "nan"), ("--checker-steps", "0"),
                        ("--act", "greedy")]:
        case("flag_train%s_%s" % (flag.replace("-", "_"), value), train + ["--goal-checker", flag, value], [flag],
             setup=bench_inputs)
    case("train_checker_steps_without_checker", train + ["--checker-steps", "10"],
         ["--checker-steps: give --goal-checker too"], setup=bench_inputs)
    case("train_start_from_missing", train + ["--start-from", "{W}/nonexistent"],
         ["--start-from", "nonexistent: no checkpoint.pt"], setup=bench_inputs)
    case("train_start_from_other_config", train + ["--start-from", "{W}/run", "--views", "1"],
         ["--start-from", "model config field views"], setup=lambda w: (bench_inputs(w), copy("run", w)))
    probe = ["probe-stop", "--data", "{W}/data", "--split", "{W}/split.json", "--agent", "neonav:{W}/run"]
    def probe_inputs(w):
        bench_inputs(w)
        copy("run", w)
    for flag, value in [("--targets", "all"), ("--per-scene", "0"), ("--max-actions", "-1"),
                        ("--goal-heading", "loose"), ("--seed", "-1")]:
        case("flag_probe%s_%s" % (flag.replace("-", "_"), value), probe + [flag, value], [flag], setup=probe_inputs)
    case("probe_agent_without_run", probe[:-1] + ["neonav"], ["--agent neonav", "KIND:RUN_DIR"], setup=probe_inputs)
    case("probe_agent_unknown_kind", probe[:-1] + ["bogus:{W}/run"], ["--agent bogus", "expected neonav, feature-distance"],
         setup=probe_inputs)
    case("probe_agent_missing_run", probe[:-1] + ["neonav:{W}/nonexistent"], ["nonexistent: no checkpoint.pt"],
         setup=probe_inputs)
    case("probe_out_exists", probe + ["--out", "{W}/split.json"], ["split.json", "--force"], setup=probe_inputs)
    split = ["split", "make", "{W}/data", "--out", "{W}/out/split.json"]
    for flag, value in [("--train", "-1"), ("--test", "-1"), ("--targets-per-scene", "0"),
                        ("--seed", "-5"), ("--train", "1e9")]:
        case("flag_split%s_%s" % (flag.replace("-", "_"), value), split + [flag, value], [flag],
             setup=lambda w: copy("data", w))
    case("split_no_scenes", split + ["--train", "0", "--test", "0"], ["--train 0 and --test 0"],
         setup=lambda w: copy("data", w))
    case("split_more_scenes_than_data", split + ["--train", "3", "--test", "2"], ["data"],
         setup=lambda w: copy("data", w))
    imp = ["scenes", "import", "{W}/room.obj", "--out", "{W}/out/room"]
    for flag, value in [("--scale", "nan"), ("--scale", "0"), ("--scale", "-2"), ("--up", "x"),
                        ("--triangle-budget", "1"), ("--cell", "nan")]:
        case("flag_import%s_%s" % (flag.replace("-", "_"), value), imp + [flag, value], [flag],
             setup=lambda w: copy("room.obj", w))
    case("import_scale_1e30", imp + ["--scale", "1e30"], ["room.obj"], setup=lambda w: copy("room.obj", w))
    # Floors, exclusions and object rules.
    case("import_storey_out_of_range", imp + ["--storey", "5"], ["room.obj", "--storey 5", "floor levels found"],
         setup=lambda w: copy("room.obj", w))
    case("import_floor_z_and_storey", imp + ["--storey", "0", "--floor-z", "0"], ["--floor-z"],
         setup=lambda w: copy("room.obj", w))
    case("import_exclude_bad_regex", imp + ["--exclude", "(door"], ["--exclude", "not a regular expression"],
         setup=lambda w: copy("room.obj", w))
    case("import_exclude_everything", imp + ["--exclude", "."], ["room.obj", "drops every part"],
         setup=lambda w: copy("room.obj", w))
    def rules(text):
        return lambda w: (copy("room.obj", w), write(os.path.join(w, "objects.json"), text))
    for name, text, field in [("not_json", "[", "not valid JSON"), ("not_array", "{}", "expected ["),
                              ("category", '[{"match": "x", "category": "Spaceship"}]', "[0].category"),
                              ("regex", '[{"match": "(x", "category": "Couch"}]', "[0].match"),
                              ("unknown_field", '[{"match": "x", "category": "Couch", "z": 1}]', "z")]:
        case("import_objects_" + name, imp + ["--objects", "{W}/objects.json"], ["objects.json", field],
             setup=rules(text))
    case("import_scale_1e4_floor", imp + ["--scale", "1e4"], ["room.obj"], setup=lambda w: copy("room.obj", w))
    et = ["export-tasks", "{W}/bench/tasks.json", "--data", "{W}/data", "--split", "{W}/split.json",
          "--out", "{W}/out/t.json.gz"]
    def et_inputs(w):
        bench_inputs(w)
        copy("bench", w)
    for flag, value in [("--radius", "nan"), ("--radius", "-1"), ("--format", "x")]:
        case("flag_export_tasks%s_%s" % (flag.replace("-", "_"), value), et + [flag, value], [flag],
             setup=et_inputs)
    case("flag_map_ppm_nan", ["scenes", "map", "{W}/scenes/house_0000", "--out", "{W}/out/m.png",
                              "--pixels-per-metre", "nan"], ["--pixels-per-metre"], setup=lambda w: copy("scenes", w))
    avd_imp = ["scenes", "import-avd", "{W}/avd/Home_001_1", "--out", "{W}/out", "--targets", "{W}/targets.json"]
    def targets(doc):
        return lambda w: (copy("avd", w), write(os.path.join(w, "targets.json"), doc))
    for name, doc, field in [("not_json", "{", "not valid JSON"),
                             ("other_scan", '{"Home_009_1": {"Couch": ["x.jpg"]}}', "Home_009_1"),
                             ("no_images", '{"Home_001_1": {"Couch": []}}', "Couch"),
                             ("unknown_image", '{"Home_001_1": {"Couch": ["009910000010101.jpg"]}}', "009910000010101.jpg"),
                             ("not_a_list", '{"Home_001_1": {"Couch": "000110000010101.jpg"}}', "Couch")]:
        case("import_avd_targets_" + name, avd_imp, ["targets.json", field], setup=targets(doc))
    case("export_avd_into_other_export", ["export", "{W}/data/house_0001.h5", "--format", "avd", "--out", "{W}/avd"],
         ["--out", "holds Home_001_1 (scene house_0000) of another export"],
         setup=lambda w: (copy("data", w), copy("avd", w)))
    case("export_avd_actions", ["export", "{W}/data/house_0000.h5", "--format", "avd", "--actions", "zhu",
                                "--out", "{W}/out"], ["--actions"], setup=lambda w: copy("data", w))
    case("flag_import_avd_size", ["scenes", "import-avd", "{W}/avd/Home_001_1", "--out", "{W}/out",
                                  "--size", "5"], ["--size"], setup=lambda w: copy("avd", w))
    for state in ["-1", "999999", "x"]:
        case("flag_dataset_show_state_%s" % state, ["dataset", "show", "{W}/data/house_0000.h5", "--state",
                                                   state, "--out", "{W}/out/s.png"], ["--state"],
             setup=lambda w: copy("data", w))
    case("flag_export_format", ["export", "{W}/data", "--format", "x", "--out", "{W}/out"], ["--format"],
         setup=lambda w: copy("data", w))
    case("flag_unknown_command", ["frobnicate"], ["subcommand"])
    case("flag_unknown_option", ["scenes", "info", "{W}/x", "--bogus"], ["--bogus"])


def scene_json_cases():
    info = ["scenes", "info", "{W}/scenes/house_0000"]
    sj = "scenes/house_0000/scene.json"
    for name, path, value, field in [
            ("format", "format", "other", "format"), ("version_2", "version", 2, "version"),
            ("version_wraps", "version", 4294967297, "version"), ("name_dotdot", "name", "../x", "name"),
            ("name_empty", "name", "", "name"), ("name_slash", "name", "a/b", "name"),
            ("kind", "kind", "castle", "kind"), ("seed_negative", "seed", -1, "seed"),
            ("seed_fraction", "seed", 1.5, "seed"), ("budget_wraps", "triangle_budget", 4294967299, "triangle_budget"),
            ("budget_small", "triangle_budget", 5, "triangle_budget"), ("wall_height_negative", "wall_height", -1, "wall_height"),
            ("wall_height_huge", "wall_height", 1e300, "wall_height"), ("number_overflow", "wall_height", Raw("1e400"), "scene.json"),
            ("grid_cell", "grid.cell", 0.7, "grid"), ("grid_views", "grid.views", 5, "grid"),
            ("grid_views_wraps", "grid.views", 4294967300, "grid.views"), ("grid_fov_string", "grid.fov_deg", "wide", "grid.fov_deg"),
            ("room_rect_huge", "rooms.0.rect.2", 1e30, "rooms[0].rect[2]"), ("room_rect_inverted", "rooms.0.rect.0", 100.0, "rooms[0].rect"),
            ("room_id", "rooms.0.id", 5, "rooms[0].id"), ("room_type", "rooms.0.type", "garage", "rooms[0].type"),
            ("room_colour", "rooms.0.floor_color", [1, 2], "rooms[0].floor_color"), ("wall_point_string", "walls.0.a.0", "x", "walls[0].a[0]"),
            ("wall_thickness_huge", "walls.0.thickness", 1e300, "walls[0].thickness"), ("wall_room", "walls.0.room", 99, "walls[0].room"),
            ("wall_zero_length", "walls.0.b", None, "walls[0].b"),
            ("door_rooms", "doors.0.rooms", [0], "doors[0].rooms"), ("door_width_inf", "doors.0.width", 1e308 * 10 if False else 1e300, "doors[0].width"),
            ("object_size_huge", "objects.0.size.1", 1e300, "objects[0].size[1]"), ("object_size_negative", "objects.0.size.1", -1, "objects[0].size[1]"),
            ("object_yaw", "objects.0.yaw_deg", 45, "objects[0].yaw_deg"), ("object_yaw_huge", "objects.0.yaw_deg", 9e18, "objects[0].yaw_deg"),
            ("object_category", "objects.0.category", "Spaceship", "objects[0].category"), ("object_support", "objects.0.support", 5, "objects[0].support"),
            ("object_id_wraps", "objects.0.id", 2147483648, "objects[0].id"), ("object_position_missing", "objects.0.position", "-", "objects[0].position"),
            ("object_position_huge", "objects.0.position.0", 1e12, "objects[0].position[0]"), ("unknown_field", "colour", "red", "colour"),
            ("rooms_not_array", "rooms", {"a": 1}, "rooms")]:
        if name == "wall_zero_length":
            setup = json_edit(sj, lambda d: set_path(d, "walls.0.b", list(d["walls"][0]["a"])))
        else:
            setup = json_field(sj, path, value)
        case("scene_json_" + name, info, ["scene.json", field], setup=setup)
    case("scene_json_not_json", info, ["scene.json", "not valid JSON"], setup=text_file(sj, "{\"format\": ", "scenes"))
    case("scene_json_empty", info, ["scene.json"], setup=text_file(sj, "", "scenes"))
    case("scene_json_deep", info, ["scene.json", "nested deeper"], setup=text_file(sj, deep_json(100000), "scenes"))
    case("scene_json_binary", info, ["scene.json"], setup=text_file(sj, b"\xff\xfe\x00\x01garbage", "scenes"))
    def scene_json_dir(w):
        copy("scenes", w)
        os.remove(os.path.join(w, sj))
        os.makedirs(os.path.join(w, sj))
    case("scene_json_is_a_folder", info, ["scene.json"], setup=scene_json_dir)
    def no_scene_json(w):
        copy("scenes", w)
        os.remove(os.path.join(w, sj))
    case("scene_json_missing", info, ["house_0000"], setup=no_scene_json)
    case("scene_folder_is_a_file", ["scenes", "info", "{W}/file"], ["file"], setup=text_file("file", "x"))
    case("scene_render_is_a_folder", ["render", "{W}/scenes/house_0000", "--out", "{W}/out"], ["scene.json"],
         setup=scene_json_dir)


def navgraph_cases():
    info = ["scenes", "info", "{W}/scenes/house_0000"]
    ng = "scenes/house_0000/navgraph.json"
    for name, path, value, field in [
            ("node_wraps", "nodes.0.0", 4294967299, "nodes[0][0]"), ("node_fraction", "nodes.0.0", 1.5, "nodes[0][0]"),
            ("next_out_of_range", "next.0.0", 99999999, "next[0][0]"), ("next_below", "next.0.0", -2, "next[0][0]"),
            ("next_wraps", "next.0.0", 4294967299, "next[0][0]"), ("next_row_short", "next.0", [1, 2], "next[0]"),
            ("params_views", "params.views", 5, "params"), ("params_cell_string", "params.cell", "x", "params.cell"),
            ("origin_missing", "origin", "-", "origin"), ("unknown_field", "extra", 1, "extra"),
            ("nodes_not_array", "nodes", 3, "nodes"), ("next_missing", "next", "-", "next")]:
        case("navgraph_" + name, info, ["navgraph.json", field], setup=json_field(ng, path, value))
    def extreme_nodes(d):
        d["nodes"][0] = [-2147483648, -2147483648]
        d["nodes"][1] = [2147483647, 2147483647]
    case("navgraph_int_min_max", info, ["navgraph.json", "lattice points"], setup=json_edit(ng, extreme_nodes))
    def wide_nodes(d):
        d["nodes"][1] = [3000000, 0]
    case("navgraph_wide_span", info, ["navgraph.json", "lattice points"], setup=json_edit(ng, wide_nodes))
    def repeated_node(d):
        d["nodes"][1] = list(d["nodes"][0])
    case("navgraph_repeated_node", info, ["navgraph.json", "repeats"], setup=json_edit(ng, repeated_node))
    def fewer_rows(d):
        d["next"] = d["next"][:-1]
    case("navgraph_fewer_rows", info, ["navgraph.json", "next"], setup=json_edit(ng, fewer_rows))
    case("navgraph_not_json", info, ["navgraph.json", "not valid JSON"], setup=text_file(ng, "[1, 2", "scenes"))
    case("navgraph_deep", info, ["navgraph.json", "nested deeper"], setup=text_file(ng, deep_json(200000), "scenes"))
    case("navgraph_number_overflow", info, ["navgraph.json"],
         setup=json_field(ng, "origin.0", Raw("-1e400")))


def catalog_cases():
    lst = ["catalog", "list", "--catalog", "{W}/cat"]
    def manifest(models, files=None):
        def setup(w):
            write(os.path.join(w, "cat", "manifest.json"), models if isinstance(models, str) else json.dumps({"models": models}))
            for name, data in (files if files is not None else {"box.obj": box_obj()}).items():
                write(os.path.join(w, "cat", name), data)
        return setup
    good = {"id": "t", "file": "box.obj", "category": "Table", "size": [1, 1, 1], "creator": "me", "license": "CC0"}
    def model(**kw):
        m = dict(good)
        for k, v in kw.items():
            if v == "-":
                del m[k]
            else:
                m[k] = v
        return [m]
    for name, models, field in [
            ("size_huge", model(size=[1, 1e300, 1]), "models[0].size[1]"), ("size_short", model(size=[1, 1]), "models[0].size"),
            ("size_negative", model(size=[1, -1, 1]), "models[0].size[1]"), ("category", model(category="Spaceship"), "models[0].category"),
            ("file_dotdot", model(file="../x.obj"), "models[0].file"), ("file_absolute", model(file="/etc/passwd"), "models[0].file"),
            ("file_missing", model(file="nothere.obj"), "nothere.obj"), ("unknown_field", model(colour="red"), "models[0].colour"),
            ("elevation_negative", model(elevation=-1), "models[0].elevation"), ("id_missing", model(id="-"), "models[0].id"),
            ("id_repeated", model() + model(), "models[1].id"), ("models_not_array", {"a": 1}, "models")]:
        case("manifest_" + name, lst, ["manifest.json", field], setup=manifest(models))
    case("manifest_not_json", lst, ["manifest.json", "not valid JSON"], setup=manifest("{\"models\": ["))
    case("manifest_deep", lst, ["manifest.json", "nested deeper"], setup=manifest(deep_json(50000)))
    for name, data, expect in [
            ("points_only", "v 0 0 0\nv 1 0 0\nv 0 1 0\np 1\np 2\n", "no triangles"),
            ("empty", "", "box.obj"), ("inf_vertex", box_obj().replace("v 1 1 1", "v 1e39 1 1"), "box.obj"),
            ("garbage", "\x00\x01\x02 not a mesh \xff", "box.obj")]:
        case("manifest_mesh_" + name, lst, ["box.obj"], setup=manifest(model(), {"box.obj": data}))
    case("manifest_mesh_ply_claims", lst, ["box.ply", "claims"],
         setup=manifest(model(file="box.ply"), {"box.ply": "ply\nformat ascii 1.0\nelement vertex 1000000000\n"
                                                "property float x\nproperty float y\nproperty float z\n"
                                                "element face 1\nproperty list uchar int vertex_indices\nend_header\n0 0 0\n"}))
    case("catalog_missing", ["catalog", "list", "--catalog", "{W}/nothing"], ["nothing"])


def sh3f_cases():
    lst = ["catalog", "list", "--catalog", "{W}/c.sh3f"]
    def props(text, entries=None, raw=None):
        return lambda w: sh3f(os.path.join(w, "c.sh3f"), text, entries, raw)
    for name, text, field in [
            ("name_30000", SH3F_OK.replace("Dining table", "t" * 30000), "name#1"),
            ("width_huge", SH3F_OK.replace("width#1=120", "width#1=1e300"), "width#1"),
            ("width_inf", SH3F_OK.replace("width#1=120", "width#1=inf"), "width#1"),
            ("width_nan", SH3F_OK.replace("width#1=120", "width#1=NaN"), "width#1"),
            ("width_negative", SH3F_OK.replace("width#1=120", "width#1=-5"), "width#1"),
            ("width_text", SH3F_OK.replace("width#1=120", "width#1=wide"), "width#1"),
            ("width_missing", SH3F_OK.replace("width#1=120\n", ""), "width#1"),
            ("model_dotdot", SH3F_OK.replace("model#1=box.obj", "model#1=../../etc/passwd"), "model#1"),
            ("model_absolute", SH3F_OK.replace("model#1=box.obj", "model#1=/etc/passwd"), "model#1"),
            ("model_not_in_archive", SH3F_OK.replace("model#1=box.obj", "model#1=other.obj"), "model#1"),
            ("model_missing", SH3F_OK.replace("model#1=box.obj\n", ""), "model#1"),
            ("rotation_short", SH3F_OK + "modelRotation#1=1 0 0\n", "modelRotation#1"),
            ("rotation_nan", SH3F_OK + "modelRotation#1=1 0 0 0 nan 0 0 0 1\n", "modelRotation#1"),
            ("elevation_huge", SH3F_OK + "elevation#1=1e300\n", "elevation#1"),
            ("no_entries", "license=CC0\n", "no furniture")]:
        case("sh3f_" + name, lst, ["c.sh3f", field], setup=props(text))
    case("sh3f_no_properties", lst, ["c.sh3f"], setup=props(None))
    case("sh3f_not_a_zip", lst, ["c.sh3f"], setup=text_file("c.sh3f", "PK\x03\x04 this is not a zip"))
    case("sh3f_empty_file", lst, ["c.sh3f"], setup=text_file("c.sh3f", ""))
    case("sh3f_entry_escapes", lst, ["c.sh3f"],
         setup=props(SH3F_OK.replace("model#1=box.obj", "model#1=../box.obj"), {"../box.obj": box_obj()}))
    case("sh3f_model_no_triangles", lst, ["c.sh3f", "box.obj"],
         setup=props(SH3F_OK, {"box.obj": "v 0 0 0\nv 1 0 0\nl 1 2\n"}))
    case("sh3f_model_garbage", lst, ["c.sh3f", "box.obj"], setup=props(SH3F_OK, {"box.obj": "\x00\xff" * 100}))


def mesh_import_cases():
    def imp(name, data, expect, scale=None):
        args = ["scenes", "import", "{W}/" + name, "--out", "{W}/out/room"] + (["--scale", scale] if scale else [])
        case("mesh_" + name.replace(".", "_") + ("_scale" if scale else ""), args, expect,
             setup=text_file(name, data))
    imp("claims.ply", "ply\nformat ascii 1.0\nelement vertex 1000000000\nproperty float x\nproperty float y\n"
        "property float z\nelement face 1\nproperty list uchar int vertex_indices\nend_header\n0 0 0\n",
        ["claims.ply", "claims"])
    imp("binary_claims.ply", b"ply\nformat binary_little_endian 1.0\nelement vertex 4294967295\nproperty float x\n"
        b"property float y\nproperty float z\nend_header\n" + b"\x00" * 12, ["binary_claims.ply", "claims"])
    imp("truncated.ply", "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\n"
        "property float z\nelement face 1\nproperty list uchar int vertex_indices\nend_header\n0 0 0\n1 0 0\n",
        ["truncated.ply"])
    imp("empty.obj", "", ["empty.obj"])
    imp("garbage.obj", "\x00\x01\x02 not a mesh", ["garbage.obj"])
    imp("points.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\np 1\np 2\np 3\n", ["points.obj"])
    imp("inf.obj", room_obj(4, 3).replace("v 0 0 0", "v 1e39 0 0", 1), ["inf.obj"])
    imp("floor_3km.obj", room_obj(3000, 3000), ["floor_3km.obj"])
    imp("floor_1e12.obj", room_obj(1e12, 4), ["floor_1e12.obj"])
    imp("garbage.glb", b"glTF\x02\x00\x00\x00" + b"\xff" * 40, ["garbage.glb"])
    imp("garbage.fbx", "Kaydara FBX Binary  \x00" + "\x01" * 30, ["garbage.fbx"])
    case("mesh_missing_file", ["scenes", "import", "{W}/nothere.obj", "--out", "{W}/out/room"], ["nothere.obj"])
    case("mesh_is_a_folder", ["scenes", "import", "{W}/folder", "--out", "{W}/out/room"], ["folder"],
         setup=lambda w: os.makedirs(os.path.join(w, "folder")))


def hdf5_cases():
    info = ["dataset", "info", "{W}/d.h5"]
    def victim(w):
        write(os.path.join(w, "victim", "user_file.txt"), "a user's file, to be kept\n")
    def scene_attr(value, out_sub):
        def fn(f, w):
            victim(w)
            f.attrs["scene"] = value.replace("{W}", w)
        return h5_edit(fn)
    case("h5_scene_absolute_avd", ["export", "{W}/d.h5", "--format", "avd", "--out", "{W}/exp"],
         ["d.h5", "attribute 'scene'"], setup=scene_attr("{W}/victim", "exp"))
    case("h5_scene_absolute_thor", ["export", "{W}/d.h5", "--format", "thor-h5", "--out", "{W}/exp"],
         ["d.h5", "attribute 'scene'"], setup=scene_attr("{W}/victim", "exp"))
    case("h5_scene_dotdot_thor", ["export", "{W}/d.h5", "--format", "thor-h5", "--out", "{W}/a/b/exp"],
         ["d.h5", "attribute 'scene'"], setup=scene_attr("../../x", "a/b/exp"))
    case("h5_scene_dotdot_avd", ["export", "{W}/d.h5", "--format", "avd", "--out", "{W}/a/b/exp"],
         ["d.h5", "attribute 'scene'"], setup=scene_attr("../../victim", "a/b/exp"))
    for name, value in [("empty", ""), ("dot", "."), ("slash", "a/b"), ("newline", "a\nb")]:
        case("h5_scene_" + name, info, ["d.h5", "attribute 'scene'"], setup=h5_attr("scene", value))
    def vlen_array(f, w):
        del f.attrs["scene"]
        f.attrs.create("scene", np.array(["a", "b"], dtype=h5py.string_dtype()))
    case("h5_scene_string_array", info, ["d.h5", "attribute 'scene'"], setup=h5_edit(vlen_array))
    def scene_number(f, w):
        f.attrs["scene"] = 5
    case("h5_scene_number", info, ["d.h5", "attribute 'scene'"], setup=h5_edit(scene_number))
    for name, attr, value in [("format", "format", "other"), ("format_version", "format_version", 2),
                              ("format_version_nan", "format_version", float("nan")), ("views_fraction", "views", 5.5),
                              ("views_huge", "views", 1e300), ("width_huge", "width", 1e9), ("width_negative", "width", -1),
                              ("cell_string", "cell", "wide"), ("cell_nan", "cell", float("nan")),
                              ("origin_three", "lattice_origin", np.array([1.0, 2.0, 3.0])),
                              ("modalities", "modalities", "rgb,normals")]:
        case("h5_attr_" + name, info, ["d.h5", attr], setup=h5_attr(attr, value))
    case("h5_position_scalar", info, ["d.h5", "states/position"], setup=h5_replace("states/position", lambda a: 1.0))
    case("h5_position_2d", info, ["d.h5", "states/position"], setup=h5_replace("states/position", lambda a: a[:, :2]))
    case("h5_position_inf", info, ["d.h5", "states/position"],
         setup=h5_replace("states/position", lambda a: np.where(np.arange(a.size).reshape(a.shape) == 0, np.inf, a)))
    case("h5_heading_nan", info, ["d.h5", "states/heading"],
         setup=h5_replace("states/heading", lambda a: np.concatenate([[np.nan], a[1:]])))
    case("h5_heading_400", info, ["d.h5", "states/heading"],
         setup=h5_replace("states/heading", lambda a: np.concatenate([[400.0], a[1:]])))
    case("h5_next_float", info, ["d.h5", "graph/next"], setup=h5_replace("graph/next", lambda a: a.astype(np.float64) + 0.5))
    case("h5_next_out_of_range", info, ["d.h5", "graph/next"],
         setup=h5_replace("graph/next", lambda a: np.where(np.arange(a.size).reshape(a.shape) == 0, 99999, a)))
    case("h5_next_short_rows", info, ["d.h5", "graph/next"], setup=h5_replace("graph/next", lambda a: a[:, :4]))
    case("h5_node_out_of_range", info, ["d.h5", "states/node"],
         setup=h5_replace("states/node", lambda a: np.concatenate([[123456], a[1:]]).astype(np.int32)))
    case("h5_node_strings", info, ["d.h5", "states/node"],
         setup=h5_replace("states/node", lambda a: np.array([b"x"] * len(a))))
    case("h5_names_numbers", info, ["d.h5", "states/name"], setup=h5_replace("states/name", lambda a: np.zeros(len(a))))
    case("h5_visibility_state", info, ["d.h5", "visibility/state"],
         setup=h5_replace("visibility/state", lambda a: np.concatenate([[999999], a[1:]]).astype(np.int32)))
    case("h5_rgb_shape", info, ["d.h5", "views/rgb"], setup=h5_replace("views/rgb", lambda a: a[:, :32]))
    for ds in ["graph/next", "states/heading", "objects/id", "nodes/position"]:
        def drop(f, w, ds=ds):
            del f[ds]
        case("h5_missing_" + ds.replace("/", "_"), info, ["d.h5", ds], setup=h5_edit(drop))
    def truncate(w):
        path = copy("data/house_0000.h5", w, "d.h5")
        size = os.path.getsize(path)
        with open(path, "r+b") as f:
            f.truncate(size // 2)
    case("h5_truncated", info, ["d.h5"], setup=truncate)
    case("h5_truncated_export", ["export", "{W}/d.h5", "--format", "thor-h5", "--out", "{W}/exp"], ["d.h5"],
         setup=truncate)
    case("h5_text_file", info, ["d.h5", "not an HDF5 file"], setup=text_file("d.h5", "not hdf5\n"))
    case("h5_empty_file", info, ["d.h5"], setup=text_file("d.h5", ""))
    case("h5_foreign", info, ["d.h5", "format"], setup=lambda w: h5py.File(os.path.join(w, "d.h5"), "w").close())
    def split_of_bad_data(w):
        copy("data", w)
        with h5py.File(os.path.join(w, "data", "house_0001.h5"), "r+") as f:
            f.attrs["scene"] = "../escape"
    case("h5_split_make_bad_scene", ["split", "make", "{W}/data", "--train", "2", "--test", "1",
                                     "--targets-per-scene", "2", "--out", "{W}/out/split.json"],
         ["house_0001.h5", "attribute 'scene'"], setup=split_of_bad_data)


def avd_cases():
    imp = ["scenes", "import-avd", "{W}/scan", "--out", "{W}/out"]
    def rename_key(doc, new):
        k = first_image(doc)
        doc[new] = doc.pop(k)
    for name, new in [("dotdot", "../../etc/passwd"), ("slash", "jpg_rgb/x"), ("empty", ""), ("dot", "..")]:
        case("avd_image_name_" + name, imp, ["annotations.json", "image name"],
             setup=avd_json(lambda d, new=new: rename_key(d, new)))
    def link_missing(doc):
        doc[first_image(doc)]["forward"] = "nothere"
    case("avd_link_missing", imp, ["annotations.json", "nothere"], setup=avd_json(link_missing))
    def box(values):
        def fn(doc):
            doc[first_image(doc)]["bounding_boxes"] = [values]
        return fn
    for name, values, field in [("overflow", [0, 0, 2147483647, 2147483647, 1, 1], "bounding_boxes[0]"),
                                ("negative", [-5, 0, 10, 10, 1, 1], "bounding_boxes[0][0]"),
                                ("inverted", [10, 10, 5, 5, 1, 1], "bounding_boxes[0]"),
                                ("short", [0, 0, 1], "bounding_boxes[0]"),
                                ("instance_negative", [0, 0, 5, 5, -1, 1], "bounding_boxes[0][4]"),
                                ("fraction", [0.5, 0, 5, 5, 1, 1], "bounding_boxes[0][0]")]:
        case("avd_box_" + name, imp, ["annotations.json", field], setup=avd_json(box(values)))
    case("avd_annotations_not_json", imp, ["annotations.json", "not valid JSON"],
         setup=avd_json(lambda d: "{\"a\": "))
    case("avd_annotations_empty", imp, ["annotations.json"], setup=avd_json(lambda d: "{}"))
    case("avd_annotations_deep", imp, ["annotations.json", "nested"], setup=avd_json(lambda d: deep_json(100000)))
    case("avd_world_pos_complex", imp, ["image_structs.mat", "world_pos"],
         setup=avd_mat(mat_field("world_pos", np.array([[1 + 2j], [0j], [3j]]))))
    case("avd_world_pos_short", imp, ["image_structs.mat", "world_pos"],
         setup=avd_mat(mat_field("world_pos", np.array([[1.0], [2.0]]))))
    case("avd_world_pos_nan", imp, ["image_structs.mat", "world_pos"],
         setup=avd_mat(mat_field("world_pos", np.array([[np.nan], [0.0], [1.0]]))))
    case("avd_direction_zero", imp, ["image_structs.mat", "direction"],
         setup=avd_mat(mat_field("direction", np.zeros((3, 1)))))
    case("avd_cluster_nan", imp, ["image_structs.mat", "cluster_id"],
         setup=avd_mat(mat_field("cluster_id", np.array([[np.nan]]))))
    case("avd_cluster_fraction", imp, ["image_structs.mat", "cluster_id"],
         setup=avd_mat(mat_field("cluster_id", np.array([[1.5]]))))
    def scale(value):
        def fn(m):
            m["scale"] = value
        return fn
    case("avd_scale_nan", imp, ["image_structs.mat", "scale"], setup=avd_mat(scale(np.array([[np.nan]]))))
    case("avd_scale_negative", imp, ["image_structs.mat", "scale"], setup=avd_mat(scale(np.array([[-1.0]]))))
    case("avd_scale_text", imp, ["image_structs.mat", "scale"], setup=avd_mat(scale("big")))
    case("avd_scale_complex", imp, ["image_structs.mat", "scale"], setup=avd_mat(scale(np.array([[1 + 1j]]))))
    case("avd_image_name_number", imp, ["image_structs.mat"],
         setup=avd_mat(mat_field("image_name", np.array([[5.0]]))))
    case("avd_mat_not_matlab", imp, ["image_structs.mat"],
         setup=lambda w: (copy("avd/Home_001_1", w, "scan"),
                          write(os.path.join(w, "scan", "image_structs.mat"), "not a mat file")))
    def no_mat(w):
        copy("avd/Home_001_1", w, "scan")
        os.remove(os.path.join(w, "scan", "image_structs.mat"))
    case("avd_mat_missing", imp, ["scan", "image_structs.mat"], setup=no_mat)
    def image(name_fn, data):
        def setup(w):
            copy("avd/Home_001_1", w, "scan")
            with open(os.path.join(w, "scan", "annotations.json")) as f:
                doc = json.load(f)
            write(os.path.join(w, "scan", name_fn(first_image(doc))), data)
        return setup
    case("avd_image_1x20000", imp, ["jpg_rgb", "20000"],
         setup=image(lambda n: "jpg_rgb/%s.jpg" % image_stem(n), png_bytes(1, 20000)))
    case("avd_image_other_size", imp, ["px"],
         setup=image(lambda n: "jpg_rgb/%s.jpg" % image_stem(n), png_bytes(32, 32)))
    case("avd_image_corrupt", imp, ["jpg_rgb"], setup=image(lambda n: "jpg_rgb/%s.jpg" % image_stem(n), b"\xff\xd8\xff garbage"))
    case("avd_depth_corrupt", imp, ["high_res_depth"],
         setup=image(lambda n: "high_res_depth/%s03.png" % image_stem(n)[:-2], b"\x89PNG garbage"))
    def scan_json(fn):  # fn edits in place (what it returns is not the document)
        return avd_json(lambda d: fn(d) and None, "mjnav_scan.json")
    case("avd_scan_json_names_short", imp, ["mjnav_scan.json", "names"], setup=scan_json(lambda d: d["names"].pop()))
    case("avd_scan_json_boxes_short", imp, ["mjnav_scan.json", "boxes"], setup=scan_json(lambda d: d["boxes"].pop()))
    case("avd_scan_json_box_object", imp, ["mjnav_scan.json", "boxes[0]"],
         setup=scan_json(lambda d: d["boxes"][0].__setitem__(0, 9999)))
    def missing_image(w):
        copy("avd/Home_001_1", w, "scan")
        first = sorted(os.listdir(os.path.join(w, "scan", "jpg_rgb")))[0]
        os.remove(os.path.join(w, "scan", "jpg_rgb", first))
    case("avd_image_missing", imp, ["jpg_rgb", "images found; missing"], setup=missing_image)
    case("avd_scan_json_grid", imp, ["mjnav_scan.json", "grid"],
         setup=lambda w: (copy("avd/Home_001_1", w, "scan"),
                          write(os.path.join(w, "scan", "mjnav_scan.json"), json.dumps({"grid": {"cell": 9}}))))


def split_cases():
    bench = ["bench", "--data", "{W}/data", "--split", "{W}/split.json", "--agent", "random",
             "--tasks-per-group", "3", "--out", "{W}/out"]
    def with_data(fn):
        return json_edit("split.json", fn, also=["data"])
    def field(path, value):
        return with_data(lambda d: set_path(d, path, value))
    for name, path, value, expect in [
            ("format", "format", "x", "format"), ("seed_negative", "seed", -1, "seed"), ("seed_fraction", "seed", 1.5, "seed"),
            ("train_duplicate", "train", ["house_0000", "house_0000"], "train"),
            ("train_unknown", "train", ["house_0000", "house_9999"], "house_9999"), ("unknown_field", "extra", 1, "extra"),
            ("hash", "scene_hash.house_0000", "0" * 16, "house_0000")]:
        case("split_" + name, bench, ["split.json", expect], setup=field(path, value))
    case("split_train_and_test_empty", bench, ["split.json", "no training and no test scenes"],
         setup=with_data(lambda d: d.update(train=[], test=[])))
    # A test-only split: cross-target needs the training scenes it has not got.
    case("split_test_only_cross_target", bench + ["--suite", "cross-target"], ["split.json", "no training scenes"],
         setup=with_data(lambda d: d.update(train=[], targets={})))
    def target(key, value):
        def fn(d):
            scene = d["train"][0]
            d["targets"][scene][0][key] = value
        return with_data(fn)
    for name, key, value in [("state_wraps", "state", 4294967299), ("state_negative", "state", -1),
                             ("state_out_of_range", "state", 999999), ("object_negative", "object", -1),
                             ("category_number", "category", 5)]:
        case("split_target_" + name, bench, ["split.json", key], setup=target(key, value))
    def drop_targets(d):
        del d["targets"][d["train"][0]]
    case("split_targets_missing", bench, ["split.json", "targets"], setup=with_data(drop_targets))
    case("split_not_json", bench, ["split.json", "not valid JSON"], setup=with_data(lambda d: "{"))
    case("split_deep", bench, ["split.json", "nested"], setup=with_data(lambda d: deep_json(100000)))
    case("split_missing", bench, ["split.json"], setup=lambda w: copy("data", w))
    case("split_train_bad", ["train", "--data", "{W}/data", "--split", "{W}/split.json", "--preset", "cpu",
                             "--out", "{W}/out"], ["split.json", "seed"], setup=field("seed", -1))


def tasks_cases():
    bench = ["bench", "--data", "{W}/data", "--split", "{W}/split.json", "--agent", "random",
             "--tasks", "{W}/bench/tasks.json", "--out", "{W}/out"]
    def with_inputs(fn):
        return json_edit("bench/tasks.json", fn, also=["data", "split.json"])
    def task(key, value):
        return with_inputs(lambda d: set_path(d, "tasks.0." + key, value))
    for name, key, value in [("start_wraps", "start", 4294967299), ("start_negative", "start", -1),
                             ("target_out_of_range", "target", 999999), ("scene_unknown", "scene", "house_9999"),
                             ("group_missing", "group", "-"), ("goal_on_cross_scene", "goal", "Couch"),
                             ("goal_unknown", "goal", "Spaceship"), ("start_fraction", "start", 1.5)]:
        case("tasks_" + name, bench, ["tasks.json", key if key != "scene" else "house_9999"], setup=task(key, value))
    case("tasks_empty", bench, ["tasks.json", "tasks"], setup=with_inputs(lambda d: set_path(d, "tasks", [])))
    def semantic_without_goals(d):
        d["suite"] = "semantic"
    case("tasks_semantic_without_goal", bench, ["tasks.json", "goal"], setup=with_inputs(semantic_without_goals))
    case("tasks_suite_unknown", bench, ["tasks.json", "suite"], setup=with_inputs(lambda d: set_path(d, "suite", "x")))
    def hash_mismatch(d):
        scene = d["tasks"][0]["scene"]
        d["scene_hash"][scene] = "0" * 16
    case("tasks_hash", bench, ["tasks.json", "scene_hash"], setup=with_inputs(hash_mismatch))
    case("tasks_not_array", bench, ["tasks.json", "tasks"], setup=with_inputs(lambda d: set_path(d, "tasks", 3)))
    case("tasks_not_json", bench, ["tasks.json", "not valid JSON"], setup=with_inputs(lambda d: "[{"))
    case("tasks_number_overflow", bench, ["tasks.json"],
         setup=with_inputs(lambda d: json.dumps(d).replace('"start": ', '"start": 1e400, "x": ', 1)))
    case("tasks_export_habitat_empty", ["export-tasks", "{W}/bench/tasks.json", "--data", "{W}/data", "--split",
                                        "{W}/split.json", "--out", "{W}/out/t.json.gz"],
         ["tasks.json", "tasks"], setup=with_inputs(lambda d: set_path(d, "tasks", [])))


def checkpoint_cases():
    bench = ["bench", "--data", "{W}/data", "--split", "{W}/split.json", "--agent", "neonav:{W}/run",
             "--tasks-per-group", "3", "--out", "{W}/out"]
    # The fixture run was trained from its folder with these relative paths: --resume needs the same.
    resume = ["train", "--data", "data", "--split", "split.json", "--preset", "cpu", "--epochs1", "1",
              "--epochs2", "1", "--optimizer", "adam", "--out", "run", "--resume"]
    def inputs(fn):
        def setup(w):
            copy("data", w)
            copy("split.json", w)
            fn(w)
        return setup
    def ckpt_file(data):
        return inputs(lambda w: (copy("run", w), write(os.path.join(w, "run", "checkpoint.pt"), data)))
    def truncated(w):
        copy("run", w)
        path = os.path.join(w, "run", "checkpoint.pt")
        with open(path, "r+b") as f:
            f.truncate(os.path.getsize(path) // 2)
    for cmd_name, args in [("bench", bench), ("resume", resume)]:
        case("ckpt_%s_not_torch" % cmd_name, args, ["checkpoint.pt"], setup=ckpt_file("not a checkpoint"))
        case("ckpt_%s_empty" % cmd_name, args, ["checkpoint.pt"], setup=ckpt_file(""))
        case("ckpt_%s_truncated" % cmd_name, args, ["checkpoint.pt"], setup=inputs(truncated))
        case("ckpt_%s_meta_not_json" % cmd_name, args, ["checkpoint.pt"],
             setup=inputs(checkpoint_meta(lambda m: "{ mjnav-neonav-checkpoint")))
        case("ckpt_%s_options_missing" % cmd_name, args, ["checkpoint.pt", "options"],
             setup=inputs(checkpoint_meta(meta_set("options", "-"))))
        case("ckpt_%s_model_feature_int_max" % cmd_name, args, ["checkpoint.pt", "model"],
             setup=inputs(checkpoint_meta(meta_set("model.feature", 2147483647))))
        def deep(meta):
            meta["options"]["nest"] = "__DEEP__"
            return json.dumps(meta).replace('"__DEEP__"', deep_json(200000))
        case("ckpt_%s_options_deep" % cmd_name, args, ["checkpoint.pt", "nested"],
             setup=inputs(checkpoint_meta(deep)))
    case("ckpt_resume_stage_7", resume, ["checkpoint.pt", "stage"], setup=inputs(checkpoint_meta(meta_set("stage", 7))))
    case("ckpt_resume_epoch_negative", resume, ["checkpoint.pt", "epoch"],
         setup=inputs(checkpoint_meta(meta_set("epoch", -3))))
    case("ckpt_resume_accuracy_nan_text", resume, ["checkpoint.pt", "stage1_accuracy"],
         setup=inputs(checkpoint_meta(meta_set("stage1_accuracy", "x"))))
    case("ckpt_resume_other_options", resume + ["--lr1", "0.5"], ["checkpoint.pt", "stage1_lr"],
         setup=inputs(lambda w: copy("run", w)))
    case("ckpt_bench_modality_unknown", bench, ["modality"],
         setup=inputs(checkpoint_meta(meta_set("options.modality", "sonar"))))
    case("ckpt_bench_format", bench, ["checkpoint.pt"],
         setup=inputs(checkpoint_meta(meta_set("format", "other"))))
    case("ckpt_bench_no_checkpoint", bench, ["run", "checkpoint.pt"],
         setup=inputs(lambda w: os.makedirs(os.path.join(w, "run"))))
    baseline_checkpoint_cases(inputs)


def baseline_checkpoint_cases(inputs):
    """The actor-critic baselines: their flags, their checkpoints, runs of the wrong agent."""
    base = ["--data", "{W}/data", "--split", "{W}/split.json"]
    ac = ["train", "--agent", "td-a3c"] + base + ["--encoder", "{W}/run", "--schedule", "cpu", "--out", "{W}/out"]
    bench = ["bench"] + base + ["--tasks-per-group", "3", "--out", "{W}/out"]
    with_run = inputs(lambda w: copy("run", w))
    with_both = inputs(lambda w: (copy("run", w), copy("ac_run", w)))
    case("flag_train_agent_bogus", ac[:2] + ["bogus"] + ac[3:], ["--agent"], setup=with_run)
    for flag, value in [("--updates", "0"), ("--updates", "-1"), ("--bc-updates", "-1"), ("--model-updates", "x"),
                        ("--envs", "0"), ("--unroll", "0"), ("--chunk", "0"), ("--lr", "nan"), ("--lr", "0"),
                        ("--schedule", "fast")]:
        case("flag_train_ac%s_%s" % (flag.replace("-", "_"), value), ac + [flag, value], [flag], setup=with_run)
    case("train_ac_no_encoder", ["train", "--agent", "td-a3c"] + base + ["--out", "{W}/out"], ["--encoder"],
         setup=with_run)
    no_encoder = ["train", "--agent", "td-a3c"] + base + ["--schedule", "cpu", "--out", "{W}/out"]
    case("train_ac_encoder_missing", no_encoder + ["--encoder", "{W}/nonexistent"],
         ["nonexistent", "checkpoint.pt"], setup=with_run)
    case("train_ac_encoder_is_baseline", no_encoder + ["--encoder", "{W}/ac_run"],
         ["ac_run", "a checkpoint of td-a3c, not of NeoNav"], setup=with_both)
    case("train_ac_neonav_flag", ac + ["--lr1", "0.01"], ["--lr1", "not of td-a3c"], setup=with_run)
    case("train_neonav_ac_flag", ["train"] + base + ["--updates", "5", "--out", "{W}/out"],
         ["--updates", "not of --agent neonav"], setup=with_run)
    case("train_ac_unsupervised_bc", ac[:2] + ["td-a3c-u"] + ac[3:] + ["--bc-updates", "5"],
         ["--bc-updates", "without supervision"], setup=with_run)
    case("train_ac_modality_mismatch", ac + ["--modality", "rgb"], ["--modality rgb", "takes depth"], setup=with_run)
    case("bench_ac_wrong_kind", bench + ["--agent", "i2a:{W}/ac_run"], ["a run of td-a3c, not of i2a"], setup=with_both)
    case("bench_ac_neonav_run", bench + ["--agent", "td-a3c:{W}/run"], ["a run of neonav, not of td-a3c"],
         setup=with_both)
    case("bench_neonav_given_ac_run", bench + ["--agent", "neonav:{W}/ac_run"], ["ac_run", "a checkpoint of td-a3c, not of NeoNav"],
         setup=with_both)
    case("bench_ac_semantic_suite", bench + ["--suite", "semantic", "--agent", "td-a3c:{W}/ac_run"],
         ["TD-A3C (cpu) takes target views"], setup=with_both)
    # NeoNav starting from another run's stage 1 (--encoder), the stop weight and label.
    neo = ["train"] + base + ["--epochs2", "1", "--out", "{W}/out"]
    case("train_neonav_encoder_missing", neo + ["--encoder", "{W}/nonexistent"], ["nonexistent", "checkpoint.pt"],
         setup=with_run)
    case("train_neonav_encoder_is_baseline", neo + ["--encoder", "{W}/ac_run"],
         ["ac_run", "a checkpoint of td-a3c, not of NeoNav"], setup=with_both)
    case("train_neonav_encoder_other_modality", neo + ["--encoder", "{W}/run", "--modality", "rgb"],
         ["--encoder", "trained on depth, this run takes rgb"], setup=with_run)
    case("train_neonav_encoder_other_preset", neo + ["--encoder", "{W}/run", "--preset", "paper"],
         ["--encoder", "model config field encoder"], setup=with_run)
    for value in ("0", "-1", "nan", "5000"):
        case("flag_train_stop_weight_%s" % value, neo + ["--stop-weight", value], ["--stop-weight"], setup=with_run)
    case("flag_train_stage1_samples_negative", neo + ["--stage1-samples", "-5"], ["--stage1-samples"], setup=with_run)
    case("train_ac_stop_label_facing", ac + ["--stop-label", "facing"], ["--stop-label facing", "not of td-a3c"],
         setup=with_run)
    case("train_ac_stop_weight", ac + ["--stop-weight", "3"], ["--stop-weight", "not of td-a3c"], setup=with_run)
    case("train_td_semantic_encoder", ac[:2] + ["td-semantic"] + ac[3:], ["--encoder: td-semantic learns its own"],
         setup=with_run)
    case("train_td_semantic_joint", ["train", "--agent", "td-semantic"] + base + ["--joint", "--out", "{W}/out"],
         ["--joint: td-semantic learns its own"], setup=with_run)
    case("train_neonav_semantic_modality", ["train"] + base + ["--modality", "semantic", "--out", "{W}/out"],
         ["--modality: 'semantic'"], setup=with_run)
    case("bench_td_semantic_given_ac_run", bench + ["--suite", "semantic", "--agent", "td-semantic:{W}/ac_run"],
         ["a run of td-a3c, not of td-semantic"], setup=with_both)
    case("bench_td_semantic_given_neonav", bench + ["--suite", "semantic", "--agent", "td-semantic:{W}/run"],
         ["a run of neonav, not of td-semantic"], setup=with_both)
    case("bench_ac_kind_unknown", bench + ["--agent", "a3c:{W}/ac_run"], ["--agent a3c:", "expected random"],
         setup=with_both)
    # The fixture run was trained from its folder with relative paths: --resume needs the same.
    resume = ["train", "--agent", "td-a3c", "--data", "data", "--split", "split.json", "--encoder", "run",
              "--schedule", "cpu"] + AC_SHORT + ["--out", "ac_run", "--resume"]
    ac_bench = bench + ["--agent", "td-a3c:{W}/ac_run"]
    def ac_file(name, data):
        return inputs(lambda w: (copy("ac_run", w), write(os.path.join(w, "ac_run", name), data)))
    def truncated(w):
        copy("ac_run", w)
        path = os.path.join(w, "ac_run", "best.pt")
        with open(path, "r+b") as f:
            f.truncate(os.path.getsize(path) // 2)
    case("ckpt_ac_bench_not_torch", ac_bench, ["best.pt", "cannot read"], setup=ac_file("best.pt", "not torch"))
    case("ckpt_ac_bench_truncated", ac_bench, ["best.pt"], setup=inputs(truncated))
    case("ckpt_ac_bench_history_99", ac_bench, ["best.pt", "history"],
         setup=inputs(checkpoint_meta(meta_set("model.history", 99), "ac_run", "best.pt")))
    case("ckpt_ac_bench_agent_missing", ac_bench, ["best.pt", "meta.model.agent"],
         setup=inputs(checkpoint_meta(meta_set("model.agent", "-"), "ac_run", "best.pt")))
    case("ckpt_ac_bench_feature_mismatch", ac_bench, ["best.pt", "feature"],
         setup=inputs(checkpoint_meta(meta_set("model.feature", 64), "ac_run", "best.pt")))
    case("ckpt_ac_bench_encoder_missing", ac_bench, ["best.pt", "encoder"],
         setup=inputs(checkpoint_meta(meta_set("encoder", "-"), "ac_run", "best.pt")))
    case("ckpt_ac_resume_phase_9", resume, ["checkpoint.pt", "phase"],
         setup=inputs(lambda w: (copy("run", w), checkpoint_meta(meta_set("phase", 9), "ac_run")(w))))
    other_envs = [x if x != "2" or resume[i - 1] != "--envs" else "3" for i, x in enumerate(resume)]
    case("ckpt_ac_resume_other_envs", other_envs, ["checkpoint.pt", "option schedule"],
         setup=inputs(lambda w: (copy("run", w), copy("ac_run", w))))
    case("ckpt_ac_resume_other_agent", ["train", "--agent", "gated-lstm-a3c"] + resume[3:],
         ["checkpoint.pt", "model config field agent"], setup=inputs(lambda w: (copy("run", w), copy("ac_run", w))))


def misc_cases():
    case("render_out_is_scene", ["render", "{W}/scenes/house_0000", "--out", "{W}/scenes/house_0000"],
         ["--out", "house_0000"], setup=lambda w: copy("scenes", w))
    case("render_out_inside_scene", ["render", "{W}/scenes/house_0000", "--out", "{W}/scenes/house_0000/data"],
         ["--out", "house_0000"], setup=lambda w: copy("scenes", w))
    case("render_duplicate_names", ["render", "{W}/scenes/house_0000", "{W}/other/house_0000", "--out", "{W}/out"],
         ["house_0000"], setup=lambda w: (copy("scenes", w), copy("scenes/house_0000", w, "other/house_0000")))
    case("report_not_bench", ["report", "{W}/nothing", "--out", "{W}/out/report.md"], ["nothing"],
         setup=lambda w: os.makedirs(os.path.join(w, "nothing")))
    case("export_missing_data", ["export", "{W}/nothing", "--format", "avd", "--out", "{W}/out"], ["nothing"])
    case("train_data_missing", ["train", "--data", "{W}/nothing", "--split", "{W}/split.json", "--out", "{W}/out"],
         ["nothing"], setup=lambda w: copy("split.json", w))
    case("bench_out_is_a_file", ["bench", "--data", "{W}/data", "--split", "{W}/split.json", "--agent", "random",
                                 "--tasks-per-group", "3", "--out", "{W}/file/out"], ["--out"],
         setup=lambda w: (copy("data", w), copy("split.json", w), write(os.path.join(w, "file"), "x")))


def replace_cases():
    """Writers that would replace earlier results refuse without --force; outputs of the wrong
    kind, a folder where a file is asked for and mistyped flags get a line that says what to do."""
    bench = ["bench", "--data", "{W}/data", "--split", "{W}/split.json", "--agent", "random",
             "--tasks-per-group", "3"]
    def bench_inputs(w):
        copy("data", w)
        copy("split.json", w)
    case("replace_bench_out", bench + ["--out", "{W}/bench"], ["--out", "bench: holds", "--force"],
         setup=lambda w: (bench_inputs(w), copy("bench", w)))
    case("replace_bench_merge_out", ["bench", "merge", "{W}/shard0", "{W}/shard1", "--out", "{W}/bench"],
         ["--out", "bench: holds", "--force"], setup=lambda w: (copy("shard0", w), copy("shard1", w), copy("bench", w)))
    case("replace_render_dataset", ["render", "{W}/scenes/house_0000", "--out", "{W}/data"],
         ["--out", "house_0000.h5: exists", "--force", "--resume"], setup=lambda w: (copy("scenes", w), copy("data", w)))
    case("replace_generate_scene", ["scenes", "generate", "--out", "{W}/scenes", "--count", "1", "--catalog", "primitives"],
         ["--out", "house_0000: holds", "--resume"], setup=lambda w: copy("scenes", w))
    case("replace_train_run", ["train", "--data", "{W}/data", "--split", "{W}/split.json", "--preset", "cpu",
                               "--epochs1", "1", "--epochs2", "1", "--out", "{W}/run"],
         ["--out", "checkpoint.pt: exists", "--force", "--resume"],
         setup=lambda w: (bench_inputs(w), copy("run", w)))
    case("replace_export_out", ["export", "{W}/data/house_0000.h5", "--format", "thor-h5", "--out", "{W}/bench"],
         ["--out", "bench: holds", "--force"], setup=lambda w: (copy("data", w), copy("bench", w)))
    case("replace_split_file", ["split", "make", "{W}/data", "--out", "{W}/split.json"], ["--out", "split.json: exists"],
         setup=bench_inputs)
    case("replace_import_scene", ["scenes", "import", "{W}/room.obj", "--out", "{W}/scenes/house_0000"],
         ["--out", "house_0000: holds", "--force"], setup=lambda w: (copy("room.obj", w), copy("scenes", w)))
    case("replace_report_page", ["report", "{W}/bench", "--out", "{W}/page.html"], ["--out", "page.html: exists"],
         setup=lambda w: (copy("bench", w), write(os.path.join(w, "page.html"), "<p>mine</p>")))
    et = ["export-tasks", "{W}/bench/tasks.json", "--data", "{W}/data", "--split", "{W}/split.json"]
    case("replace_export_tasks_file", et + ["--out", "{W}/t.json.gz"], ["--out", "t.json.gz: exists"],
         setup=lambda w: (bench_inputs(w), copy("bench", w), write(os.path.join(w, "t.json.gz"), "x")))
    case("export_tasks_not_gz", et + ["--out", "{W}/out/t.json"], ["--out", "gzip", "json.gz"],
         setup=lambda w: (bench_inputs(w), copy("bench", w)))
    case("report_pdf", ["report", "{W}/bench", "--out", "{W}/out/report.pdf"], ["--out", ".pdf", ".html"],
         setup=lambda w: copy("bench", w))
    case("dataset_info_scene_folder", ["dataset", "info", "{W}/scenes/house_0000"],
         ["house_0000: is a scene folder", "render", ".h5"], setup=lambda w: copy("scenes", w))
    case("dataset_info_data_folder", ["dataset", "info", "{W}/data"], ["data: is a folder of datasets", "house_0000.h5"],
         setup=lambda w: copy("data", w))
    case("bench_scene_dir_missing", bench + ["--scene-dir", "{W}/nothing", "--out", "{W}/out"],
         ["--scene-dir", "nothing: no such folder"], setup=bench_inputs)
    case("flag_mistyped", bench + ["--sucess-angle", "45", "--out", "{W}/out"], ["--sucess-angle", "did you mean --success-angle?"],
         setup=bench_inputs)
    case("flag_mistyped_required", ["scenes", "generate", "--ot", "{W}/out"], ["--out is required", "--ot: did you mean --out?"])
    # The suggestion repeats the flag as typed: an escape in it is shown, not sent to the terminal.
    case("flag_mistyped_escape", bench + ["--sucess-angl\x1be", "45", "--out", "{W}/out"],
         ["\\x1b", "did you mean --success-angle?"], setup=bench_inputs)
    # Ctrl-C and SIGTERM while rendering (512 px: long enough to be caught at work): the partial
    # dataset and the output folder it made are removed, the line says how to resume.
    render = ["render", "{W}/scenes", "--out", "{W}/out/data", "--size", "512", "--jobs", "1"]
    case("interrupt_render_sigint", render, ["0 of 3 datasets are complete", "--resume"],
         setup=lambda w: copy("scenes", w), interrupt=(signal.SIGINT, 3.0))
    case("interrupt_render_sigterm", render, ["0 of 3 datasets are complete", "--resume"],
         setup=lambda w: copy("scenes", w), interrupt=(signal.SIGTERM, 3.0))


IFC_HOUSE = "/usr/share/assimp/models/IFC/AC14-FZK-Haus.ifc"  # assimp-testmodels
STUDY = {"name": "s", "scenes": {"generate": {"--count": 2, "--catalog": "primitives"}},
         "splits": [{"name": "main", "train": 1, "test": 1}], "agents": [],
         "suites": [{"suite": "cross-scene", "agents": ["random"]}]}


def study_file(edit=None):
    def setup(w):
        doc = json.loads(json.dumps(STUDY))
        if edit:
            edit(doc)
        write(os.path.join(w, "s.json"), json.dumps(doc))
    return setup


def shard_edit(fn):
    """The two bench shard fixtures, shard 0's shard.json changed by fn(doc)."""
    def setup(w):
        copy("shard0", w)
        copy("shard1", w)
        p = os.path.join(w, "shard0", "shard.json")
        doc = json.load(open(p))
        fn(doc)
        write(p, json.dumps(doc))
    return setup


def security_cases():
    """Issue 25: names that reach a shell, links out of --out, user patterns, forged shards, markup
    in the report, counts that would take gigabytes."""
    study = ["study", "{W}/s.json", "--out", "{W}/out"]
    case("study_name_newline", study + ["--dry-run"], ["s.json", "name", "must be 1 to 64"],
         setup=study_file(lambda d: d.update(name="s\ntouch pwned")))
    case("study_split_name_slash", study + ["--dry-run"], ["s.json", "splits[0].name"],
         setup=study_file(lambda d: d["splits"][0].update(name="../main")))
    case("study_suite_agent_quote", study + ["--dry-run"], ["s.json", "suites[0].agents[0]"],
         setup=study_file(lambda d: d["suites"][0].update(agents=["ran'dom"])))
    case("study_flag_with_value", study + ["--dry-run"], ["s.json", "render.--out=elsewhere"],
         setup=study_file(lambda d: d.update(render={"--out=elsewhere": "x"})))
    case("study_only_job_empty", study + ["--only-job", ""], ["--only-job"], setup=study_file())
    def jobs_link(w):
        study_file()(w)
        os.makedirs(os.path.join(w, "out"))
        os.makedirs(os.path.join(w, "outside"))
        write(os.path.join(w, "outside", "user.txt"), "keep")
        os.symlink(os.path.join(w, "outside"), os.path.join(w, "out", "jobs"))
    case("study_jobs_folder_is_a_link", study + ["--resume"], ["out/jobs", "symbolic link"], setup=jobs_link)

    mesh = ["scenes", "export-mesh", "{W}/scenes/house_0000", "--out"]
    def fifo(w):
        copy("scenes", w)
        os.mkfifo(os.path.join(w, "pipe.glb"))
    case("export_mesh_to_fifo", mesh + ["{W}/pipe.glb"], ["pipe.glb", "FIFO"], setup=fifo)
    def link(w):
        copy("scenes", w)
        write(os.path.join(w, "user.glb"), "keep")
        os.symlink(os.path.join(w, "user.glb"), os.path.join(w, "out.glb"))
    case("export_mesh_to_link", mesh + ["{W}/out.glb"], ["out.glb", "symbolic link"], setup=link)
    # A device node of the case's own (as root; a copy of /dev/null's): a regression replaces it,
    # never the machine's /dev/null (which mjnav before issue 25 did).
    def device(w):
        copy("scenes", w)
        os.mknod(os.path.join(w, "null"), 0o600 | stat.S_IFCHR, os.makedev(1, 3))
    if os.geteuid() == 0:
        case("export_mesh_to_device", mesh + ["{W}/null"], ["null", "character device"], setup=device)

    imp = ["scenes", "import", "{W}/room.obj", "--out", "{W}/out/room"]
    case("import_exclude_backreference", imp + ["--exclude", "(a)\\1"], ["--exclude", "RE2"],
         setup=lambda w: copy("room.obj", w))
    case("import_exclude_too_long", imp + ["--exclude", "a" * 1001], ["--exclude", "1001 bytes"],
         setup=lambda w: copy("room.obj", w))
    case("import_objects_backreference", imp + ["--objects", "{W}/rules.json"], ["rules.json", "[0].match", "RE2"],
         setup=lambda w: (copy("room.obj", w), write(os.path.join(w, "rules.json"),
                                                     json.dumps([{"match": "(x)\\1", "category": "Couch"}]))))

    # assimp 5.2 dies with SIGSEGV on an IFC polyloop that names a point the file does not have.
    def ifc_missing_id(w):
        lines = open(IFC_HOUSE, "rb").read().split(b"\n")
        k = next(i for i, l in enumerate(lines) if b"IFCPOLYLOOP(" in l)
        head, tail = lines[k].split(b"=", 1)
        lines[k] = head + b"=" + tail.replace(b"((#", b"((#9999999,#", 1)
        write(os.path.join(w, "house.ifc"), b"\n".join(lines))
    if os.path.exists(IFC_HOUSE):
        case("import_ifc_assimp_crash", ["scenes", "import", "{W}/house.ifc", "--out", "{W}/out/house"],
             # "crashed (signal SIGSEGV)"; under AddressSanitizer its report and exit status 1
             ["house.ifc", "assimp", "reading it; the file is malformed"], setup=ifc_missing_id)

    targets = {"Home_001_1": {"Couch": ["000110000010101.jpg"] * 100001}}
    case("import_avd_targets_too_many", ["scenes", "import-avd", "{W}/avd/Home_001_1", "--out", "{W}/out",
                                         "--targets", "{W}/targets.json"], ["targets.json", "more than 100000 images"],
         setup=lambda w: (copy("avd", w), write(os.path.join(w, "targets.json"), json.dumps(targets))))

    def table_script(w):
        copy("bench", w)
        with open(os.path.join(w, "bench", "table.html"), "a") as f:
            f.write("<script>alert(1)</script>\n")
    case("report_table_with_script", ["report", "{W}/bench", "--out", "{W}/out/report.html"],
         ["table.html", "<script>"], setup=table_script)

    merge = ["bench", "merge", "{W}/shard0", "{W}/shard1", "--out", "{W}/out"]
    def first(doc):
        return doc["agents"][0]["episodes"][0][0]
    case("merge_forged_success", merge, ["shard.json", "agents[0].episodes[0][0]", "success"],
         setup=shard_edit(lambda d: first(d).update(success=not first(d)["success"])))
    case("merge_forged_path", merge, ["agents[0].episodes[0][0]", "path_m"],
         setup=shard_edit(lambda d: first(d).update(path_m=first(d)["path_m"] + 0.5)))
    case("merge_forged_states", merge, ["agents[0].episodes[0][0]", "not those its actions lead to"],
         setup=shard_edit(lambda d: first(d)["states"].__setitem__(-1, 0 if first(d)["states"][-1] else 1)))
    case("merge_long_episode", merge, ["agents[0].episodes[0][0].actions", "more than any bench takes"],
         setup=shard_edit(lambda d: first(d).update(actions=[4] * 3000000, states=[0] * 3000001)))
    case("merge_max_steps_huge", merge, ["shard.json", "settings.max_steps"],
         setup=shard_edit(lambda d: d["settings"].update(max_steps=2147483647)))
    case("merge_missing_settings", merge, ["shard.json", "settings", "missing"],
         setup=shard_edit(lambda d: d.pop("settings")))
    case("merge_agent_runs_mismatch", merge, ["shard.json", "agents[0].fingerprints"],
         setup=shard_edit(lambda d: d["agents"][0].update(fingerprints=[])))


def control_cases():
    case("ok_scenes_info", ["scenes", "info", "{W}/scenes/house_0000"], setup=lambda w: copy("scenes", w), control=True)
    case("ok_dataset_info", ["dataset", "info", "{W}/data/house_0000.h5"], setup=lambda w: copy("data", w), control=True)
    case("ok_export_avd", ["export", "{W}/data/house_0000.h5", "--format", "avd", "--out", "{W}/out"],
         setup=lambda w: copy("data", w), control=True)
    case("ok_export_thor", ["export", "{W}/data/house_0000.h5", "--format", "thor-h5", "--out", "{W}/out"],
         setup=lambda w: copy("data", w), control=True)
    case("ok_catalog_primitives", ["catalog", "list", "--catalog", "primitives"], control=True)
    case("ok_catalog_sh3f", ["catalog", "list", "--catalog", "{W}/c.sh3f"],
         setup=lambda w: sh3f(os.path.join(w, "c.sh3f"), SH3F_OK), control=True)
    case("ok_catalog_manifest", ["catalog", "list", "--catalog", "{W}/cat"], control=True,
         setup=lambda w: (write(os.path.join(w, "cat", "manifest.json"), json.dumps({"models": [
             {"id": "t", "file": "box.obj", "category": "Table", "size": [1, 1, 1]}]})),
             write(os.path.join(w, "cat", "box.obj"), box_obj())))
    case("ok_import_avd", ["scenes", "import-avd", "{W}/avd/Home_001_1", "--out", "{W}/out"],
         setup=lambda w: copy("avd", w), control=True)
    case("ok_scenes_import", ["scenes", "import", "{W}/room.obj", "--out", "{W}/out/room"],
         setup=lambda w: copy("room.obj", w), control=True)
    # (a+)+$ against a long name: exponential in std::regex, linear in RE2.
    case("ok_import_exclude_backtracking", ["scenes", "import", "{W}/room.obj", "--out", "{W}/out/room",
                                            "--exclude", "(a+)+$"], control=True,
         setup=lambda w: write(os.path.join(w, "room.obj"), "o " + "a" * 60 + "b\n" + room_obj(4, 3)))
    case("ok_merge_shards", ["bench", "merge", "{W}/shard0", "{W}/shard1", "--out", "{W}/out"], control=True,
         setup=lambda w: (copy("shard0", w), copy("shard1", w)))
    case("ok_bench_tasks", ["bench", "--data", "{W}/data", "--split", "{W}/split.json", "--agent", "random",
                            "--tasks", "{W}/bench/tasks.json", "--out", "{W}/out"], control=True,
         setup=lambda w: (copy("data", w), copy("split.json", w), copy("bench", w)))
    case("ok_bench_neonav", ["bench", "--data", "{W}/data", "--split", "{W}/split.json", "--agent",
                             "neonav:{W}/run", "--tasks", "{W}/bench/tasks.json", "--out", "{W}/out"], control=True,
         setup=lambda w: (copy("data", w), copy("split.json", w), copy("bench", w), copy("run", w)))
    case("ok_train_resume_done", ["train", "--data", "data", "--split", "split.json", "--preset", "cpu",
                                  "--epochs1", "1", "--epochs2", "1", "--optimizer", "adam", "--out", "run",
                                  "--resume"], control=True,
         setup=lambda w: (copy("data", w), copy("split.json", w), copy("run", w)))
    case("ok_split_make", ["split", "make", "{W}/data", "--train", "2", "--test", "1", "--targets-per-scene", "2",
                           "--out", "{W}/out/split.json"], setup=lambda w: copy("data", w), control=True)
    case("ok_seed_max", ["scenes", "generate", "--out", "{W}/out", "--catalog", "primitives", "--kind", "kitchen",
                         "--seed", "18446744073709551615"], control=True)


# ---------------------------------------------------------------- running

def snapshot(root):
    """Every path under root with its kind and content hash."""
    out = {}
    for base, dirs, files in os.walk(root):
        for d in dirs:
            out[os.path.relpath(os.path.join(base, d), root)] = "dir"
        for f in files:
            p = os.path.join(base, f)
            if os.path.islink(p):
                out[os.path.relpath(p, root)] = "link " + os.readlink(p)
                continue
            if not stat.S_ISREG(os.lstat(p).st_mode):
                out[os.path.relpath(p, root)] = "special %o" % stat.S_IFMT(os.lstat(p).st_mode)
                continue
            h = hashlib.sha1()
            with open(p, "rb") as fh:
                for block in iter(lambda: fh.read(1 << 20), b""):
                    h.update(block)
            out[os.path.relpath(p, root)] = h.hexdigest()
    return out


def run_measured(args, cwd, env, interrupt=None):
    """Runs args; returns (exit code, negative for a signal; stderr; timed out; peak RSS in MB).
    interrupt: (signal, seconds) sends that signal after that time."""
    with tempfile.TemporaryFile() as out, tempfile.TemporaryFile() as err:
        p = subprocess.Popen(args, cwd=cwd, stdout=out, stderr=err, env=env)
        killed = []
        timer = threading.Timer(TIMEOUT_S, lambda: (killed.append(1), p.kill()))
        timer.start()
        poke = threading.Timer(interrupt[1], lambda: p.send_signal(interrupt[0])) if interrupt else None
        if poke:
            poke.start()
        _, status, usage = os.wait4(p.pid, 0)
        timer.cancel()
        if poke:
            poke.cancel()
        p.returncode = os.waitstatus_to_exitcode(status)
        err.seek(0)
        return p.returncode, err.read().decode(errors="replace"), bool(killed), usage.ru_maxrss // 1024


def run_case(mjnav, c, cases_dir):
    w = os.path.join(cases_dir, c.name)
    shutil.rmtree(w, ignore_errors=True)
    os.makedirs(w)
    if c.setup:
        c.setup(w)
    before = snapshot(w)
    args = [a.replace("{W}", w) for a in c.args]
    env = dict(os.environ, MJNAV_CACHE_DIR=os.path.join(cases_dir, "..", "cache"))
    returncode, stderr, timed_out, rss_mb = run_measured([mjnav] + args, w, env, c.interrupt)
    if timed_out:
        return "hang: no exit within %d s" % TIMEOUT_S
    if rss_mb > MAX_RSS_MB:
        return "memory: %d MB at its peak, over the corpus limit of %d MB" % (rss_mb, MAX_RSS_MB)
    if returncode < 0:
        return "crash: signal %s\n%s" % (signal.Signals(-returncode).name, stderr[-1500:])
    if "ERROR: AddressSanitizer" in stderr or "runtime error:" in stderr or "LeakSanitizer" in stderr:
        return "sanitizer finding:\n%s" % stderr[-3000:]
    if c.control:
        return None if returncode == 0 else "control failed (exit %d):\n%s" % (returncode, stderr[-1500:])
    problems = []
    lines = [l for l in stderr.replace("\r", "\n").split("\n") if l.strip()]
    prefix = ERROR_PREFIX
    if c.interrupt:
        prefix = "mjnav: interrupted (SIGINT):" if c.interrupt[0] == signal.SIGINT else "mjnav: stopped (SIGTERM):"
        if returncode != 128 + int(c.interrupt[0]):
            problems.append("exit %d after %s, expected %d" % (returncode, c.interrupt[0].name, 128 + int(c.interrupt[0])))
    elif returncode == 0:
        problems.append("exit 0 on bad input")
    errors = [l for l in lines if l.startswith(prefix)]
    if len(errors) != 1:
        problems.append("%d lines start with '%s'" % (len(errors), prefix))
    elif lines[-1] != errors[0]:
        problems.append("the error line is not the last line of stderr")
    line = errors[0] if errors else ""
    for want in c.expect:
        if want not in line.replace(w + "/", ""):
            problems.append("the error line lacks '%s'" % want)
    after = snapshot(w)
    if after != before:
        added = sorted(set(after) - set(before))
        removed = sorted(set(before) - set(after))
        changed = sorted(k for k in before if k in after and before[k] != after[k])
        problems.append("the case folder changed: added %s, removed %s, changed %s" % (added[:5], removed[:5], changed[:5]))
    if problems:
        return "; ".join(problems) + "\n    stderr: " + "\n    ".join(lines[-3:])
    shutil.rmtree(w, ignore_errors=True)  # keep only failing cases for a look
    return None


# ---------------------------------------------------------------- fuzz seeds

# reader -> (the corpus groups whose inputs seed it, the file name it reads, the valid fixtures)
SEED_READERS = {
    "scene_json": (["scene_json_cases"], "scene.json", ["scenes/house_0000/scene.json", "small/bathroom_0000/scene.json"]),
    "navgraph_json": (["navgraph_cases"], "navgraph.json",
                      ["scenes/house_0000/navgraph.json", "small/bathroom_0000/navgraph.json"]),
    "split_json": (["split_cases"], "split.json", ["split.json"]),
    "tasks_json": (["tasks_cases"], "tasks.json", ["bench/tasks.json"]),
    "avd_annotations": (["avd_cases"], "annotations.json", ["avd_small/Home_001_1/annotations.json"]),
    "java_properties": (["sh3f_cases"], ".sh3f", []),
    "study_json": (["security_cases"], "s.json", []),
    "texture": ([], ".png", []),
    "join_record": ([], "", []),
}
MAX_SEED_BYTES = 1 << 16  # the fuzzers' -max_len


def seed_bytes(path, name):
    if name != ".sh3f":
        with open(path, "rb") as f:
            return [f.read()]
    try:
        with zipfile.ZipFile(path) as z:
            return [z.read("PluginFurnitureCatalog.properties")]
    except (zipfile.BadZipFile, KeyError):
        return []


def write_seeds(out):
    scratch = os.path.join(out, "scratch")
    for reader, (groups, name, fixtures) in SEED_READERS.items():
        seeds = set()
        for rel in fixtures:
            seeds.update(seed_bytes(os.path.join(FIX, rel), name))
        if reader == "study_json":
            studies = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "studies")
            for f in sorted(os.listdir(studies)):
                seeds.update(seed_bytes(os.path.join(studies, f), name))
        if reader == "texture":
            seeds.update({png_bytes(8, 8), png_bytes(300, 200), png_bytes(4, 4, gray16=True)})
        if reader == "join_record":
            seeds.add(json.dumps({"world": 2, "software_version": "0.1.0",
                                  "config": {"batch": 64, "lr2": 0.001, "agent": "neonav"}}).encode())
        if reader == "java_properties":
            seeds.add(SH3F_OK.encode())
            for f in sorted(os.listdir("/usr/share/sweethome3d/furniture")):
                seeds.update(seed_bytes(os.path.join("/usr/share/sweethome3d/furniture", f), name))
        for c in CASES:
            if c.group not in groups or not c.setup:
                continue
            shutil.rmtree(scratch, ignore_errors=True)
            os.makedirs(scratch)
            c.setup(scratch)
            for base, _, files in os.walk(scratch):
                for f in files:
                    if f == name or (name.startswith(".") and f.endswith(name)):
                        seeds.update(seed_bytes(os.path.join(base, f), name))
        folder = os.path.join(out, reader)
        os.makedirs(folder, exist_ok=True)
        kept = [s for s in seeds if len(s) <= MAX_SEED_BYTES]
        for s in kept:
            with open(os.path.join(folder, hashlib.sha1(s).hexdigest()), "wb") as f:
                f.write(s)
        print("seeds: %-16s %3d files (%d over %d bytes left out)" % (reader, len(kept), len(seeds) - len(kept),
                                                                      MAX_SEED_BYTES))
    shutil.rmtree(scratch, ignore_errors=True)


def report(k, total, c, problem, failures):
    status = "ok" if problem is None else "FAIL"
    print("[%3d/%3d] %-4s %s" % (k + 1, total, status, c.name), flush=True)
    if problem:
        print("    " + problem, flush=True)
        failures.append(c.name)


def main():
    global FIX
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("mjnav")
    parser.add_argument("work")
    parser.add_argument("--only", default="")
    parser.add_argument("--list", action="store_true")
    parser.add_argument("--seeds", default="", help="write fuzz seeds into this folder instead of running")
    parser.add_argument("--jobs", type=int, default=1, help="cases run at a time")
    parser.add_argument("--max-rss-mb", type=int, default=MAX_RSS_MB, help="peak memory a case may take")
    a = parser.parse_args()
    globals()["MAX_RSS_MB"] = a.max_rss_mb
    for make in [cli_cases, scene_json_cases, navgraph_cases, catalog_cases, sh3f_cases, mesh_import_cases,
                 hdf5_cases, avd_cases, split_cases, tasks_cases, checkpoint_cases, misc_cases, security_cases,
                 replace_cases, control_cases]:
        first = len(CASES)
        make()
        for c in CASES[first:]:
            c.group = make.__name__
    bad = [c for c in CASES if not c.control]
    print("corpus: %d bad-input cases, %d valid controls" % (len(bad), len(CASES) - len(bad)))
    if a.list:
        for c in CASES:
            print(c.name)
        return 0
    mjnav = os.path.abspath(a.mjnav)
    FIX = os.path.join(os.path.abspath(a.work), "fixtures")
    build_fixtures(mjnav, FIX)
    if a.seeds:
        write_seeds(os.path.abspath(a.seeds))
        return 0
    cases_dir = os.path.join(os.path.abspath(a.work), "cases")
    os.makedirs(cases_dir, exist_ok=True)
    failures = []
    selected = [c for c in CASES if a.only in c.name]
    with concurrent.futures.ThreadPoolExecutor(max(1, a.jobs)) as pool:
        problems = pool.map(lambda c: run_case(mjnav, c, cases_dir), selected)
        for k, (c, problem) in enumerate(zip(selected, problems)):
            report(k, len(selected), c, problem, failures)
    print("corpus: %d of %d cases passed" % (len(selected) - len(failures), len(selected)))
    if failures:
        print("failed: " + " ".join(failures))
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main())
