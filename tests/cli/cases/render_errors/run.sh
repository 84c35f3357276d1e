# cli.render_errors: bad render sections and command lines exit 2 (a missing asset, one keyframe,
# a NaN position, frames outside the sequence, a resolution out of range) and an output folder that
# cannot be made or a frame the GL cannot hold exits 1,
# each naming the key or the path; no frame is left behind. ref/case.log holds the messages.
for scene in missing onekey nan; do
  run 2 render $scene.yaml
  record err.txt
done
run 2 render times.yaml --frames 5
record err.txt
run 2 render times.yaml --resolution 20000x100
record err.txt
echo "a file" > renders
run 1 render times.yaml
record err.txt
[[ -z $(find . -name 'times.*.exr') ]] || fail "a failed render left frames behind"
# The frame must fit the GL: on llvmpipe one RGBA32F target holds under 2 GiB (checked up front,
# saying what fits; it used to fail with a framebuffer status code).
if "$DUSK" info --gl 2>/dev/null | grep -q llvmpipe; then
  rm -f renders
  run 1 render times.yaml --resolution 16384x16384 --frames 0
  contains err.txt "a 16384x16384 frame does not fit llvmpipe"
  contains err.txt "about 11585x11585 fits"
fi
