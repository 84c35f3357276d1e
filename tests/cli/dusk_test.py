"""The Python the CLI tests use (tests/cli/cases/*/run.sh call it through `py NAME ARGS...`).

Each check_NAME(argv) is one check of a case: argv[0] is its name, argv[1:] its arguments; it
raises (an assertion) when the check fails. Standard library only, except where a check imports
what its case installed (jsonschema in the schema venv).
"""
import json
import os
import re
import struct
import subprocess
import sys


# A PLY reader for the interop case (draco_decoder writes binary little-endian PLY).
import struct
def ply_summary(path):
    data = open(path, "rb").read()
    end = data.index(b"end_header\n") + len(b"end_header\n")
    header = data[:end].decode().splitlines()
    n_vertices = n_faces = 0
    props = 0
    element = None
    for line in header:
        w = line.split()
        if w[:1] == ["element"]:
            element = w[1]
            if element == "vertex": n_vertices = int(w[2])
            if element == "face": n_faces = int(w[2])
        elif w[:1] == ["property"] and element == "vertex":
            assert w[1] == "float", line
            props += 1
    lo = [float("inf")] * 3
    hi = [float("-inf")] * 3
    for i in range(n_vertices):
        xyz = struct.unpack_from("<3f", data, end + i * 4 * props)
        lo = [min(a, b) for a, b in zip(lo, xyz)]
        hi = [max(a, b) for a, b in zip(hi, xyz)]
    return n_vertices, n_faces, lo, hi



def check_json(argv):
    """json FILE EXPR: EXPR holds for d, the JSON in FILE."""
    d = json.load(open(argv[1]))
    exec(argv[2], {"d": d, "json": json, "math": __import__("math"), "os": os, "re": re, "sys": sys})


def check_idiff_agrees(argv):
    import json, re, sys
    t = open("idiff.txt").read()
    d = json.load(open("dusk.json"))["results"][0]
    def num(label):
        m = re.search(label + r"\s*=\s*([-+0-9.eEinf]+)", t)
        assert m, (label, t)
        return float(m.group(1))
    checks = [("Mean error", d["mean"]), ("RMS error", d["rms"]), ("Max error", d["max"]["error"])]
    if d["rms"] > 0:
        checks.append(("Peak SNR", d["psnr"]))
    for label, mine in checks:
        theirs = num(label)
        assert abs(mine - theirs) <= 1e-5 * max(1.0, abs(theirs)) + 2e-6, f"{argv[1]}: {label}: dusk {mine} vs idiff {theirs}"
    m = re.search(r"Max error\s*=\s*[-+0-9.e]+ @ \((\d+), (\d+), (\w+)\)", t)
    if m and d["max"]["error"] > 0:
        assert (int(m.group(1)), int(m.group(2)), m.group(3)) == (d["max"]["x"], d["max"]["y"], d["max"]["channel"]), (m.groups(), d["max"])


def check_flip_ref(argv):
    import sys, flip_evaluator as flip
    m, mean, _ = flip.evaluate(argv[1], argv[2], argv[3], applyMagma=False, parameters={"tonemapper": argv[4]})
    print(mean)


def check_ply_matches_info(argv):
    import json, sys
    n_vertices, n_faces, lo, hi = ply_summary(argv[1])
    d = json.load(open("info.json"))
    assert (n_vertices, n_faces) == (d["vertices"], d["faces"]), ((n_vertices, n_faces), d)
    for a, b in zip(lo + hi, d["bounds"]["min"] + d["bounds"]["max"]):
        assert abs(a - b) < 1e-3 * max(1.0, abs(b)), (lo, hi, d["bounds"])


