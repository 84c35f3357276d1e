#!/usr/bin/env bash
# Builds and runs the benchmarks (tests/bench) and times a warm `dusk bake` of the default scene.
# Prints numbers; targets are in the README. Env: RUNS (warm-bake repetitions, default 20).
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/deps.sh
scripts/build.sh -DDUSK_BUILD_BENCH=ON >/dev/null
build=${BUILD_DIR:-build}
"$build/tests/bench/dusk_bench_store" --benchmark_min_time=0.2
"$build/tests/bench/dusk_bench_diff" --benchmark_min_time=0.2

cache=$(mktemp -d)
trap 'rm -rf "$cache"' EXIT
"$build/cli/dusk" --cache "$cache" bake -q
runs=${RUNS:-20}
python3 - "$build/cli/dusk" "$cache" "$runs" <<'PY'
import subprocess, sys, time, statistics
dusk, cache, runs = sys.argv[1], sys.argv[2], int(sys.argv[3])
times = []
for _ in range(runs):
    t = time.perf_counter()
    subprocess.run([dusk, "--cache", cache, "bake", "-q"], check=True)
    times.append((time.perf_counter() - t) * 1000)
print(f"warm dusk bake (default scene, everything cached): median {statistics.median(times):.1f} ms, "
      f"min {min(times):.1f} ms, max {max(times):.1f} ms over {runs} runs (target < 100 ms)")
PY

# dusk diff on two 1920x1080 RGBA half EXRs, reading included.
oiiotool --pattern noise:type=gaussian:mean=0.5:stddev=0.2:seed=1 1920x1080 4 -d half -o "$cache/a.exr"
oiiotool "$cache/a.exr" --addc 0.001 -d half -o "$cache/b.exr"
python3 - "$build/cli/dusk" "$cache" <<'PY'
import subprocess, sys, time, statistics
dusk, d = sys.argv[1], sys.argv[2]
for label, extra, runs, target in (("", [], 10, " (target < 150 ms)"), (" --metric flip", ["--metric", "flip"], 3, ""),
                                   (" --metric flip --flip-mode hdr", ["--metric", "flip", "--flip-mode", "hdr"], 3, "")):
    times = []
    for _ in range(runs):
        t = time.perf_counter()
        subprocess.run([dusk, "diff", f"{d}/a.exr", f"{d}/b.exr", "-q", "--flip-fail", "1", "--fail", "1", "--hardfail", "1"] + extra, check=True)
        times.append((time.perf_counter() - t) * 1000)
    print(f"dusk diff{label}, 1920x1080 RGBA half EXR pair: median {statistics.median(times):.0f} ms over {runs} runs{target}")
PY
