"""The codec of the ``metrics`` bundle group: no other module reads or writes it.

Layout (``docs/bundle.md``)::

    metrics/   attrs: values (the F-score family with its protocol and range, mesh statistics,
               GT-free rendering metrics; docs/metrics.md)
"""

from __future__ import annotations

from typing import Any

from sparis.data.bundle import Bundle, read_attr

METRICS = "metrics"


def write_metrics(bundle: Bundle, values: dict[str, Any], config: dict[str, Any] | None = None) -> None:
    """Stage ``metrics``: the values, plain JSON data, and the evaluation's config."""
    with bundle.stage(METRICS) as g:
        g.attrs["values"] = values
        g.attrs["config"] = config or {}


def read_metrics(bundle: Bundle) -> dict[str, Any]:
    """The metrics stage's values ({} before the stage has run)."""
    if not bundle.is_complete(METRICS):
        return {}
    return dict(read_attr(bundle.require(METRICS), "values", {}))
