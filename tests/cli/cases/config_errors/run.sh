# cli.config_errors: every config error names the file, line, column and key path, exits 2 and
# writes nothing. The scenes are this folder's fixtures; ref/case.log holds the exact messages.
# null.yaml: an empty value is reported at its own key (not the next one); quoted.yaml: a quoted
# number says that the quotes are the problem; render.yaml: dusk bake checks the render section too.
# docs/config.md's example error is one dusk prints: bad.yaml's.
example=$(sed -n 's/^    \(bad\.yaml:[0-9]*:[0-9]*: .*\)$/\1/p' "$SRC/docs/config.md")
[[ -n $example ]] || fail "docs/config.md has no example error"
run 2 bake bad.yaml
contains err.txt "dusk: error: $example"
for scene in bad typo dup empty utf null quoted render missing; do
  run 2 bake $scene.yaml
  record err.txt
done
# Not a regular file, or larger than the 16 MiB limit: refused before reading (no endless read).
head -c $((16 * 1024 * 1024 + 1)) /dev/zero | tr '\0' '#' > huge.yaml
for scene in /dev/zero . huge.yaml; do
  run 2 bake $scene
  record err.txt
done
# Nesting beyond dusk's limit (64) and beyond yaml-cpp's guard (500 levels).
python3 -c "print('seed: 1\nbake:\n  a: ' + '[' * 70 + ']' * 70)" > deep.yaml
python3 -c "print('seed: 1\nbake:\n  a: ' + '{x: ' * 3000 + '1' + '}' * 3000)" > deeper.yaml
for scene in deep deeper; do
  run 2 bake $scene.yaml
  record err.txt
done
# A file name that is not UTF-8 is quoted with its bytes escaped.
run 2 bake $'scene\xff\x1b[31m.yaml'
contains err.txt 'dusk: error: scene\xff\x1b[31m.yaml: cannot read the config file'
python3 -c "open('err.txt', encoding='utf-8').read()" || fail "stderr is not UTF-8"
[[ ! -e cache ]] || fail "a config error wrote to the cache"
