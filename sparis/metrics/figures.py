"""A run as pictures (matplotlib, no display): the loss curves, each view's priors on its image (coloured
by their error against GT depth where the input has it, else by certainty) with its source view, and the
metrics; ``report_html`` puts them and the numbers in one self-contained page (no network)."""

from __future__ import annotations

import base64
import html
import json
from pathlib import Path
from typing import Any

import matplotlib

matplotlib.use("Agg")  # files only; never a window

import matplotlib.pyplot as plt
import numpy as np

from sparis.data.bundle import Bundle
from sparis.engine.checkpoint import is_trained, training_info
from sparis.metrics.codec import read_metrics
from sparis.priors.codec import has_priors, read_priors

#: prior error colour scale, metres (the F-score threshold)
ERROR_SCALE_M = 0.05
FIGURES = ("loss.png", "priors.png", "metrics.png")


def loss_figure(history: list[dict[str, float]]) -> plt.Figure:
    """Every loss term over the training iterations (log scale)."""
    fig, ax = plt.subplots(figsize=(7, 4), dpi=100)
    its = [h["iteration"] for h in history]
    for key in sorted({k for h in history for k in h} - {"iteration", "beta"}):
        values = [h.get(key, np.nan) for h in history]
        if np.nanmax(np.abs(values)) > 0:
            ax.plot(its, values, label=key, lw=2.5 if key == "total" else 1.2)
    ax.set_yscale("log")
    ax.set_xlabel("iteration")
    ax.set_ylabel("loss")
    ax.set_title("training losses")
    ax.grid(alpha=0.3)
    ax.legend(fontsize=8, ncol=2)
    fig.tight_layout()
    return fig


def priors_figure(bundle: Bundle, max_views: int = 24) -> plt.Figure:
    """Each selected view with its prior pixels: by error against the input's depth maps (0..5 cm) when
    it has them, else by certainty; the title names the source view and the counts."""
    priors = read_priors(bundle)
    views = bundle.sampling().selected.tolist()[:max_views]
    depth = bundle.extra("depth") if bundle.has_extra("depth") else None
    cols = min(4, len(views))
    rows = (len(views) + cols - 1) // cols
    fig, axes = plt.subplots(rows, cols, figsize=(3.2 * cols, 2.6 * rows + 0.6), dpi=100, squeeze=False)
    scatter = None
    for ax, v in zip(axes.flat, views, strict=False):
        ax.imshow(bundle.image(v))
        tri, plane = priors.triangulated.get(v), priors.plane.get(v)
        pix = [p.pixel for p in (tri, plane) if p is not None and len(p.depth)]
        dep = [p.depth for p in (tri, plane) if p is not None and len(p.depth)]
        cert = [p.certainty for p in (tri, plane) if p is not None and len(p.depth)]
        if pix:
            xy, z, c = np.concatenate(pix), np.concatenate(dep), np.concatenate(cert)
            if depth is not None:
                d = depth[v][
                    np.clip(np.round(xy[:, 1]).astype(int), 0, depth.shape[1] - 1),
                    np.clip(np.round(xy[:, 0]).astype(int), 0, depth.shape[2] - 1),
                ]
                value = np.where(d > 0, np.abs(z - d), np.nan)
                scatter = ax.scatter(*xy.T, c=value, s=2, cmap="RdYlGn_r", vmin=0, vmax=ERROR_SCALE_M)
            else:
                scatter = ax.scatter(*xy.T, c=c, s=2, cmap="viridis", vmin=0, vmax=1)
        source = f"source {bundle.names[tri.source]}" if tri is not None else "no source"
        counts = f"{len(tri.depth) if tri else 0} + {len(plane.depth) if plane else 0} planes"
        ax.set_title(f"{bundle.names[v]}: {source}\n{counts}", fontsize=8)
        ax.axis("off")
    for ax in list(axes.flat)[len(views) :]:
        ax.axis("off")
    if scatter is not None:
        label = "|prior - GT depth|, m" if depth is not None else "certainty"
        fig.colorbar(scatter, ax=axes, shrink=0.6, label=label)
    fig.suptitle("priors per view (triangulated + plane)")
    return fig


