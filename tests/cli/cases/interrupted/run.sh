# cli.interrupted: what kill -9, SIGTERM and SIGINT leave. A killed writer's hidden temp files
# (.NAME.tmp-PID-N.ext) are removed by the next run that writes into or reads from that folder
# (their flock is free); SIGINT and SIGTERM remove the run's own temps and exit 130 and 143.
# Starts a bake of heavy.yaml in the background and waits until it is writing a temp file.
start_bake() {
  "$DUSK" --cache c bake heavy.yaml >bg.out 2>bg.err &
  BG=$!
  for _ in $(seq 1 600); do
    [[ -n $(find c -name '.*.tmp-*' 2>/dev/null) ]] && return 0
    sleep 0.05
  done
  fail "the bake never wrote a temp file"
}
temps() { find "$@" -name '.*.tmp-*' 2>/dev/null | wc -l; }

# kill -9: the temps stay (nothing can run in the killed process), the next bake removes them and
# gives the same bytes as a bake that was never interrupted.
start_bake
kill -9 $BG
wait $BG
[[ $? -eq 137 ]] || fail "the bake was not killed"
[[ $(temps c) -gt 0 ]] || fail "kill -9 left no temp file (the case proves nothing)"
run 0 --cache c bake heavy.yaml
[[ $(temps c) -eq 0 ]] || fail "the rerun left $(temps c) stale temp files"
run 0 --cache clean bake heavy.yaml
for f in $(cd clean && find . -type f ! -name '*.json' ! -name '.*.lock'); do
  cmp -s "clean/$f" "c/$f" || fail "$f differs from an uninterrupted bake"
done

# SIGTERM and SIGINT: the run removes its own temps and says so.
rm -rf c
start_bake
kill -TERM $BG
wait $BG
rc=$?
[[ $rc -eq 143 ]] || { cat bg.err >&2; fail "SIGTERM: exit $rc, expected 143"; }
contains bg.err "interrupted by SIGTERM (exit 143); removed"
[[ $(temps c) -eq 0 ]] || fail "SIGTERM left $(temps c) temp files"
rm -rf c
set -m  # job control: the background bake gets SIGINT as from a terminal, not SIG_IGN
start_bake
kill -INT $BG
wait $BG
rc=$?
set +m
[[ $rc -eq 130 ]] || { cat bg.err >&2; fail "SIGINT: exit $rc, expected 130"; }
contains bg.err "interrupted by SIGINT (exit 130); removed"
[[ $(temps c) -eq 0 ]] || fail "SIGINT left $(temps c) temp files"

# A stale temp in an output folder (a render killed while writing a frame) goes with the next
# render there, --resume included, even when every frame is already done; a temp whose writer
# lives (its lock held) is kept.
sed -e 's|output: renders/times.####.exr|output: out/f.####.exr\n  preview: previews/f.####.png|' -e 's/frames: 3/frames: 2/' times.yaml > frames.yaml
run 0 --cache c render frames.yaml
echo partial > out/.f.0001.exr.tmp-999999-0.exr
echo partial > previews/.f.0001.png.tmp-999999-1.png
echo partial > c/island_heightmap/.0123.exr.tmp-999999-2.exr
exec 9<out/.f.0001.exr.tmp-999999-0.exr
flock -x 9  # this shell holds the lock, as a live writer does
run 0 --cache c render frames.yaml --resume
[[ $(temps previews c) -eq 0 ]] || fail "--resume kept the stale temps"
[[ -e out/.f.0001.exr.tmp-999999-0.exr ]] || fail "a temp whose lock is held was removed"
exec 9<&-