def check_glb_draco_matches_accessors(argv):
    import json, os, struct, subprocess, sys
    data = open(argv[1], "rb").read()
    magic, version, length = struct.unpack_from("<III", data, 0)
    assert magic == 0x46546C67 and version == 2 and length == len(data)
    jlen, jtype = struct.unpack_from("<II", data, 12)
    gltf = json.loads(data[20:20 + jlen])
    bin_start = 20 + jlen + 8
    prim = gltf["meshes"][0]["primitives"][0]
    ext = prim.get("extensions", {}).get("KHR_draco_mesh_compression")
    if ext is None:
        sys.exit(0)
    view = gltf["bufferViews"][ext["bufferView"]]
    payload = data[bin_start + view.get("byteOffset", 0): bin_start + view.get("byteOffset", 0) + view["byteLength"]]
    drc = argv[1] + ".payload.drc"
    open(drc, "wb").write(payload)
    subprocess.run(["draco_decoder", "-i", drc, "-o", drc + ".ply"], check=True, capture_output=True)
    n_vertices, n_faces, lo, hi = ply_summary(drc + ".ply")
    pos = gltf["accessors"][prim["attributes"]["POSITION"]]
    assert n_vertices == pos["count"], (n_vertices, pos["count"])
    assert n_faces * 3 == gltf["accessors"][prim["indices"]]["count"], n_faces
    for a, b in zip(lo + hi, pos["min"] + pos["max"]):
        assert abs(a - b) < 1e-3 * max(1.0, abs(b)), (lo, hi, pos["min"], pos["max"])


def check_heightmap_in_frame(argv):
    import re, sys
    t = open(argv[1]).read()
    mx = float(re.search(r"Stats Max: *([0-9.eE+-]+)", t).group(1))
    assert mx < 60000, f"sky below the ridge's crest (max Z {mx})"


def check_grass_does_not_shimmer(argv):
    import sys
    one = [float(x) for x in open(argv[1])]
    eight = [float(x) for x in open(argv[2])]
    print(f"pixels jumping > 0.1 per frame: 1 sample {max(one):.3f}% at most, mean {sum(one) / 7:.3f}%; 8 samples {max(eight):.3f}% at most, mean {sum(eight) / 7:.3f}%")
    assert max(eight) < 0.6, "8 samples still shimmer"
    assert sum(one) > 2 * sum(eight), "the control does not shimmer more: the test sees nothing"


def check_no_horizon_seam(argv):
    import sys
    sky, sea = [list(map(float, l.split())) for l in open(argv[1])]
    worst = max(abs(a - b) / a for a, b in zip(sky, sea))
    print(f"horizon: sky row {sky}, sea row {sea}: {100 * worst:.1f}% apart")
    assert worst < 0.05


def check_motion_blur_converges(argv):
    import sys
    e = [float(x) for x in open(argv[1])]
    print(f"motion blur RMS error against 256 samples: N=4 {e[0]:.5f}, N=16 {e[1]:.5f}, N=64 {e[2]:.5f}")
    assert e[0] > 1.5 * e[1] > 1.5 * 1.5 * e[2], e


def check_rack_focus(argv):
    import sys
    focus = [8.0, 44.0, 80.0]  # frames 0, 1, 2 (linear between the keys)
    for line in open(argv[1]):
        z, pin, *frames = map(float, line.split())
        ratio = [f / pin for f in frames]
        defocus = [abs(1 / F - 1 / z) for F in focus]
        order = sorted(range(3), key=lambda i: defocus[i])
        print(f"band at {z:.1f} m: sharpness vs pinhole {', '.join(f'{r:.2f}' for r in ratio)} for focus {focus}")
        for a, b in zip(order, order[1:]):
            assert ratio[a] >= ratio[b] - 0.03, f"band {z} m: focus {focus[a]} m should be sharper than {focus[b]} m"
        assert ratio[order[-1]] < 0.5, f"band {z} m is not blurred out of focus"
        if defocus[order[0]] < 0.01:
            assert ratio[order[0]] > 0.7, f"band {z} m is not sharp in focus"


def check_glow_adds_light(argv):
    import re, sys
    t = open(argv[1]).read()
    mn = [float(x) for x in re.search(r"Stats Min: *([-0-9.eE+]+) ([-0-9.eE+]+) ([-0-9.eE+]+)", t).groups()]
    mx = [float(x) for x in re.search(r"Stats Max: *([-0-9.eE+]+) ([-0-9.eE+]+) ([-0-9.eE+]+)", t).groups()]
    assert min(mn) > -0.002 and max(mx) > 0.05, (mn, mx)


def check_post_dof(argv):
    import sys
    far, near = (float(x) for x in open(argv[1]))
    print(f"post DoF: the island's rows change by {far:.5f} focused on them, {near:.5f} focused 150 m away")
    assert near > 3 * far, (far, near)


