#!/usr/bin/python3
"""validate-results.py - check results.json files against a JSON Schema.

Usage: validate-results.py SCHEMA FILE...

For each FILE prints "ok FILE", or "FILE: PATH: message" for the first
error found (PATH is the JSON path of the offending value, $ the root).
Exits 0 when every file is valid, 1 when one is not (or cannot be read),
64 for a usage error.  Uses the Debian package python3-jsonschema
(draft 2020-12; 4.x).
"""
import json
import sys

try:
    import jsonschema
except ImportError:
    sys.stderr.write("validate-results.py: needs python3-jsonschema "
                     "(apt-get install python3-jsonschema)\n")
    sys.exit(1)


def json_path(parts):
    """The JSON path of an error's absolute_path, e.g. $.conditions[0].name"""
    out = "$"
    for p in parts:
        if isinstance(p, int):
            out += "[%d]" % p
        elif p.isidentifier():
            out += "." + p
        else:
            out += "[%s]" % json.dumps(p)
    return out


def load(path):
    with open(path, encoding="utf-8") as f:
        return json.load(f)


def first_error(validator, doc):
    """The error a reader should fix first: the earliest in the document,
    and the deepest (most specific) among those at the same place."""
    errors = list(validator.iter_errors(doc))
    if not errors:
        return None
    return min(errors, key=lambda e: (list(map(str, e.absolute_path)),
                                      -len(e.absolute_path)))


def main(argv):
    if len(argv) < 3:
        sys.stderr.write("usage: validate-results.py SCHEMA FILE...\n")
        return 64
    try:
        schema = load(argv[1])
        cls = jsonschema.validators.validator_for(schema)
        cls.check_schema(schema)
        validator = cls(schema)
    except (OSError, ValueError, jsonschema.SchemaError) as e:
        sys.stderr.write("validate-results.py: %s: %s\n" % (argv[1], e))
        return 1
    bad = 0
    for path in argv[2:]:
        try:
            doc = load(path)
        except (OSError, ValueError) as e:
            print("%s: %s" % (path, e))
            bad = 1
            continue
        err = first_error(validator, doc)
        if err is None:
            print("ok %s" % path)
        else:
            print("%s: %s: %s" % (path, json_path(err.absolute_path),
                                  err.message))
            bad = 1
    return bad


if __name__ == "__main__":
    sys.exit(main(sys.argv))
