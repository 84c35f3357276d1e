#!/usr/bin/env bash
# Builds and runs the benchmarks and prints their numbers (targets in the README):
#   scripts/bench.sh [all|bake|diff|store|render]     env: RUNS (warm-bake repetitions, default 20)
#  bake:  noise kernels and cloud volumes (Google Benchmark), cold and warm bake of the default
#         scene with peak memory;
#  diff:  comparison kernels, and dusk diff on two 1920x1080 RGBA half EXRs;
#  store: scene reading, recipe keys, cache lookups;
#  render: the default island (grass and water on) at 1280x720 on llvmpipe, 48 frames: frame time,
#          per-pass GL time (timestamp queries and wall clock), CPU-side share, overlap of the
#          writer threads; peak memory at 1920x1080; 4096² vs 1024² terrain; the grass density
#          and reflection resolution knobs against their pass times.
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
  (cd "$tmp" && /usr/bin/time -f "%e s wall, peak memory %M KiB" "$OLDPWD/$dusk" --cache "$tmp/cache" render --frames 0-47 --resolution 1280x720 --json --progress never) > "$tmp/render.json" 2> "$tmp/render.time"
  python3 - "$tmp/render.json" "$tmp/render.time" <<'PY'
import json, sys
d = json.load(open(sys.argv[1]))
wall = open(sys.argv[2]).read().strip().splitlines()[-1]
n, r, q, s = d["frames"], d["render_seconds"], d["sequence_seconds"], d["seconds"]
print(f"dusk render, default island at 1280x720, {n} frames on {d['gl']}: {1000 * r / n:.0f} ms per frame (target < 1 s), "
      f"{s:.2f} s in all including bake check and set-up; {wall}")
print(f"  writing overlap: the sequence (first render to last file written) took {q:.2f} s = {q / r:.3f}x the sum of its "
      f"frame render times {r:.2f} s (target <= 1.05x)")
t = d["per_frame_ms"]
passes = ", ".join(f"{k} {v['gl']:.1f} ms GL / {v['wall']:.1f} ms wall" for k, v in t["passes"].items())
print(f"  per frame: {passes}; read-back {t['readback']:.1f} ms; "
      f"CPU-side work {t['cpu']:.1f} ms = {100 * t['cpu'] / t['total']:.1f}% of {t['total']:.1f} ms (target < 10%)")
PY
  # The physical sky (the default) against the report's gradient sky at 1280x720: the sky pass, the
  # reflection (which draws the sky first and makes the frame's sky-view table on the GPU), the CPU
  # side (the aerial perspective's compute dispatch, the exposure meter) and the whole frame, each
  # the median of three runs (llvmpipe's timings move by 10% from run to run). Target: the sky plus
  # aerial perspective at most 1.5x the gradient sky pass, measured with a fixed exposure; auto
  # exposure's meter is reported on its own.
  printf 'bake:\n  sky: {generator: sky_gradient}\n' > "$tmp/gradient.yaml"
  sed -n '/^bake:/,$p' configs/island.yaml | sed 1d | sed -e 's/  sky: {dome: sky_dome,/  sky: {model: gradient, dome: sky_dome,/' -e 's/  exposure: auto.*/  exposure: 0.0/' >> "$tmp/gradient.yaml"
  sed -e 's/  exposure: auto.*/  exposure: {ev100: 12}/' configs/island.yaml > "$tmp/fixed.yaml"
  grep -q "model: gradient" "$tmp/gradient.yaml" && grep -q "ev100: 12" "$tmp/fixed.yaml"
  "$dusk" --cache "$tmp/cache" bake "$tmp/gradient.yaml" -q
  for run in 1 2 3; do
    for scene in "$(realpath configs/island.yaml)" "$tmp/fixed.yaml" "$tmp/gradient.yaml"; do
      (cd "$tmp" && "$OLDPWD/$dusk" --cache "$tmp/cache" render "$scene" --frames 0-47x2 --resolution 1280x720 --json --progress never) \
        > "$tmp/sky_$(basename "$scene" .yaml)_$run.json"
    done
  done
  python3 - "$tmp" <<'PY'
import json, statistics, sys
def load(name):
    runs = [json.load(open(f"{sys.argv[1]}/sky_{name}_{k}.json"))["per_frame_ms"] for k in (1, 2, 3)]
    med = lambda f: statistics.median(f(t) for t in runs)
    return {"sky": med(lambda t: t["passes"]["sky"]["wall"]), "reflection": med(lambda t: t["passes"]["reflection"]["wall"]),
            "cpu": med(lambda t: t["cpu"]), "total": med(lambda t: t["total"])}
auto, fixed, grad = load("island"), load("fixed"), load("gradient")
for name, t in (("physical sky, auto exposure", auto), ("physical sky, fixed exposure", fixed), ("gradient sky", grad)):
    print(f"  {name}: sky pass {t['sky']:.1f} ms, reflection {t['reflection']:.1f} ms, CPU side {t['cpu']:.1f} ms, frame {t['total']:.0f} ms")
cost = grad["sky"] + fixed["total"] - grad["total"]
print(f"  the physical sky and aerial perspective cost {cost:.1f} ms a frame = {cost / grad['sky']:.2f}x the gradient sky pass (target <= 1.5x); "
      f"auto exposure's meter adds {auto['total'] - fixed['total']:.1f} ms a frame at every second frame ({(grad['sky'] + auto['total'] - grad['total']) / grad['sky']:.2f}x with it)")
