"""Summary CSV (docs/user-guide.md#outputs): one row per run, SI units, written atomically."""

from __future__ import annotations

import csv
import io
import math
from collections.abc import Iterable, Mapping
from pathlib import Path
from typing import Any

from tensim.io.atomic import write_text_atomic
from tensim.post.stats import summary_defaults

#: Columns first in this order; any others (swept parameters, extra statistics) follow.
LEADING = list(summary_defaults())


def _cell(value: Any) -> str:
    if isinstance(value, bool):
        return str(value)
    if isinstance(value, float | int) and not isinstance(value, bool):
        number = float(value) if isinstance(value, float) else int(value)
        if isinstance(number, float) and math.isnan(number):
            return ""
        return repr(number)
    if value is None:
        return ""
    return str(value)


def summary_text(rows: Iterable[Mapping[str, Any]]) -> str:
    """CSV text of summary rows; columns are the union, the standard columns first."""
    rows = list(rows)
    columns = list(LEADING)
    for row in rows:
        for key in row:
            if key not in columns:
                columns.append(key)
    buffer = io.StringIO()
    writer = csv.writer(buffer, lineterminator="\n")
    writer.writerow(columns)
    for row in rows:
        writer.writerow([_cell(row.get(c, "")) for c in columns])
    return buffer.getvalue()


def write_summary(rows: Iterable[Mapping[str, Any]], path: Path) -> Path:
    """Write the summary CSV atomically."""
    write_text_atomic(path, summary_text(rows))
    return path


def write_rows(rows: Iterable[Mapping[str, Any]], path: Path) -> Path:
    """Write rows as CSV atomically, columns in first-seen order (no default columns added)."""
    rows = list(rows)
    columns: list[str] = []
    for row in rows:
        columns += [key for key in row if key not in columns]
    buffer = io.StringIO()
    writer = csv.writer(buffer, lineterminator="\n")
    writer.writerow(columns)
    for row in rows:
        writer.writerow([_cell(row.get(c, "")) for c in columns])
    write_text_atomic(path, buffer.getvalue())
    return path


def read_summary(path: Path) -> list[dict[str, str]]:
    """Rows of a summary CSV as string dictionaries."""
    with path.open(newline="", encoding="utf-8") as f:
        return list(csv.DictReader(f))
