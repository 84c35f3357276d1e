# cli.golden_harness: sourced by tests/cli/harness.sh in a scratch directory that holds this folder's
# fixtures (see tests/cli/lib.sh for run, contains, json, py ...).
# The golden runner passes on its own references, fails on a changed one and keeps the evidence.
harness="$SRC/tests/golden/run_golden.sh"
cp -r "$SRC/tests/golden/star_field" case
bash "$harness" "$DUSK" star_field case/scene.yaml case/ref "$WORK/g1" > g1.txt 2>&1 || { cat g1.txt; fail "golden run failed on its own references"; }
sed -i 's/seed: 42/seed: 43/' case/scene.yaml
if bash "$harness" "$DUSK" star_field case/scene.yaml case/ref "$WORK/g2" > g2.txt 2>&1; then fail "golden run passed on a changed output"; fi
contains g2.txt "output kept in $WORK/g2/out, difference images in $WORK/g2/diff"
[[ -f "$WORK/g2/diff/star_field_128.dome.diff.exr" ]] || fail "no difference image kept"
echo "--fail 0.5" > bad_thresholds.txt
if bash "$harness" "$DUSK" star_field case/scene.yaml case/ref "$WORK/g3" bad_thresholds.txt > g3.txt 2>&1; then fail "a threshold without a reason was accepted"; fi
contains g3.txt "has no comment saying why"
printf -- '--hardfail 1   # stars move with the seed: only the count of failing pixels matters here\n--failpercent 100  # every pixel may differ in this harness test\n' > thresholds.txt
bash "$harness" "$DUSK" star_field case/scene.yaml case/ref "$WORK/g4" thresholds.txt > g4.txt 2>&1 || { cat g4.txt; fail "thresholds file not applied"; }
if bash "$harness" "$DUSK" star_field case/scene.yaml case/missing "$WORK/g5" > g5.txt 2>&1; then fail "a case without references passed"; fi
contains g5.txt "scripts/update-goldens.sh star_field"
