"""Reading an `oabench run` result folder's CSV files, for the plot and test scripts beside it."""

import csv


def read_csv(path):
    """Rows of a CSV whose '#' lines are comments (episodes.csv's header), as dicts."""
    with open(path, newline="") as f:
        return list(csv.DictReader(line for line in f if not line.startswith("#")))


def number(text):
    """The cell as a float; None when it is empty, not a number, or NaN."""
    try:
        value = float(text)
    except (TypeError, ValueError):
        return None
    return value if value == value else None
