"""Where the browser tests find the site, its sources and its table of contents.

Environment variables point the tests at a scratch build: ``BOOK_HTML`` (the html
folder), ``BOOK_TOC`` (the table of contents, for the page list), ``BOOK_SOURCE`` (the
folder the toc's paths are relative to, with _config.yml) and ``BOOK_SCREENSHOTS``.
"""

from __future__ import annotations

import os
from pathlib import Path

import yaml

ROOT = Path(__file__).resolve().parents[2]
SOURCE = Path(os.environ.get("BOOK_SOURCE", ROOT))
HTML = Path(os.environ.get("BOOK_HTML", ROOT / "_build" / "html"))
TOC = Path(os.environ.get("BOOK_TOC", ROOT / "_toc.yml"))
CONFIG = SOURCE / "_config.yml"
SCREENSHOTS = Path(os.environ.get("BOOK_SCREENSHOTS", ROOT / "_build" / "screenshots"))
CHROMIUM = "/usr/bin/chromium"
# No host but 127.0.0.1 resolves: a request to any other host fails at once, without
# leaving the machine, and the tests record it from the page's request events.
CHROMIUM_ARGS = [
    "--no-sandbox",
    "--disable-gpu",
    "--disable-background-networking",
    "--host-resolver-rules=MAP * ~NOTFOUND , EXCLUDE 127.0.0.1",
]
NAVIGATION_TIMEOUT_MS = 60_000


def toc_pages(toc: Path = TOC) -> list[str]:
    """Every document of a jb-book table of contents, in reading order (no suffix)."""
    data = yaml.safe_load(toc.read_text(encoding="utf-8"))
    pages = [data["root"]]

    def walk(entries):
        for entry in entries or []:
            if "file" in entry:
                pages.append(entry["file"])
            walk(entry.get("sections"))

    for part in data.get("parts", []):
        walk(part.get("chapters"))
    walk(data.get("chapters"))
    return [str(Path(p).with_suffix("")) if p.endswith((".md", ".ipynb")) else p for p in pages]


def is_notebook(page: str) -> bool:
    """A page is a notebook unless its source is Markdown (chapters are notebooks)."""
    return not (SOURCE / f"{page}.md").exists()


PAGES = toc_pages()
NOTEBOOK_PAGES = [p for p in PAGES if is_notebook(p)]
