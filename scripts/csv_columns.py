"""Reading dermadyn CSV files by column name, with file and line in every error."""
import csv
import sys


def read_columns(path, required):
    """Columns of `path` as lists of floats: all of them, after checking that `required` are
    there. Exits with the file, line and column on bad input."""
    with open(path, newline="") as f:
        rows = list(csv.reader(f))
    if not rows:
        sys.exit(f"{path}: empty file, expected a dermadyn CSV")
    header = rows[0]
    missing = [c for c in required if c not in header]
    if missing:
        sys.exit(f"{path}:1: missing columns {missing}, found {header}")
    cols = {name: [] for name in header}
    for line, row in enumerate(rows[1:], start=2):
        if len(row) != len(header):
            sys.exit(f"{path}:{line}: expected {len(header)} values, found {len(row)}")
        for name, value in zip(header, row):
            try:
                cols[name].append(float(value))
            except ValueError:
                sys.exit(f"{path}:{line}: column {name}: expected a number, found {value!r}")
    return cols
