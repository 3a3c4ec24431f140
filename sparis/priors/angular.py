"""The angular filter that picks one source view per reference view (paper Eq. 9-10).

``S(r, i) = 1 - cos(sum_k c_k d_r^k, sum_k c_k d_i^k)``: the angle between the certainty-weighted mean
world ray directions of the matches of views r and i. Views with ``S <= eps`` look at the matched points
from (nearly) the same place, so they add no parallax; among the others the one with most confident
matches wins. If none passes, the view with most matches is taken (and flagged).
"""

from __future__ import annotations

import torch


def angular_score(dirs_ref: torch.Tensor, dirs_src: torch.Tensor, certainty: torch.Tensor) -> torch.Tensor:
    """Eq. 9 for one pair.

    Args:
        dirs_ref, dirs_src: ``(N, 3)`` unit world ray directions of the matched pixels in each view.
        certainty: ``(N,)`` match certainties.
    Returns:
        scalar ``1 - cos`` of the angle between the weighted sums (0 when there are no matches).
    """
    if len(certainty) == 0:
        return torch.zeros((), dtype=dirs_ref.dtype)
    a = (certainty[:, None] * dirs_ref).sum(0)
    b = (certainty[:, None] * dirs_src).sum(0)
    cos = torch.dot(a, b) / (a.norm() * b.norm()).clamp_min(torch.finfo(a.dtype).tiny)
    return 1.0 - cos.clamp(-1.0, 1.0)


def choose_source(scores: dict[int, float], counts: dict[int, int], eps: float) -> tuple[int, bool]:
    """Eq. 10: ``argmax_i [S(r, i) > eps] * H(r, i)``.

    Args:
        scores: angular score per candidate source view; counts: confident matches per candidate.
    Returns:
        ``(source, passed)``: ``passed`` is False when no candidate exceeded ``eps`` and the view with
        most matches was taken instead. Ties go to the lower view index.
    """
    if not counts:
        raise ValueError("no candidate source views")
    passing = [i for i in counts if scores.get(i, 0.0) > eps and counts[i] > 0]
    pool = passing or list(counts)
    return max(sorted(pool), key=lambda i: counts[i]), bool(passing)
