"""Citations in the code point at sections that exist, in pages of this repository.

Every ``docs/<page>.md#<anchor>`` cited in ``tensim/``, ``tests/``, ``bench/``, ``tools/`` or
``cases/`` must be the GitHub slug of a heading of that page (lowercase, spaces to ``-``,
punctuation other than ``-`` and ``_`` dropped); and no file may cite a section of the
external specification or an issue number, which nobody who clones can follow (the two
forms are the pattern ``FOREIGN`` below).
"""

from __future__ import annotations

import re
from pathlib import Path

import pytest

REPO = Path(__file__).resolve().parents[2]
DOCS = REPO / "docs"
SCANNED = ("tensim", "tests", "bench", "tools", "cases")
SUFFIXES = {".py", ".yaml", ".yml", ".toml", ".md", ".cfg", ".txt"}

CITATION = re.compile(r"docs/([\w-]+\.md)#([\w-]+)")
# "--values SPEC" is the sweep option's metavar (a value specification), not a citation.
FOREIGN = re.compile(r"(?<!--values )\bSPEC\b|\b[Ii]ssues? #?\d+")


def github_slug(heading: str) -> str:
    """The anchor GitHub gives a Markdown heading."""
    text = heading.strip().lower()
    text = re.sub(r"[^\w\- ]", "", text)
    return text.replace(" ", "-")


def _anchors(page: Path) -> set[str]:
    anchors: set[str] = set()
    in_code = False
    for line in page.read_text(encoding="utf-8").splitlines():
        if line.startswith("```"):
            in_code = not in_code
        elif not in_code and (match := re.match(r"#{1,6} (.+)", line)):
            anchors.add(github_slug(match.group(1)))
    return anchors


def _files() -> list[Path]:
    return sorted(
        path
        for folder in SCANNED
        for path in (REPO / folder).rglob("*")
        if path.is_file()
        and path.suffix in SUFFIXES
        and "__pycache__" not in path.parts
        and path != Path(__file__).resolve()  # its pattern spells the forbidden forms
    )


def test_github_slug() -> None:
    assert github_slug("Stick-slip and the Moreau step") == "stick-slip-and-the-moreau-step"
    assert github_slug("Platform: Capytaine and WAMIT") == "platform-capytaine-and-wamit"
    assert github_slug("The 4 Fs n jump") == "the-4-fs-n-jump"


def test_every_cited_anchor_exists() -> None:
    pages = {page.name: _anchors(page) for page in DOCS.glob("*.md")}
    missing = []
    cited = 0
    for path in _files():
        text = path.read_text(encoding="utf-8", errors="replace")
        for lineno, line in enumerate(text.splitlines(), start=1):
            for page, anchor in CITATION.findall(line):
                cited += 1
                if anchor not in pages.get(page, set()):
                    missing.append(f"{path.relative_to(REPO)}:{lineno}: docs/{page}#{anchor}")
    assert cited > 50, "the citation pattern found almost nothing: is the scan broken?"
    assert not missing, "citations of missing docs sections:\n" + "\n".join(missing)


@pytest.mark.parametrize(
    "path", [p for p in _files() if p.suffix != ".md"], ids=lambda p: str(p.relative_to(REPO))
)
def test_no_spec_or_issue_citations(path: Path) -> None:
    rel = path.relative_to(REPO).as_posix()
    found = [
        f"{rel}:{lineno}: {line.strip()}"
        for lineno, line in enumerate(path.read_text(encoding="utf-8").splitlines(), start=1)
        if FOREIGN.search(line)
    ]
    assert not found, "cite docs/<page>.md#<section> instead:\n" + "\n".join(found)
