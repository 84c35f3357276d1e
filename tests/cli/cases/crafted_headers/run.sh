# cli.crafted_headers: image headers that claim far more pixels than the file holds (a 69-byte PNG
# of 20000x20000; an EXR whose data window is 50000²) fail at once with exit 1 and a message naming
# the file, without allocating the pixels (they once took 6.4 GB): dusk diff, and the same PNG as a
# heightmap_file (exit 1, like every unreadable input).
for f in huge.png huge.exr; do
  py bounded 400 1 "$DUSK" diff $f $f || fail "dusk diff $f"
  contains err.txt "$f"
done
contains err.txt "cannot read huge.exr"
py bounded 400 1 "$DUSK" diff huge.png huge.png
contains err.txt "20000x20000 with 1 channels is larger than dusk reads"
printf 'bake:\n  ground: {generator: heightmap_file, file: huge.png}\n' > scene.yaml
py bounded 400 1 "$DUSK" bake scene.yaml || fail "heightmap_file huge.png"
contains err.txt "scene.yaml:2:45: bake.ground.file: cannot read ./huge.png"
contains err.txt "20000x20000 with 1 channels is larger than dusk reads"
# One rule for the file a scene names: missing, unreadable, damaged or unusable, it is exit 1 (an
# unreadable input), with the key's location; a bad value in the YAML itself is exit 2.
head -c 40 huge.png > cut.png
printf 'P5\n2 2\n255\n\x00\x01\x02\x03' > tiny.pgm
for f in missing.png cut.png huge.exr; do
  printf 'bake:\n  ground: {generator: heightmap_file, file: %s}\n' $f > scene.yaml
  run 1 bake scene.yaml
  contains err.txt "scene.yaml:2:45: bake.ground.file: "
done
printf 'bake:\n  ground: {generator: heightmap_file, file: tiny.pgm, channel: B}\n' > scene.yaml
run 1 bake scene.yaml
contains err.txt "bake.ground.channel: ./tiny.pgm"
printf 'bake:\n  ground: {generator: heightmap_file, file: tiny.pgm, height_scale: -1}\n' > scene.yaml
run 2 bake scene.yaml
