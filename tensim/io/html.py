"""A self-contained HTML page from the small Markdown subset ``tensim report`` writes:
``#``/``##``/``###`` headings, ``|`` tables, ``![alt](file)`` images, ``-`` lists, paragraphs,
``**bold**`` and ```code```. No external resources: images are relative file names."""

from __future__ import annotations

import html
import re

STYLE = (
    "body{font-family:sans-serif;max-width:1100px;margin:2em auto;line-height:1.4}"
    "table{border-collapse:collapse;margin:1em 0;font-size:90%}"
    "td,th{border:1px solid #bbb;padding:3px 6px}th{background:#eee}"
    "img{max-width:100%}code{background:#f4f4f4}"
)
_IMAGE = re.compile(r"^!\[(?P<alt>[^\]]*)\]\((?P<src>[^)]+)\)$")


def _inline(text: str) -> str:
    out = html.escape(text, quote=False)
    out = re.sub(r"\*\*(.+?)\*\*", r"<b>\1</b>", out)
    return re.sub(r"`([^`]+)`", r"<code>\1</code>", out)


def _table(rows: list[str]) -> list[str]:
    cells = [[c.strip() for c in row.strip().strip("|").split("|")] for row in rows]
    body = [r for r in cells[1:] if not all(set(c) <= {"-", ":"} for c in r)]
    out = ["<table>", "<tr>" + "".join(f"<th>{_inline(c)}</th>" for c in cells[0]) + "</tr>"]
    out += ["<tr>" + "".join(f"<td>{_inline(c)}</td>" for c in r) + "</tr>" for r in body]
    return [*out, "</table>"]


def markdown_to_html(text: str, title: str) -> str:
    """The page of ``text`` (the Markdown subset above) with ``title``."""
    out = [
        "<!DOCTYPE html>",
        f'<html lang="en"><head><meta charset="utf-8"><title>{html.escape(title)}</title>',
        f"<style>{STYLE}</style></head><body>",
    ]
    lines = text.splitlines()
    i = 0
    while i < len(lines):
        line = lines[i]
        if line.startswith("|"):
            block = []
            while i < len(lines) and lines[i].startswith("|"):
                block.append(lines[i])
                i += 1
            out += _table(block)
            continue
        if line.startswith("- "):
            out.append("<ul>")
            while i < len(lines) and lines[i].startswith("- "):
                out.append(f"<li>{_inline(lines[i][2:])}</li>")
                i += 1
            out.append("</ul>")
            continue
        image = _IMAGE.match(line.strip())
        level = len(line) - len(line.lstrip("#"))
        if image:
            src, alt = html.escape(image["src"]), html.escape(image["alt"])
            out.append(f'<p><img src="{src}" alt="{alt}"></p>')
        elif 1 <= level <= 4 and line[level : level + 1] == " ":
            out.append(f"<h{level}>{_inline(line[level + 1 :])}</h{level}>")
        elif line.strip():
            out.append(f"<p>{_inline(line)}</p>")
        i += 1
    out.append("</body></html>")
    return "\n".join(out) + "\n"