def check_edges_darken(argv):
    import re, sys
    t = open(argv[1]).read()
    mn = [float(x) for x in re.search(r"Stats Min: *([-0-9.eE+]+) ([-0-9.eE+]+) ([-0-9.eE+]+)", t).groups()]
    mx = [float(x) for x in re.search(r"Stats Max: *([-0-9.eE+]+) ([-0-9.eE+]+) ([-0-9.eE+]+)", t).groups()]
    print(f"edges: change {min(mn):.3f} .. {max(mx):.4f}")
    assert max(mx) <= 1e-3 and min(mn) < -0.2, (mn, mx)


def check_underwater_fogs(argv):
    import re, sys
    avg = [float(x) for x in re.search(r"Stats Avg: *([-0-9.eE+]+) ([-0-9.eE+]+) ([-0-9.eE+]+)", open(argv[1]).read()).groups()]
    print(f"underwater: the sky becomes {avg}")
    assert all(abs(a - b) < 0.01 for a, b in zip(avg, [0.02, 0.09, 0.1])), avg


def check_jumps(argv):
    import sys
    v = [float(x.split()[0]) for x in open(argv[1])]
    jumps = []
    for i in range(len(v)):
        nb = sorted(v[max(0, i - 3):i] + v[i + 1:i + 4])
        jumps.append(v[i] - nb[len(nb) // 2])
    print("%.4f %d" % (max(jumps), jumps.index(max(jumps))))


def check_no_cracks(argv):
    import re
    t = open("stats.txt").read()
    m = re.search(r"Stats Max:\s*([0-9.eE+-]+)", t)
    assert m and float(m.group(1)) < 60000, t



def check_schema(argv):
    """schema SCHEMA GOOD.yaml... -- BAD.yaml...: every GOOD scene validates against dusk's JSON
    Schema (python-jsonschema) and no BAD one does. YAML is read as dusk reads it (YAML 1.2 core: no
    timestamps, so an unquoted UTC time stays a string)."""
    import jsonschema
    import yaml

    class CoreLoader(yaml.SafeLoader):
        pass

    # YAML 1.1's timestamps are plain strings in YAML 1.2 (and in dusk).
    CoreLoader.yaml_implicit_resolvers = {
        k: [(tag, regexp) for tag, regexp in v if tag != "tag:yaml.org,2002:timestamp"]
        for k, v in yaml.SafeLoader.yaml_implicit_resolvers.items()
    }
    schema = json.load(open(argv[1]))
    jsonschema.Draft202012Validator.check_schema(schema)
    validator = jsonschema.Draft202012Validator(schema)
    split = argv.index("--")
    good, bad = argv[2:split], argv[split + 1:]
    ok = True
    for path in good:
        errors = list(validator.iter_errors(yaml.load(open(path), Loader=CoreLoader)))
        for e in errors[:3]:
            print(f"{path}: valid for dusk but not for the schema: {'/'.join(map(str, e.absolute_path))}: {e.message[:300]}")
        ok &= not errors
    for path in bad:
        if validator.is_valid(yaml.load(open(path), Loader=CoreLoader)):
            print(f"{path}: rejected by dusk but valid for the schema")
            ok = False
    print(f"{len(good)} valid and {len(bad)} invalid scenes checked")
    return 0 if ok else 1


def check_bounded(argv):
    """bounded MIB RC CMD...: CMD exits RC with at most MIB MiB of peak memory (stderr in err.txt)."""
    import resource
    limit, rc, cmd = int(argv[1]), int(argv[2]), argv[3:]
    with open("err.txt", "w") as err:
        got = subprocess.run(cmd, stdout=subprocess.DEVNULL, stderr=err).returncode
    peak = resource.getrusage(resource.RUSAGE_CHILDREN).ru_maxrss // 1024
    print(f"{' '.join(cmd)}: exit {got}, peak {peak} MiB")
    assert got == rc, f"exit {got}, expected {rc}"
    assert peak <= limit, f"peak memory {peak} MiB > {limit} MiB"


def main():
    name = sys.argv[1]
    check = globals().get("check_" + name)
    if check is None:
        sys.exit(f"dusk_test.py: no check {name}")
    result = check(sys.argv[1:])
    sys.exit(result if isinstance(result, int) else 0)


if __name__ == "__main__":
    main()
