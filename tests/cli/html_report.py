#!/usr/bin/env python3
"""usage: html_report.py MJNAV WORKDIR

`mjnav report --out report.html` opened in headless Chromium (Debian's chromium), as a reader
would: it loads without console errors, every image and SVG has a size on the page, nothing is
fetched from the network, the sections come in the paper's order (stop on before stop off), and a
screenshot shows the page. The tables are checked against results.json's episodes."""
import json
import os
import re
import shutil
import subprocess
import sys

from PIL import Image

mjnav, work = (os.path.abspath(a) for a in sys.argv[1:3])
shutil.rmtree(work, ignore_errors=True)
os.makedirs(work)
os.chdir(work)
CHROMIUM = shutil.which("chromium") or sys.exit("chromium is not installed (./run.sh installs it)")


def run(*args):
    p = subprocess.run([mjnav, *args], capture_output=True, text=True)
    if p.returncode != 0:
        sys.exit("mjnav %s failed:\n%s" % (" ".join(args), p.stderr))
    return p.stdout


run("scenes", "generate", "--out", "scenes", "--count", "3", "--seed", "4", "--catalog", "primitives", "--rooms", "3:3")
# scenes map without --out redraws the scene folder's own map.png.
os.remove("scenes/house_0000/map.png")
assert run("scenes", "map", "scenes/house_0000").strip() == "scenes/house_0000/map.png"
assert Image.open("scenes/house_0000/map.png").size[0] > 200
run("render", "scenes/house_0000", "scenes/house_0001", "scenes/house_0002", "--out", "data", "--size", "32")
run("split", "make", "data", "--train", "1", "--test", "2", "--targets-per-scene", "4", "--out", "split.json")
for stop in ("off", "on"):  # written in the wrong order on purpose; stop on with the real walls
    run("bench", "--data", "data", "--split", "split.json", "--agent", "random", "--agent", "oracle",
        "--stop", stop, "--tasks-per-group", "10", "--maps", "2", "--out", "bench_" + stop,
        *(["--scene-dir", "scenes"] if stop == "on" else []))
maps = {stop: open(os.path.join("bench_" + stop, "maps", sorted(os.listdir("bench_" + stop + "/maps"))[0])).read()
        for stop in ("on", "off")}
assert 'fill="#444"' in maps["on"] and 'fill="#444"' not in maps["off"], "maps: real walls only with --scene-dir"
# Legends name the agents as the tables do; labels are at least 14 px in the SVG.
for picture in (maps["on"], open("bench_on/curve_steps.svg").read()):
    assert "Random Walk" in picture and "Oracle (fewest actions)" in picture and ">random<" not in picture, picture[-600:]
sizes = [float(x) for x in re.findall(r'font-size="([0-9.]+)"', maps["on"])]
assert sizes and min(sizes) >= 14, sizes
run("bench", "--data", "data", "--split", "split.json", "--agent", "random", "--suite", "semantic",
    "--tasks-per-group", "5", "--out", "bench_semantic")
run("report", "bench_semantic", "bench_off", "bench_on", "--out", "report.html")
page = open("report.html", encoding="utf-8").read()

# Self-contained: no URL but the SVG namespace, no file reference.
refs = re.findall(r'(?:src|href)="([^"#][^"]*)"', page)
assert all(r.startswith(("data:image/png;base64,", "data:image/svg+xml;base64,")) for r in refs), \
    [r[:40] for r in refs if not r.startswith("data:")]
# The folders' SVGs are images, never inline markup: only the page's own picture check is a script.
assert page.count("<svg") == 0 and page.count("<script") == 1, (page.count("<svg"), page.count("<script"))
assert not re.search(r"https?://(?!www\.w3\.org/2000/svg)", page), "the page names a URL"
# The paper's order: cross-scene stop on, stop off, then the semantic goals.
order = [page.index(t) for t in ("<h2>Cross-scene, stop on", "<h2>Cross-scene, stop off", "<h2>Semantic goals")]
assert order == sorted(order), order
# Tables as the paper prints them, from the episodes.
results = json.load(open("bench_on/results.json"))
random = [a for a in results["agents"] if a["agent"] == "random"][0]["episodes"]
sr = 100.0 * sum(e["success"] for e in random) / len(random)
assert re.search(r"<th>Random Walk</th>(<td>[^<]*</td>)*<td>%.1f / [0-9.]+</td></tr>" % sr, page), sr
assert "<th>Oracle (fewest actions)</th><td>100.0 / 100.0</td>" in page
assert "Semantic goals" in page and "<th>Avg.</th>" in page
scenes = re.search(r"<caption>(\d+) (scenes?)</caption>", page)  # "1 scene", "2 scenes"
assert scenes and (scenes.group(2) == "scene") == (scenes.group(1) == "1"), scenes
# Which SPL each table holds, said in the tables; the threshold curve (run with stop off) once.
assert page.count("SR / SPL in actions</caption>") == 2 and page.count(": metric SPL</caption>") == 3, page.count("metric SPL")
assert page.count('alt="Success over the distance threshold') == 1 and "the same curve as in" in page
info = json.load(open("bench_on/run_info.json"))
assert info["command"].startswith("mjnav bench --data data --split split.json --agent random --agent oracle"), info["command"]
assert info["scenes"] and all(s["scene_hash"] in page for s in info["scenes"])