def metrics_figure(values: dict[str, Any]) -> plt.Figure:
    """Precision, recall and F-score (with a GT mesh) and accuracy / completeness in cm."""
    fig, (left, right) = plt.subplots(1, 2, figsize=(7, 3), dpi=100)
    names = [k for k in ("precision", "recall", "fscore") if k in values]
    if names:
        left.bar(names, [values[k] for k in names], color=["#4c72b0", "#55a868", "#c44e52"][: len(names)])
        left.set_ylim(0, 1)
        left.set_title(f"at {values.get('threshold', 0.05) * 100:.0f} cm")
        for i, k in enumerate(names):
            left.text(i, values[k] + 0.02, f"{values[k]:.3f}", ha="center", fontsize=9)
        dist = [k for k in ("accuracy", "completeness") if k in values]
        right.bar(dist, [values[k] * 100 for k in dist], color="#8172b2")
        right.set_ylabel("cm")
        right.set_title("mean distance")
    else:
        mesh = values.get("mesh", {})
        left.text(0.5, 0.5, "no GT mesh: no F-score", ha="center", va="center")
        left.axis("off")
        right.axis("off")
        right.text(0.5, 0.5, f"{mesh.get('faces', 0)} faces", ha="center", va="center")
    fig.tight_layout()
    return fig


def write_figures(bundle: Bundle, out: Path) -> list[Path]:
    """``loss.png``, ``priors.png`` and ``metrics.png`` of a finished run into ``out``."""
    out.mkdir(parents=True, exist_ok=True)
    written = []
    values = read_metrics(bundle)
    made = {
        "loss.png": (lambda: loss_figure(list(training_info(bundle)["history"])))
        if is_trained(bundle)
        else None,
        "priors.png": (lambda: priors_figure(bundle)) if has_priors(bundle) else None,
        "metrics.png": (lambda: metrics_figure(values)) if values else None,
    }
    for name, build in made.items():
        if build is None:
            continue
        fig = build()
        fig.savefig(out / name)
        plt.close(fig)
        written.append(out / name)
    return written


def report_html(out: Path) -> Path:
    """``out/report.html``: the run's figures (embedded) and its metrics, one page with no links out."""
    metrics = json.loads((out / "metrics.json").read_text()) if (out / "metrics.json").exists() else {}
    parts = [
        "<!doctype html><html><head><meta charset='utf-8'><title>Sparis run</title>",
        "<style>body{font-family:sans-serif;max-width:1100px;margin:2em auto;color:#222}"
        "img{max-width:100%;border:1px solid #ddd}td,th{padding:2px 10px;text-align:left}"
        "table{border-collapse:collapse}tr:nth-child(even){background:#f4f4f4}</style></head><body>",
        f"<h1>Sparis run: {html.escape(out.name)}</h1>",
    ]
    rows = [(k, v) for k, v in metrics.items() if isinstance(v, (int, float, str))]
    if rows:
        parts.append("<h2>Metrics</h2><table>")
        parts += [f"<tr><th>{html.escape(k)}</th><td>{html.escape(_fmt(v))}</td></tr>" for k, v in rows]
        parts.append("</table>")
    seconds = metrics.get("seconds") or {}
    if seconds:
        parts.append("<h2>Seconds per stage</h2><table>")
        parts += [f"<tr><th>{html.escape(k)}</th><td>{v:.1f}</td></tr>" for k, v in seconds.items()]
        parts.append("</table>")
    for name, title in zip(FIGURES, ("Losses", "Priors", "Scores"), strict=True):
        if (out / name).exists():
            data = base64.b64encode((out / name).read_bytes()).decode()
            parts.append(f"<h2>{title}</h2><img alt='{name}' src='data:image/png;base64,{data}'>")
    parts.append("</body></html>")
    path = out / "report.html"
    path.write_text("\n".join(parts))
    return path


def _fmt(value: Any) -> str:
    return f"{value:.4g}" if isinstance(value, float) else str(value)
