"""Tables written as Markdown (for reading) and CSV (for machines), atomically."""

from __future__ import annotations

import os

import pandas as pd

from jns.io.outputs import atomic_output


def write_table(
    table: pd.DataFrame,
    markdown_path: str | os.PathLike,
    csv_path: str | os.PathLike,
    title: str = "",
    notes: str = "",
) -> None:
    """``table`` as a Markdown file (``title`` heading, the table, ``notes`` below) and a CSV file."""
    with atomic_output(csv_path) as tmp:
        table.to_csv(tmp, index=False)
    text = (f"# {title}\n\n" if title else "") + table.to_markdown(index=False, floatfmt=".4g") + "\n"
    if notes:
        text += f"\n{notes.strip()}\n"
    with atomic_output(markdown_path) as tmp:
        with open(tmp, "w") as out:
            out.write(text)
