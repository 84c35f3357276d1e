# cli.render_exposure_flicker: sourced by tests/cli/harness.sh in a scratch directory (see
# tests/cli/lib.sh for run, contains, fail ...).
# The default island's 5:00-21:30 time-lapse, 100 frames (10 minutes apart), with exposure: auto.
# The previews' brightness is the log-average luminance of each frame's EXR times its
# dusk:exposure_scale (the preview before the view transform), in stops; a flicker is a jump in
# it from one frame to the next. The bound, 0.75 stops, was measured on this sequence: dusk's
# largest change is 0.50 stops (at sun -16 degrees, as the exposure eases onto the camera's
# longest and the night darkens the frames); a control exposed the way a camera's per-frame auto
# exposure does it (each frame metered alone on its own image with an averaging meter, in the
# 1/3-stop steps of a shutter) jumps by 1.04 stops there, as the twilight's glow leaves the frame
# and the brightest stars rule its average, and must exceed it.
[[ -x ${DUSK_TEST_REPROJECT:-} ]] || fail "DUSK_TEST_REPROJECT is not set to tests/tools' dusk_test_reproject"
sed -e 's/  resolution: \[960, 540\].*/  resolution: [64, 36]/' -e 's/  frames: 48/  frames: 100/' -e 's#renders/island#renders/f#' \
    -e '/  preview: /d' "$SRC/configs/island.yaml" > flicker.yaml
grep -q "frames: 100" flicker.yaml && grep -q "exposure: auto" flicker.yaml || fail "flicker.yaml was not made"
run 0 render flicker.yaml
"$DUSK_TEST_REPROJECT" --log-average renders/f.*.exr > frames.txt || fail "the frames' luminances"
python3 - <<'PY' || fail "the previews' brightness flickers (see above)"
import math
rows = [list(map(float, line.split())) for line in open("frames.txt")]
assert len(rows) == 100, len(rows)
bound = 0.75
dusk = [math.log2(la * scale) for la, mean, scale in rows]
def camera(la, mean):
    # A camera's per-frame auto exposure: the frame's own average luminance, EV100 in 1/3 stops,
    # the same +1 compensation, the same saturation-based scale.
    ev = round(math.log2(mean * 100 / 12.5) * 3) / 3 - 1
    return math.log2(la / (1.2 * 2 ** ev))
control = [camera(la, mean) for la, mean, scale in rows]
jump = lambda s: max(abs(s[i + 1] - s[i]) for i in range(len(s) - 1))
print(f"largest frame-to-frame change of the previews' brightness: dusk {jump(dusk):.3f} stops, per-frame camera metering {jump(control):.3f} (bound {bound})")
assert jump(dusk) < bound, jump(dusk)
assert jump(control) > bound, jump(control)
PY