# A folder whose SVG carries a script and whose table.html carries markup (forged, or written by
# another tool): the SVG still shows as an image that runs nothing, the table is refused.
shutil.copytree("bench_on", "bench_evil")
with open("bench_evil/curve_steps.svg") as f:
    svg = f.read()
with open("bench_evil/curve_steps.svg", "w") as f:
    f.write(svg.replace("</svg>", '<script>document.title="pwned"</script></svg>').replace("<svg ", '<svg onload="alert(1)" ', 1))
run("report", "bench_evil", "--out", "evil.html")
evil = open("evil.html", encoding="utf-8").read()
assert "pwned" not in evil and "onload" not in evil and evil.count("<script") == 1
with open("bench_evil/table.html", "a") as f:
    f.write('<img src=x onerror="alert(1)">\n')
p = subprocess.run([mjnav, "report", "bench_evil", "--out", "evil2.html"], capture_output=True, text=True)
assert p.returncode == 1 and "table.html: markup '<img src=x" in p.stderr and not os.path.exists("evil2.html"), p.stderr

# Chromium: the DOM after load carries the page's own picture check.
url = "file://" + os.path.join(work, "report.html")
flags = ["--headless", "--no-sandbox", "--disable-gpu", "--no-first-run", "--disable-extensions",
         "--user-data-dir=" + os.path.join(work, "chromium-profile"), "--enable-logging=stderr", "--v=0",
         "--virtual-time-budget=10000"]
p = subprocess.run([CHROMIUM, *flags, "--window-size=1280,900", "--dump-dom", url], capture_output=True, text=True, timeout=300)
assert p.returncode == 0, p.stderr[-2000:]
body = re.search(r"<body[^>]*>", p.stdout)
assert body, p.stdout[:500]
pictures = re.search(r'data-pictures="(\d+)"', body.group(0))
broken = re.search(r'data-broken="([^"]*)"', body.group(0))
assert pictures and broken, "the page's load handler did not run: " + body.group(0)
expected = page.count("<svg") + page.count("<img")
assert int(pictures.group(1)) == expected >= 8, (pictures.group(1), expected)
assert broken.group(1) == "", "pictures with no size on the page: " + broken.group(1)
# At 1280 px nothing is wider than the window (wide tables scroll in their box), and the maps
# are shown at a size where their 14 px labels stay at least 12 px.
width = re.search(r'data-scroll-width="(\d+)"', body.group(0))
scale = re.search(r'data-map-scale="([0-9.]+)"', body.group(0))
assert width and int(width.group(1)) <= 1280, body.group(0)
assert scale and 14 * float(scale.group(1)) >= 12, body.group(0)
console = [l for l in p.stderr.splitlines() if "CONSOLE" in l]
errors = [l for l in console if "Uncaught" in l or "rror" in l]
assert not errors, errors

shot = os.path.join(work, "report.png")
p = subprocess.run([CHROMIUM, *flags, "--window-size=1200,2400", "--screenshot=" + shot, url],
                   capture_output=True, text=True, timeout=300)
assert p.returncode == 0 and os.path.exists(shot), p.stderr[-2000:]
image = Image.open(shot).convert("L")
lo, hi = image.getextrema()
assert image.size == (1200, 2400) and hi - lo > 100, (image.size, lo, hi)
print("ok: report.html (%d kB) loads in %s with %d pictures, none broken, no console errors; screenshot %s"
      % (len(page) // 1024, os.path.basename(CHROMIUM), expected, shot))
