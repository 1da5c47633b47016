"""Checks a run's summary.json against conditions and prints each value.

  check_summary.py SUMMARY 'particles.audit.max_overlap < 0.01' ...

Each condition is `dotted.key OP number` with OP one of < <= > >= ==; a
missing key or a NaN fails. Exit 1 when any condition fails.
"""
import json
import math
import operator
import sys

OPS = {"<=": operator.le, ">=": operator.ge, "==": operator.eq, "<": operator.lt, ">": operator.gt}


def lookup(table, dotted):
    for part in dotted.split("."):
        table = table[part]
    return table


def main():
    summary = json.load(open(sys.argv[1]))
    failed = 0
    for cond in sys.argv[2:]:
        for name, op in OPS.items():  # two-character operators first
            if f" {name} " in cond:
                key, limit = (s.strip() for s in cond.split(f" {name} "))
                break
        else:
            sys.exit(f"check_summary: no operator in '{cond}'")
        try:
            value = float(lookup(summary, key))
            ok = not math.isnan(value) and op(value, float(limit))
        except KeyError:
            value, ok = "missing", False
        print(f"  {'ok  ' if ok else 'FAIL'} {key} = {value} ({name} {limit})")
        failed += not ok
    sys.exit(1 if failed else 0)


main()
