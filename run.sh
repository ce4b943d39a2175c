#!/usr/bin/env bash
# mjnav's one entry point: ./run.sh build | test | install | sanitize | fuzz [SECONDS] | demo
# Works as root on a fresh Debian 12 machine: installs what is missing, then builds.
set -euo pipefail
cd "$(dirname "$0")"

PACKAGES=(
  cmake ninja-build g++ ccache pkg-config
  libmujoco-dev libqhull-dev libassimp-dev libzip-dev libmeshoptimizer-dev libeigen3-dev libre2-dev
  nlohmann-json3-dev libcli11-dev catch2 libstb-dev
  libosmesa6-dev libhdf5-dev libmatio-dev libpng-dev libssl-dev
  python3-h5py python3-scipy python3-numpy python3-pil python3-torch python3-dev pybind11-dev
  libtorch-dev libopenblas0-pthread libgloo-dev slurm-wlm munge
  sweethome3d-furniture assimp-testmodels
  chromium
)
# Only for ./run.sh fuzz: clang and its libFuzzer runtime.
FUZZ_PACKAGES=(clang libclang-rt-14-dev)
JOBS="${MJNAV_JOBS:-2}"

say() { printf '\n==> %s\n' "$*"; }

install_packages() {
  local missing=() wanted=("${PACKAGES[@]}" "$@")
  for p in "${wanted[@]}"; do
    dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
  done
  if [ ${#missing[@]} -eq 0 ]; then
    say "All ${#wanted[@]} Debian packages are installed"
    return
  fi
  say "Installing missing Debian packages: ${missing[*]}"
  local sudo=""
  [ "$(id -u)" -eq 0 ] || sudo="sudo"
  $sudo apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -qq --no-install-recommends "${missing[@]}"
}

build() {
  install_packages
  say "Configuring (CMake, Ninja, Release) in build/"
  cmake -S . -B build -G Ninja -DCMAKE_BUILD_TYPE=Release > build.log 2>&1 || { cat build.log; exit 1; }
  say "Building with $JOBS jobs"
  cmake --build build -j "$JOBS"
  say "Built build/bin/mjnav"
}

run_tests() {
  build
  say "Running the tests (ctest)"
  ctest --test-dir build --output-on-failure -j "$JOBS"
}

# A second build with AddressSanitizer + UndefinedBehaviorSanitizer (build-asan/): the CLI under
# the bad-input corpus, and the unit tests of core, scenes and dataset. Any finding fails.
sanitize() {
  install_packages
  say "Configuring the sanitizer build (ASan + UBSan) in build-asan/"
  # -O1 and line tables only (-g1): symbolised reports at a fraction of a -O2 -g build's time.
  cmake -S . -B build-asan -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo -DMJNAV_SANITIZE=ON \
    -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O1 -g1 -DNDEBUG" \
    > build-asan.log 2>&1 || { cat build-asan.log; exit 1; }
  say "Building mjnav and the core, scenes and dataset tests with $JOBS jobs"
  cmake --build build-asan -j "$JOBS" --target mjnav core_tests scenes_tests dataset_tests
  # Leaks are not checked: OSMesa and MuJoCo keep process-lifetime allocations.
  export ASAN_OPTIONS=detect_leaks=0:abort_on_error=0:halt_on_error=1
  export UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1
  export MJNAV_SOURCE_DIR="$PWD"
  for t in core_tests scenes_tests dataset_tests; do
    say "Sanitizer run: $t"
    "build-asan/bin/$t"
  done
  say "Sanitizer run: the bad-input corpus ($JOBS cases at a time)"
  # AddressSanitizer's shadow memory and quarantine take several times a release build's memory.
  /usr/bin/python3 tests/corpus/corpus.py build-asan/bin/mjnav build-asan/corpus --jobs "$JOBS" --max-rss-mb 8192
}

# libFuzzer targets of the readers (tests/fuzz, a clang build in build-fuzz/), seeded from the
# bad-input corpus, each for SECONDS (default 600); two run at a time. Any finding fails.
fuzz() {
  local seconds="${1:-600}"
  build
  install_packages "${FUZZ_PACKAGES[@]}"
  say "Configuring the fuzz build (clang, libFuzzer, ASan + UBSan) in build-fuzz/"
  CC=clang CXX=clang++ cmake -S . -B build-fuzz -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo \
    -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O1 -g1 -DNDEBUG" -DMJNAV_FUZZ=ON -DMJNAV_BUILD_TESTS=OFF \
    > build-fuzz.log 2>&1 || { cat build-fuzz.log; exit 1; }
  cmake --build build-fuzz -j "$JOBS" --target fuzzers
  say "Fuzzing each reader for $seconds s"
  # The seeds come from the corpus's fixtures: those of the test run when it made them.
  mkdir -p build/fuzz
  if [ -L build/fuzz/fixtures ] || [ ! -e build/fuzz/fixtures ]; then
    ln -sfn ../cli_test_out/corpus/fixtures build/fuzz/fixtures
  fi
  mkdir -p build/cli_test_out/corpus/fixtures
  tests/fuzz/run_fuzzers.sh build-fuzz/bin build/bin/mjnav build/fuzz "$seconds"
}

demo() {
  build
  local out=results/latest
  local mjnav=build/bin/mjnav
  say "Demo: generating 8 default houses with their maps into $out/scenes"
  # The demo's own folder: a rerun starts it again (mjnav's writers refuse to replace results).
  rm -rf "$out/scenes" "$out/split.json" "$out/report.html" "$out/report.md"
  mkdir -p "$out"
  $mjnav scenes generate --out "$out/scenes" --count 8 --seed 0
  for scene in "$out"/scenes/*/; do
    $mjnav scenes info "$scene"
  done
  say "Demo: rendering every grid view (64x64 RGB, depth, segmentation) into $out/data"
  rm -rf "$out/data"
  $mjnav render "$out"/scenes/*/ --out "$out/data" --size 64
  $mjnav dataset info "$out/data/house_0000.h5"
  $mjnav dataset show "$out/data/house_0000.h5" --state 40 --out "$out/contact_sheet.png"
  say "Demo: a split (6 training houses, 2 test houses, 5 target views each) and a cpu NeoNav"
  $mjnav split make "$out/data" --train 6 --test 2 --targets-per-scene 5 --seed 0 --out "$out/split.json"
  # --schedule cpu: Adam at 1e-3 and short schedules so the demo trains in minutes; `mjnav train`
  # defaults to the paper's recipes (docs/PROTOCOL.md).
  rm -rf "$out/runs" "$out/bench"
  $mjnav train --data "$out/data" --split "$out/split.json" --schedule cpu --preset cpu --modality depth \
    --stage1-accuracy 0.7 --seed 0 --out "$out/runs/neonav_cpu_seed0"
  local baseline
  for baseline in td-a3c td-a3c-u gated-lstm-a3c i2a; do
    say "Demo: $baseline (cpu schedule) on the NeoNav run's frozen encoder"
    $mjnav train --agent "$baseline" --data "$out/data" --split "$out/split.json" --schedule cpu \
      --encoder "$out/runs/neonav_cpu_seed0" --seed 0 --out "$out/runs/${baseline}_cpu_seed0"
  done
  say "Demo: TD-Semantic (cpu schedule; per-category masks from the rendered segmentation)"
  $mjnav train --agent td-semantic --data "$out/data" --split "$out/split.json" --schedule cpu --seed 0 \
    --out "$out/runs/td-semantic_cpu_seed0"
  say "Demo: NeoNav-Semantic (a category label as the goal)"
  $mjnav train --agent neonav-semantic --data "$out/data" --split "$out/split.json" --schedule cpu \
    --preset cpu --modality depth --stage1-accuracy 0.7 --seed 0 --out "$out/runs/neonav_semantic_cpu_seed0"
  local agents=(--agent random --agent oracle --agent "neonav:$out/runs/neonav_cpu_seed0")
  for baseline in td-a3c td-a3c-u gated-lstm-a3c i2a; do
    agents+=(--agent "$baseline:$out/runs/${baseline}_cpu_seed0")
  done
  # 300 tasks per group (the paper's protocol: 1000) keep eight agents on four suites in minutes.
  local tasks=(--tasks-per-group 300)
  for stop in on off; do
    say "Demo: random, oracle, NeoNav and the baselines on the cross-scene suite, stop $stop"
    $mjnav bench --data "$out/data" --split "$out/split.json" --suite cross-scene "${agents[@]}" \
      "${tasks[@]}" --stop "$stop" --seed 0 --scene-dir "$out/scenes" --out "$out/bench/cross_scene_stop_$stop"
  done
  for stop in on off; do
    say "Demo: the cross-target suite (novel targets in the training houses), stop $stop"
    $mjnav bench --data "$out/data" --split "$out/split.json" --suite cross-target "${agents[@]}" \
      "${tasks[@]}" --stop "$stop" --seed 0 --scene-dir "$out/scenes" --out "$out/bench/cross_target_stop_$stop"
  done
  for stop in on off; do
    say "Demo: semantic goals (random, oracle, TD-Semantic and NeoNav-Semantic), stop $stop"
    $mjnav bench --data "$out/data" --split "$out/split.json" --suite semantic --agent random --agent oracle \
      --agent "td-semantic:$out/runs/td-semantic_cpu_seed0" \
      --agent "neonav-semantic:$out/runs/neonav_semantic_cpu_seed0" "${tasks[@]}" --stop "$stop" --seed 0 --scene-dir "$out/scenes" \
      --out "$out/bench/semantic_stop_$stop"
  done
  $mjnav report "$out"/bench/*/ --out "$out/report.html"
  $mjnav report "$out"/bench/*/ --out "$out/report.md"
  say "Done. Open $out/report.html in a browser: the tables, curves, trajectory maps, training"
  echo "    curves and datasets on one page (report.md: the same in Markdown); $out/scenes/*/map.png"
  echo "    for the houses, $out/contact_sheet.png for the views at one node, $out/data/*.h5 with h5py,"
  echo "    any scene.xml with MuJoCo's simulate, $out/runs/*/log.csv for every loss term and the"
  echo "    baselines' training SR and SPL (and their training_curves.svg); every episode is in"
  echo "    $out/bench/*/results.json"
}

# ./run.sh install: build, then the mjnav executable and Python package under /usr/local (or
# $MJNAV_PREFIX), where `mjnav` and `python3 -c 'import mjnav'` find them.
install_mjnav() {
  build
  local prefix="${MJNAV_PREFIX:-/usr/local}" sudo=""
  [ "$(id -u)" -eq 0 ] || [ -w "$prefix" ] || sudo=sudo
  say "Installing into $prefix"
  $sudo cmake --install build --prefix "$prefix"
  say "Installed $prefix/bin/mjnav and the Python package mjnav"
}

# ./run.sh study NAME: studies/NAME.json into results/studies/NAME/, resumable (run it again).
study() {
  build
  local name="${1:?usage: ./run.sh study NAME (studies/NAME.json)}"
  build/bin/mjnav study "studies/$name.json" --out "results/studies/$name" --resume
}

case "${1:-}" in
  build) build ;;
  study) study "${2:-}" ;;
  test) run_tests ;;
  install) install_mjnav ;;
  sanitize) sanitize ;;
  fuzz) fuzz "${2:-600}" ;;
  demo) demo ;;
  *)
    echo "usage: ./run.sh build | test | install | sanitize | fuzz [SECONDS] | demo | study NAME" >&2
    echo "  build  install missing Debian packages (apt-get), configure and build (Release)" >&2
    echo "  test   build, then run every test through ctest" >&2
    echo "  install  build, then install the mjnav executable and Python package under /usr/local" >&2
    echo "         (MJNAV_PREFIX=DIR for another prefix; python3 -c 'import mjnav' finds them there)" >&2
    echo "  sanitize  build with ASan + UBSan (build-asan/), run the corpus and the core, scenes and" >&2
    echo "         dataset tests under it" >&2
    echo "  fuzz [SECONDS]  build the libFuzzer targets with clang (build-fuzz/) and fuzz each reader" >&2
    echo "         for SECONDS (default 600), seeded from the bad-input corpus" >&2
    echo "  demo   build, then run the default job (8 houses, maps, rendered datasets, a contact sheet," >&2
    echo "         a split, a trained cpu NeoNav, scores, curves, maps and a report into results/latest/)" >&2
    echo "  study NAME  build, then run studies/NAME.json (tiny, paper-cpu, paper) into results/studies/NAME/;" >&2
    echo "         interrupted, run it again: finished jobs are kept, a training continues" >&2
    exit 2 ;;
esac