PY
  # Peak memory of a 1920x1080 frame; terrain from a 4096² heightmap (0.5 m texels) against the
  # default 1024² (2 m texels): the same island with 16x the samples, drawn at the same world
  # detail (LOD stride 8 instead of 2: 4 m quads at level 0).
  (cd "$tmp" && /usr/bin/time -f "dusk render, one 1920x1080 frame: %e s wall, peak memory %M KiB (target < 1.5 GiB)" \
    "$OLDPWD/$dusk" --cache "$tmp/cache" render --frames 24 --resolution 1920x1080 -q --progress never)
  sed -e '/^  island:/,/^  island_normals:/ s/size: 1024 /size: 4096 /' -e '/^  island:/,/^  island_normals:/ s/texel_size: 2.0 /texel_size: 0.5 /' -e 's/stride: 2, grid: 32/stride: 8, grid: 32/' \
    configs/island.yaml > "$tmp/island4096.yaml"
  grep -q "size: 4096 " "$tmp/island4096.yaml" && grep -q "stride: 8, grid" "$tmp/island4096.yaml"
  "$dusk" --cache "$tmp/cache" bake "$tmp/island4096.yaml" -q
  for scene in configs/island.yaml "$tmp/island4096.yaml"; do
    (cd "$tmp" && "$OLDPWD/$dusk" --cache "$tmp/cache" render "$(realpath "$OLDPWD/$scene" 2>/dev/null || echo "$scene")" --frames 8-40x8 \
      --resolution 1280x720 --json --progress never) > "$tmp/lod.json"
    python3 -c "import json,sys; d=json.load(open(sys.argv[1])); print(f'  terrain {sys.argv[2]}: {1000*d[\"render_seconds\"]/d[\"frames\"]:.0f} ms per frame, terrain pass {d[\"per_frame_ms\"][\"passes\"][\"terrain\"][\"wall\"]:.1f} ms')" \
      "$tmp/lod.json" "$([[ $scene == configs/island.yaml ]] && echo 1024² || echo 4096²)"
  done
  # The knobs: grass density and the water's reflection resolution, against their pass times.
  for knob in "density: 2.5" "density: 5.0" "density: 10.0" "reflection: 0.25" "reflection: 0.5" "reflection: 1.0"; do
    key=${knob%%:*}
    sed -e "s/density: 5.0/density: ${knob#density: }/" configs/island.yaml > "$tmp/knob.yaml"
    [[ $key == reflection ]] && sed -e "s/reflection: 0.5/reflection: ${knob#reflection: }/" configs/island.yaml > "$tmp/knob.yaml"
    (cd "$tmp" && "$OLDPWD/$dusk" --cache "$tmp/cache" render "$tmp/knob.yaml" --frames 8-40x8 --resolution 1280x720 --json --progress never) > "$tmp/knob.json"
    python3 -c "import json,sys; d=json.load(open(sys.argv[1])); p=d['per_frame_ms']['passes']; print(f'  {sys.argv[2]:>16}: grass {p[\"grass\"][\"wall\"]:.1f} ms, reflection {p[\"reflection\"][\"wall\"]:.1f} ms, water {p[\"water\"][\"wall\"]:.1f} ms, frame {d[\"per_frame_ms\"][\"total\"]:.0f} ms (target with both on < 1.6 s)')" "$tmp/knob.json" "$knob"
  done
  # Accumulation: 8 samples against 8 times one (target: under 5% more per sample).
  for n in 1 8; do
    (cd "$tmp" && "$OLDPWD/$dusk" --cache "$tmp/cache" render --frames 8-40x8 --resolution 1280x720 --samples $n --json --progress never) > "$tmp/s$n.json"
  done
  python3 - "$tmp/s1.json" "$tmp/s8.json" <<'PY'
import json, sys
one, eight = (json.load(open(p))["per_frame_ms"] for p in sys.argv[1:3])
acc = eight["passes"]["accumulate"]["wall"] / 8
print(f"  accumulation: 8 samples {eight['total']:.0f} ms a frame vs 1 sample {one['total']:.0f} ms ({eight['total'] / one['total']:.2f}x); "
      f"the accumulation adds {acc:.1f} ms a sample = {100 * acc / one['total']:.1f}% of a 1-sample frame (target < 5%)")
PY
  # Every post effect's time at 1280x720, and the separable glow against the single-pass N² glow
  # of the same radius (target: at least 5x faster).
  sed -e 's/^  resolution: \[960, 540\].*/  resolution: [960, 540]\n  post: [{effect: glow, radius: 8.0}, {effect: glow_single, radius: 8.0}, {effect: depth_of_field}, {effect: ghosting}, {effect: edges}, {effect: underwater}]/' \
    configs/island.yaml > "$tmp/post.yaml"
  grep -q "effect: glow_single" "$tmp/post.yaml"
  (cd "$tmp" && "$OLDPWD/$dusk" --cache "$tmp/cache" render "$tmp/post.yaml" --frames 8-40x8 --resolution 1280x720 --json --progress never 2>/dev/null) > "$tmp/post.json"
  python3 - "$tmp/post.json" <<'PY'
import json, sys
p = json.load(open(sys.argv[1]))["per_frame_ms"]["passes"]
post = {k: v for k, v in p.items() if k.startswith("post.")}
print("  post effects at 1280x720 (GL / wall ms): " + ", ".join(f"{k[5:]} {v['gl']:.1f} / {v['wall']:.1f}" for k, v in post.items()))
g, s = post["post.glow"]["wall"], post["post.glow_single"]["wall"]
print(f"  separable glow {g:.1f} ms vs single-pass N² glow {s:.1f} ms at radius 8: {s / g:.1f}x faster (target >= 5x)")
PY
fi
