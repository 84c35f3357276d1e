# cli.info_images: dusk info describes PNG, TIFF and JPEG files through OpenImageIO (it once said
# "not an OpenEXR, Draco or glTF file"); --verify reads every pixel, so a file cut short past an
# intact header fails (exit 1) where the header alone passes; damaged PNGs give one dusk error
# line and no libpng line of its own on stderr.
command -v oiiotool >/dev/null || fail "oiiotool (openimageio-tools) is needed"
oiiotool --pattern noise:seed=1 256x128 3 -d uint8 -o a.png || fail "oiiotool failed"
oiiotool --pattern constant:color=0.5,0.25,1,1 64x48 4 -d uint16 -o b.tif || fail "oiiotool failed"
oiiotool --pattern constant:color=0.5,0.25,1 64x48 3 -d uint8 -o c.jpg || fail "oiiotool failed"
oiiotool --pattern noise:seed=2 256x128 3 -d half -o d.exr || fail "oiiotool failed"
run 0 info a.png
contains out.txt "a.png: png, 256x128, 3 channels uint8"
contains out.txt "channels: R, G, B"
run 0 info b.tif --json
json out.txt "assert (d['format'],d['width'],d['height'],d['channels'],d['pixel_type'])==('tiff',64,48,['R','G','B','A'],'uint16'), d"
run 0 info c.jpg --verify --json
json out.txt "assert d['format']=='jpeg' and d['verified'] and d['attributes']['jpeg:subsampling']=='4:2:0', d"
run 0 info d.exr --verify
contains out.txt "verified: every pixel of 1 part read"

# Cut short in the pixel data: the header reads, the pixels do not.
head -c $(( $(stat -c %s a.png) / 2 )) a.png > cut.png
head -c $(( $(stat -c %s d.exr) / 2 )) d.exr > cut.exr
for f in cut.png cut.exr; do
  run 0 info $f
  run 1 info $f --verify
  contains err.txt "dusk: error: cannot read $f:"
  [[ $(wc -l < err.txt) -eq 1 ]] || fail "info --verify $f: more than the one error line"
done

# A flipped byte in a chunk name, through dusk diff and dusk info: dusk's message only.
python3 -c "
b = bytearray(open('a.png', 'rb').read()); b[38] ^= 0xff; open('flip.png', 'wb').write(bytes(b))"
run 1 diff a.png flip.png
contains err.txt "dusk: error: cannot read flip.png: PNG read error"
lacks err.txt "libpng"
[[ $(wc -l < err.txt) -eq 1 ]] || fail "diff flip.png: more than the one error line"
run 1 info cut.png --verify
lacks err.txt "libpng"
echo "not an image" > note.txt
run 1 info note.txt
contains err.txt "note.txt: not an image, Draco (.drc) or glTF binary (.glb) file"
