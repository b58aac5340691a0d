# SPDX-License-Identifier: GPL-3.0-or-later
"""Validates JSON files against a JSON Schema (draft 2020-12).

Usage: validate_schema.py SCHEMA FILE...
Prints one line per file, "valid <file>" or "invalid <file>: <first error>", and exits 0;
exits 3 when the jsonschema module is missing, 2 when the schema itself is broken.
"""
import json
import sys

try:
    import jsonschema
except ImportError:
    print("the python module 'jsonschema' is missing (Debian: apt install python3-jsonschema)")
    sys.exit(3)


def main() -> int:
    with open(sys.argv[1], encoding="utf-8") as handle:
        schema = json.load(handle)
    try:
        jsonschema.Draft202012Validator.check_schema(schema)
    except jsonschema.exceptions.SchemaError as error:
        print(f"broken schema: {error.message}")
        return 2
    validator = jsonschema.Draft202012Validator(schema)
    for path in sys.argv[2:]:
        try:
            with open(path, encoding="utf-8") as handle:
                document = json.load(handle)
        except (ValueError, OSError) as error:
            print(f"invalid {path}: not readable JSON: {error}")
            continue
        errors = sorted(validator.iter_errors(document), key=lambda e: list(e.absolute_path))
        if errors:
            where = "/" + "/".join(str(part) for part in errors[0].absolute_path)
            print(f"invalid {path}: {where}: {errors[0].message}")
        else:
            print(f"valid {path}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
