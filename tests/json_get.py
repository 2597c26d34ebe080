"""Prints the value at a dotted path of a JSON file: json_get.py FILE PATH [PATH...].

Objects and lists print as JSON, strings as themselves, numbers as JSON numbers. A missing file
or key prints nothing and exits 1, so a shell comparison against it cannot pass by accident.
"""
import json
import sys


def lookup(document, path):
    value = document
    for part in path.split("."):
        if isinstance(value, list):
            value = value[int(part)]
        else:
            value = value[part]
    return value


def main():
    try:
        with open(sys.argv[1]) as f:
            document = json.load(f)
        for path in sys.argv[2:]:
            value = lookup(document, path)
            if isinstance(value, (dict, list)):
                print(json.dumps(value))
            elif isinstance(value, bool):
                print("true" if value else "false")
            else:
                print(value)
    except (OSError, ValueError, KeyError, IndexError, TypeError):
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main())
