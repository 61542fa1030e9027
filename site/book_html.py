"""Fixes to the pages that jupyter-book 1.0.4's stack writes.

sphinx-thebe 0.3.1 adds its inline configuration script (``const THEBE_JS_URL = ...``)
on every ``env-before-read-docs``, which fires more than once in a build, so each page
declared the same ``const`` twice and the browser threw "Identifier 'THEBE_JS_URL' has
already been declared" on every page. Identical script tags are dropped here, keeping
the first.
"""

from __future__ import annotations

from sphinx.application import Sphinx


def _dedupe_scripts(app, pagename, templatename, context, doctree) -> None:
    scripts = context.get("script_files")
    if not scripts:
        return
    seen, kept = set(), []
    for js in scripts:
        # An inline script has filename None or "" depending on who added it.
        name = getattr(js, "filename", js) or ""
        key = (name, tuple(sorted(getattr(js, "attributes", {}).items())))
        if key not in seen:
            seen.add(key)
            kept.append(js)
    context["script_files"] = kept


def setup(app: Sphinx) -> dict[str, object]:
    app.connect("html-page-context", _dedupe_scripts, priority=900)
    return {"parallel_read_safe": True, "parallel_write_safe": True}
