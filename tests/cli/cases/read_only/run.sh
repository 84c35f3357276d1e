# cli.read_only: a read-only output folder or cache is an error that gives the real cause (exit 1),
# found before any baking or GL work, and leaves nothing behind. Read-only tmpfs mounts (the tests
# run as root, for whom permissions do not stop a write); skipped where mounting is refused.
mkdir -p renders rocache
if ! mount -t tmpfs -o ro,size=1m tmpfs renders 2>mount.txt; then
  echo "SKIP: cannot mount a read-only tmpfs here: $(cat mount.txt)"
  exit 77
fi
at_exit "umount '$PWD/renders' '$PWD/rocache' 2>/dev/null"
run 1 render times.yaml --frames 0
contains err.txt "cannot write in the output directory renders: Read-only file system"
[[ ! -e cache ]] || fail "the render baked before finding that it cannot write its frames"
mount -t tmpfs -o ro,size=1m tmpfs rocache || fail "cannot mount the second tmpfs"
run 1 --cache rocache/cache bake times.yaml
contains err.txt "cannot create the cache directory rocache/cache/"
contains err.txt "Read-only file system"
