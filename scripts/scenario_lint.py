#!/usr/bin/env python3
"""Validates couplet scenarios against their JSON Schema, configs/schema.json: the documented
format, checked by an independent validator, so the schema cannot drift from the configs.
What a schema cannot say (references, uniqueness, the task's propositions) only `couplet check`
knows; run that for a full check.

Usage: scenario_lint.py SCENARIO.json... [--quiet] [--schema SCHEMA.json]
(--schema checks files of another format, e.g. fleet inventories against configs/fleets/schema.json)
Exit 0 when every file is valid, 2 when one is not, 77 when python3-jsonschema is missing.
"""

import json
import os
import sys

SCHEMA = os.path.join(os.path.dirname(os.path.dirname(os.path.abspath(__file__))), "configs",
                      "schema.json")
EXIT_MISSING = 77  # CTest's SKIP_RETURN_CODE


def pointer(path):
    """JSON Pointer (RFC 6901) of a jsonschema error path."""
    parts = [str(p).replace("~", "~0").replace("/", "~1") for p in path]
    return "/" + "/".join(parts)


def errors_of(validator, path):
    """One line per schema violation of the file at path, by position in the document."""
    try:
        with open(path, encoding="utf-8") as f:
            doc = json.load(f)
    except OSError as e:
        return [f"{path}: cannot read ({e.strerror})"]
    except json.JSONDecodeError as e:
        return [f"{path}:{e.lineno}:{e.colno}: {e.msg}"]
    found = sorted(validator.iter_errors(doc), key=lambda e: [str(p) for p in e.absolute_path])
    return [f"{path}: {pointer(e.absolute_path)}: {e.message}" for e in found]


def main(argv):
    args = argv[1:]
    schema_path = SCHEMA
    if "--schema" in args:  # another of the tree's formats, e.g. configs/fleets/schema.json
        at = args.index("--schema")
        if at + 1 >= len(args):
            print("scenario_lint: --schema needs a file", file=sys.stderr)
            return 2
        schema_path = args[at + 1]
        del args[at:at + 2]
    files = [a for a in args if a != "--quiet"]
    if not files:
        print(__doc__.strip(), file=sys.stderr)
        return 2
    try:
        import jsonschema
    except ImportError:
        print("scenario_lint: needs python3-jsonschema (apt-get install python3-jsonschema)",
              file=sys.stderr)
        return EXIT_MISSING
    with open(schema_path, encoding="utf-8") as f:
        schema = json.load(f)
    cls = jsonschema.validators.validator_for(schema)
    cls.check_schema(schema)
    validator = cls(schema)
    bad = 0
    for path in files:
        errors = errors_of(validator, path)
        for line in errors:
            print(f"error: {line}", file=sys.stderr)
        if errors:
            bad += 1
        elif "--quiet" not in argv:
            print(f"{path}: valid")
    return 2 if bad else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
