# cli.full_disk: a full disk fails the run (exit 1) with a message naming the target file and "No
# space left on device", and leaves no file, partial or temp, under the final name: for the cache,
# the EXR frames, the PNG and JPEG previews and --export. A 1 MiB tmpfs (the tests run as root),
# filled but for a few KiB; skipped where mounting is refused.
mkdir -p disk
if ! mount -t tmpfs -o size=1m tmpfs disk 2>mount.txt; then
  echo "SKIP: cannot mount a tmpfs here: $(cat mount.txt)"
  exit 77
fi
at_exit "umount '$PWD/disk' 2>/dev/null"
# Fills the disk but for $1 KiB.
leave() {
  rm -rf disk/* disk/.[!.]*
  dd if=/dev/zero of=disk/fill bs=4k 2>/dev/null
  truncate -s "-$1K" disk/fill
}
nothing_under() {  # no file named $2 (a glob) in disk/, and no temp
  [[ -z $(find disk -name "$1" -size +0 ! -name fill) ]] || { ls -laR disk >&2; fail "a file $1 was left on the full disk"; }
  no_temp_files disk
}
scene() {  # times.yaml with its frames and previews where $1 and $2 say
  sed -e "s|output: renders/times.####.exr|output: $1|" times.yaml > scene.yaml
  [[ -z $2 ]] || sed -i "/^  output:/a\\  preview: $2" scene.yaml
}

# The PNG preview (a frame's preview is ~17 KiB): OpenImageIO's PNG writer reports no failed write,
# which left a truncated PNG under its final name and exit 0.
scene renders/f.####.exr disk/p.####.png
leave 8
run 1 render scene.yaml --frames 0
contains err.txt "cannot write disk/p.0000.png: No space left on device"
nothing_under 'p.*'
scene renders/f.####.exr disk/p.####.jpg
leave 4
run 1 render scene.yaml --frames 0
contains err.txt "cannot write disk/p.0000.jpg: No space left on device"
nothing_under 'p.*'

# The EXR frames (~58 KiB).
scene disk/f.####.exr ""
leave 16
run 1 render scene.yaml --frames 0
contains err.txt "cannot write disk/f.0000.exr: "
contains err.txt "No space left on device"
lacks err.txt ".tmp-"
nothing_under 'f.*'

# The cache: the first file that does not fit fails the bake; with room again, it recovers.
leave 64
run 1 --cache disk/cache bake times.yaml
contains err.txt "cannot write disk/cache/"
contains err.txt "No space left on device"
lacks err.txt ".tmp-"
no_temp_files disk
rm disk/fill
run 0 --cache disk/cache bake times.yaml
run 0 --cache disk/cache bake times.yaml
contains err.txt "[7/7] island_normals cached"
lacks err.txt " baked"
no_temp_files disk

# --export from a cache elsewhere into the full disk.
run 0 bake times.yaml
leave 8
run 1 bake times.yaml --export disk/exported
contains err.txt "cannot write disk/exported/"
contains err.txt "No space left on device"
[[ ! -e disk/exported/index.json ]] || fail "index.json written though the export failed"
nothing_under '*.exr'
