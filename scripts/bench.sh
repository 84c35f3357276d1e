#!/usr/bin/env bash
# Builds and runs the benchmarks and prints their numbers (targets in the README):
#   scripts/bench.sh [all|bake|diff|store|render]     env: RUNS (warm-bake repetitions, default 20)
#  bake:  noise kernels and cloud volumes (Google Benchmark), cold and warm bake of the default
#         scene with peak memory;
#  diff:  comparison kernels, and dusk diff on two 1920x1080 RGBA half EXRs;
#  store: scene reading, recipe keys, cache lookups;
#  render: the default island at 1280x720 on llvmpipe (frame time, overlap of the writer thread).
set -euo pipefail
cd "$(dirname "$0")/.."
what=${1:-all}
case "$what" in all|bake|diff|store|render) ;; *) echo "usage: scripts/bench.sh [all|bake|diff|store|render]" >&2; exit 2 ;; esac
scripts/deps.sh
scripts/build.sh -DDUSK_BUILD_BENCH=ON >/dev/null
build=${BUILD_DIR:-build}
dusk="$build/cli/dusk"
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT

if [[ $what == all || $what == store ]]; then
  "$build/tests/bench/dusk_bench_store" --benchmark_min_time=0.2
fi

if [[ $what == all || $what == bake ]]; then
  "$build/tests/bench/dusk_bench_bake" --benchmark_min_time=0.2 --benchmark_repetitions=3 --benchmark_report_aggregates_only=true
  /usr/bin/time -f "cold dusk bake (default scene, empty cache): %e s wall, peak memory %M KiB (targets < 15 s, < 1 GiB)" \
    "$dusk" --cache "$tmp/cache" bake -q
  python3 - "$dusk" "$tmp/cache" "${RUNS:-20}" <<'PY'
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
fi

if [[ $what == all || $what == diff ]]; then
  "$build/tests/bench/dusk_bench_diff" --benchmark_min_time=0.2
  oiiotool --pattern noise:type=gaussian:mean=0.5:stddev=0.2:seed=1 1920x1080 4 -d half -o "$tmp/a.exr"
  oiiotool "$tmp/a.exr" --addc 0.001 -d half -o "$tmp/b.exr"
  python3 - "$dusk" "$tmp" <<'PY'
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
fi

if [[ $what == all || $what == render ]]; then
  "$dusk" --cache "$tmp/cache" bake -q
  (cd "$tmp" && /usr/bin/time -f "%e s wall, peak memory %M KiB" "$OLDPWD/$dusk" --cache "$tmp/cache" render --frames 0-47x4 --resolution 1280x720 --json --progress never) > "$tmp/render.json" 2> "$tmp/render.time"
  python3 - "$tmp/render.json" "$tmp/render.time" <<'PY'
import json, sys
d = json.load(open(sys.argv[1]))
wall = open(sys.argv[2]).read().strip().splitlines()[-1]
n, r, s = d["frames"], d["render_seconds"], d["seconds"]
print(f"dusk render, default island at 1280x720, {n} frames on {d['gl']}: {1000 * r / n:.0f} ms per frame (target < 1 s), "
      f"{s:.2f} s in all including bake check and set-up; {wall}")
t = d["per_frame_ms"]
print(f"  per frame: GL sky pass {t['gl_sky']:.1f} ms, GL terrain pass {t['gl_terrain']:.1f} ms (timer queries), read-back {t['readback']:.1f} ms, "
      f"CPU-side work {t['cpu']:.1f} ms = {100 * t['cpu'] / t['total']:.1f}% of {t['total']:.1f} ms (target < 10%)")
PY
fi
