# cli.render_errors: bad render sections and command lines exit 2 (a missing asset, one keyframe,
# a NaN position, frames outside the sequence) and an output folder that cannot be made exits 1,
# each naming the key or the path; no frame is left behind. ref/case.log holds the messages.
for scene in missing onekey nan; do
  run 2 render $scene.yaml
  record err.txt
done
run 2 render times.yaml --frames 5
record err.txt
echo "a file" > renders
run 1 render times.yaml
record err.txt
[[ -z $(find . -name 'times.*.exr') ]] || fail "a failed render left frames behind"
