# cli.diff_idiff_agreement: sourced by tests/cli/harness.sh in a scratch directory that holds this folder's
# fixtures (see tests/cli/lib.sh for run, contains, json, py ...).
command -v idiff >/dev/null || fail "idiff (openimageio-tools) is needed"
make_pairs
for pair in "offset_small.exr ref.exr" "offset_big.exr ref.exr" "onepixel.exr ref.exr" "box.exr ref.exr" "noise_blur.exr noise.exr" "ref8.png ref.exr"; do
  set -- $pair
  idiff -v -fail 100 -warn 100 "$1" "$2" > idiff.txt 2>&1
  "$DUSK" diff "$1" "$2" --json > dusk.json
  py idiff_agrees "$1" || fail "dusk and idiff disagree on $pair"
done
