"""Validates scene files against dusk's JSON Schema with python-jsonschema.

    check_schema.py SCHEMA GOOD.yaml... -- BAD.yaml...

Every GOOD scene must validate and every BAD one must not; prints what it found and exits 1 when
either fails. YAML is read as dusk reads it (YAML 1.2 core: no timestamps, so an unquoted UTC time
stays a string).
"""
import json
import sys

import jsonschema
import yaml


class CoreLoader(yaml.SafeLoader):
    pass


# YAML 1.1's timestamps are plain strings in YAML 1.2 (and in dusk).
CoreLoader.yaml_implicit_resolvers = {
    k: [(tag, regexp) for tag, regexp in v if tag != "tag:yaml.org,2002:timestamp"]
    for k, v in yaml.SafeLoader.yaml_implicit_resolvers.items()
}


def main(argv):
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


if __name__ == "__main__":
    sys.exit(main(sys.argv))
