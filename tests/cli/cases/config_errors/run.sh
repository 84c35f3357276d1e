# cli.config_errors: every config error names the file, line, column and key path, exits 2 and
# writes nothing. The scenes are this folder's fixtures; ref/case.log holds the exact messages.
for scene in bad typo dup empty utf missing; do
  run 2 bake $scene.yaml
  record err.txt
done
[[ ! -e cache ]] || fail "a config error wrote to the cache"
