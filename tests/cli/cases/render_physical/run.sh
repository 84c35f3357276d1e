# cli.render_physical: sourced by tests/cli/harness.sh in a scratch directory that holds this folder's
# fixtures (see tests/cli/lib.sh for run, contains, json, py ...).
# The default island (sky.model: physical, the default, and exposure: auto) under the atmosphere's sky, in cd/m2. The sky near the
# top of the frame (about 15 degrees up) must be as bright as a clear day's sky there, a twilight
# sky and the airglow of night, and blue by day; auto exposure ramps from day to night; the frames
# are the same bytes rendered alone.
sed -e 's/  sky: {dome: sky_dome,/  sky: {model: physical, dome: sky_dome,/' -e 's/  resolution: \[960, 540\].*/  resolution: [160, 90]/' \
    -e 's#renders/island#renders/p#' "$SRC/configs/island.yaml" > physical.yaml
grep -q "model: physical" physical.yaml && grep -q "exposure: auto" physical.yaml || fail "physical.yaml was not made"
run 0 render physical.yaml --frames 0-42x6
# The top 10 rows' mean, R G B, in cd/m2.
sky() { oiiotool "$1" --cut 160x10+0+0 --printstats | sed -n 's/.*Stats Avg: \([^ ]*\) \([^ ]*\) \([^ ]*\) .*/\1 \2 \3/p'; }
read -r r g b <<< "$(sky renders/p.0024.exr)"   # sun at 60 degrees
python3 -c "y = 0.2126*$r + 0.7152*$g + 0.0722*$b; assert 2000 < y < 15000, y; assert $b > 1.5 * $r, ($r, $b)" || fail "noon sky $r $g $b"
read -r r g b <<< "$(sky renders/p.0000.exr)"   # sun at -5 degrees: civil twilight
python3 -c "y = 0.2126*$r + 0.7152*$g + 0.0722*$b; assert 3 < y < 300, y" || fail "twilight sky $r $g $b"
read -r r g b <<< "$(sky renders/p.0042.exr)"   # sun at -13.5 degrees: the night sky's airglow and the last twilight
python3 -c "y = 0.2126*$r + 0.7152*$g + 0.0722*$b; assert 2e-4 < y < 1e-2, y" || fail "night sky $r $g $b"
# The island lit by the sun through the air: by day its middle is a sunlit surface (hundreds to
# thousands of cd/m2), at -13.5 degrees nearly dark.
isle() { oiiotool "$1" --cut 20x6+70+52 --printstats | sed -n 's/.*Stats Avg: \([^ ]*\) \([^ ]*\) \([^ ]*\) .*/\1 \2 \3/p'; }
read -r r g b <<< "$(isle renders/p.0024.exr)"
python3 -c "y = 0.2126*$r + 0.7152*$g + 0.0722*$b; assert 100 < y < 10000, y" || fail "noon island $r $g $b"
# Auto exposure: a bright day's EV100 at noon (the sunny-16 rule's 15, give or take the sky in
# the frame), lower at dusk, near the camera's limit (-10) at night; the EXR keeps the absolute values.
ev() { "$DUSK" info "$1" --json | python3 -c "import json,sys; print(json.load(sys.stdin)['parts'][0]['attributes']['dusk:ev100'])"; }
python3 -c "n, d, t = $(ev renders/p.0024.exr), $(ev renders/p.0000.exr), $(ev renders/p.0042.exr); assert 13 < n < 17.5 and 0 < d < n - 6 and -10 <= t < d, (n, d, t)" \
  || fail "EV100 noon/dawn/night: $(ev renders/p.0024.exr) $(ev renders/p.0000.exr) $(ev renders/p.0042.exr)"
# A frame alone is the same bytes as in the range (the exposure meters neighbouring times itself).
mkdir alone && cd alone
run 0 render ../physical.yaml --frames 24
cd ..
cmp renders/p.0024.exr alone/renders/p.0024.exr || fail "frame 24 alone differs from frame 24 in the range"
cmp renders/p.0024.png alone/renders/p.0024.png || fail "frame 24's preview alone differs from the range's"
# Bad input.
sed 's/model: physical/model: spectral/' physical.yaml > bad_model.yaml
run 2 render bad_model.yaml
contains err.txt "render.sky.model: expected one of gradient, physical"
sed 's/model: physical,/model: physical, airglow: 30,/' physical.yaml > bad_airglow.yaml
run 2 render bad_airglow.yaml
contains err.txt "render.sky.airglow: expected a finite number in 15..25, got 30"
sed 's/model: physical,/model: physical, atmosphere: stars,/' physical.yaml > bad_asset.yaml
run 2 render bad_asset.yaml
contains err.txt "render.sky.atmosphere: asset stars is made by star_field; expected an asset made by atmosphere"
# The gradient model needs its gradient (the asset sky by default), which the physical default scene has not.
sed 's/model: physical,/model: gradient,/' physical.yaml > gradient.yaml
run 2 render gradient.yaml
contains err.txt 'render.sky.model: no asset "sky" in the scene'"'"'s bake section'
printf 'bake:\n  sky: {generator: sky_gradient}\n' > with_gradient.yaml
sed -n '/^bake:/,$p' physical.yaml | sed 1d >> with_gradient.yaml
sed -i 's/model: physical,/model: physical, gradient: sky,/' with_gradient.yaml
run 2 render with_gradient.yaml
contains err.txt "render.sky.gradient: the gradient is the gradient model's"
