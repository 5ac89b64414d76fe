"""Reader of the CSV tables the tools write: dem-solve's history.csv and profile.csv, dem-post's
curves (curves/*.csv).

The format (docs/solver.md, "Run directory"; docs/file-formats.md): lines that start with '#' are
comments (provenance, and in a uniaxial test the geometry of the gauges and columns, e.g.
"# gauge_0: y0 = 0.0055 m, y1 = 0.0555 m"); the first other line names the columns, each as
"name [unit]" ("stress [Pa]", "strain [1]"); every further line is one row of numbers. Values are
SI, in the unit the header gives.
"""
import csv


def column_name(cell):
    """The name of a header cell: "stress [Pa]" -> "stress"."""
    return cell.split(" [")[0].strip()


def column_unit(cell):
    """The unit of a header cell: "stress [Pa]" -> "Pa"; "" when the cell names none."""
    return cell.split(" [", 1)[1].rstrip().rstrip("]") if " [" in cell else ""


def _rows(path):
    with open(path, encoding="utf-8") as f:
        return list(csv.reader(line for line in f if not line.startswith("#")))


def read_history(path):
    """{column name: [float, ...]} of a table; rows whose length differs from the header's (a row
    still being written) are left out."""
    rows = _rows(path)
    names = [column_name(c) for c in rows[0]]
    cols = {n: [] for n in names}
    for r in rows[1:]:
        if len(r) != len(names):
            continue
        for n, v in zip(names, r):
            cols[n].append(float(v))
    return cols


def read_units(path):
    """{column name: unit} of a table's header."""
    return {column_name(c): column_unit(c) for c in _rows(path)[0]}


def read_comments(path):
    """The comment lines before the header, without the leading '#' and blank."""
    out = []
    with open(path, encoding="utf-8") as f:
        for line in f:
            if not line.startswith("#"):
                break
            out.append(line[1:].strip())
    return out
