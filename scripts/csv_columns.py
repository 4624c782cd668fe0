"""Reading dermadyn CSV files by column name, with file and line in every error."""
import csv
import sys


def read_table(path, required, what="a dermadyn CSV"):
    """Header and data rows of `path` (the first data row is line 2), after checking that the
    file has a header holding `required` and that every row has as many values. Exits with the
    file and line on bad input."""
    with open(path, newline="") as f:
        rows = list(csv.reader(f))
    if not rows:
        sys.exit(f"{path}: empty file, expected {what}")
    header = rows[0]
    missing = [c for c in required if c not in header]
    if missing:
        sys.exit(f"{path}:1: missing columns {missing}, found {header}")
    for line, row in enumerate(rows[1:], start=2):
        if len(row) != len(header):
            sys.exit(f"{path}:{line}: expected {len(header)} values, found {len(row)}")
    return header, rows[1:]


def read_columns(path, required):
    """Columns of `path` as lists of floats: all of them, after checking that `required` are
    there. Exits with the file, line and column on bad input."""
    header, rows = read_table(path, required)
    cols = {name: [] for name in header}
    for line, row in enumerate(rows, start=2):
        for name, value in zip(header, row):
            try:
                cols[name].append(float(value))
            except ValueError:
                sys.exit(f"{path}:{line}: column {name}: expected a number, found {value!r}")
    return cols
