"""Epipolar weights of matches (paper Eq. 11 and the authors' code variant; see docs/priors.md)."""

from __future__ import annotations

import torch

from sparis.geometry.epipolar import sampson_distance, symmetric_epipolar_distance

VARIANTS = ("code", "paper")


def epipolar_weight(
    F: torch.Tensor, x_ref: torch.Tensor, x_src: torch.Tensor, variant: str = "code", gamma: float = 0.1
) -> torch.Tensor:
    """Per-match weight from how far the match lies from its epipolar line.

    - ``paper``: ``w = 1/2 (1 - sigmoid(gamma * d_Sampson))`` (Eq. 11; 1/4 at zero distance), with
      ``d_Sampson`` in squared pixels (H&Z 11.9).
    - ``code``: ``w = 2 (1 - sigmoid(gamma * d_sym))`` with the symmetric epipolar distance in pixels
      (the authors' implementation; 1 at zero distance, range (0, 1]).

    Args:
        F: ``(3, 3)`` with ``x_src^T F x_ref = 0``; x_ref, x_src: ``(N, 2)`` pixels; gamma: sharpness.
    Returns:
        ``(N,)`` weights, decreasing in the distance.
    """
    if variant == "paper":
        return 0.5 * (1.0 - torch.sigmoid(gamma * sampson_distance(F, x_ref, x_src)))
    if variant == "code":
        return 2.0 * (1.0 - torch.sigmoid(gamma * symmetric_epipolar_distance(F, x_ref, x_src)))
    raise ValueError(f"unknown epipolar weight variant {variant!r}; use one of {VARIANTS}")
