"""Prompt templates (text files shipped in the package) and their renderers.

Templates are Markdown files next to this module with ``$name`` placeholders
(``string.Template``: JSON braces in the examples need no escaping; a literal dollar sign
is ``$$``). ``render`` fails loudly on a missing field, so a template and its renderer
cannot drift apart silently.
"""

from __future__ import annotations

from importlib import resources
from string import Template

__all__ = ["load_template", "render", "template_fields", "template_names"]


def template_names() -> list[str]:
    """Names of the shipped templates (file names without ``.md``)."""
    root = resources.files(__name__)
    return sorted(e.name[:-3] for e in root.iterdir() if e.is_file() and e.name.endswith(".md"))


def load_template(name: str) -> str:
    """The text of template ``name`` (``translate_command`` → ``translate_command.md``)."""
    entry = resources.files(__name__).joinpath(f"{name}.md")
    if not entry.is_file():
        raise KeyError(
            f"no prompt template {name!r}; the templates are: {', '.join(template_names())}"
        )
    return entry.read_text(encoding="utf-8")


def template_fields(name: str) -> set[str]:
    """The ``$placeholders`` template ``name`` interpolates."""
    return set(Template(load_template(name)).get_identifiers())


def render(name: str, **fields: str) -> str:
    """Template ``name`` with every placeholder filled (``KeyError`` if one is missing)."""
    return Template(load_template(name)).substitute(fields)
