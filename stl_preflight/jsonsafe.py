"""Non-finite numbers as valid JSON: one encoding, used by the store and the result models.

Robustness is legitimately infinite: ``G`` over an empty window holds vacuously (+∞), an
``F`` whose window lies past the flown signal cannot be met (−∞). JSON has no token for
either. Python's ``json`` writes a bare ``Infinity`` (invalid JSON: strict parsers and
``JSON.parse`` reject it), and pydantic's JSON mode writes ``null`` (the sign is lost, and
a schema that says "number" is contradicted, so an MCP client that validates structured
content raises). Here a non-finite float is written as one of the strings

    "Infinity", "-Infinity", "NaN"

— the spellings ``float()`` and pydantic's lax float parse back, so every reader gets the
number again with the conversion it already does — and schemas say so (``JsonFloat``).
"""

from __future__ import annotations

import json
import math
from pathlib import Path
from typing import Annotated, Any

import numpy as np
from pydantic import PlainSerializer, WithJsonSchema

TOKENS = ("Infinity", "-Infinity", "NaN")
JSON_FLOAT_SCHEMA: dict[str, Any] = {
    "anyOf": [
        {"type": "number"},
        {
            "type": "string",
            "enum": list(TOKENS),
            "description": "a non-finite value (+inf, -inf, nan), which JSON cannot write as a number",
        },
    ]
}


def token(value: float) -> float | str:
    """``value`` itself if finite, else its string token."""
    if math.isfinite(value):
        return value
    if math.isnan(value):
        return "NaN"
    return "Infinity" if value > 0 else "-Infinity"


def encode(value: Any) -> Any:
    """A copy of ``value`` in which every non-finite float is its token (numpy made plain)."""
    if isinstance(value, bool | int | str) or value is None:
        return value
    if isinstance(value, float):
        return token(value)
    if isinstance(value, np.generic):
        return encode(value.item())
    if isinstance(value, np.ndarray):
        return encode(value.tolist())
    if isinstance(value, dict):
        return {k: encode(v) for k, v in value.items()}
    if isinstance(value, list | tuple):
        return [encode(v) for v in value]
    if isinstance(value, Path):
        return str(value)
    raise TypeError(f"not JSON serialisable: {type(value).__name__}")


#: decimals kept in results: a micrometre, a microsecond; below the solvers' feasibility
#: tolerance (HiGHS 1e-7 on scaled rows) and far below any grid spacing (>= 1 cm)
RESULT_DECIMALS = 6


def rounded(value: Any, decimals: int = RESULT_DECIMALS) -> Any:
    """A copy of JSON data with every finite float rounded to ``decimals`` decimal places.

    A planner's robustness is a solver's floating-point answer: ``0.04999999999999982`` is
    ``0.05`` to every digit the solver can justify, and the noise only misleads a reader
    (or a model that repeats it). Decimal places, not significant digits, so large values
    (Unix times, long distances) keep their precision. Non-float values are returned as
    they are (the non-finite tokens of ``encode`` are strings).
    """
    if isinstance(value, float):
        return round(value, decimals) if math.isfinite(value) else value
    if isinstance(value, dict):
        return {k: rounded(v, decimals) for k, v in value.items()}
    if isinstance(value, list | tuple):
        return [rounded(v, decimals) for v in value]
    return value


def dumps(value: Any, **kwargs: Any) -> str:
    """Strict JSON text of ``value`` (``allow_nan=False`` after ``encode``)."""
    return json.dumps(encode(value), allow_nan=False, **kwargs)


JsonFloat = Annotated[
    float,
    PlainSerializer(token, return_type=float | str, when_used="json"),
    WithJsonSchema(JSON_FLOAT_SCHEMA),
]
"""A float field whose JSON form is a number or one of ``TOKENS``, with the matching schema."""


def loads(text: str) -> Any:
    """Parse JSON text (the tokens stay strings; ``float()`` turns them into numbers)."""
    return json.loads(text)
