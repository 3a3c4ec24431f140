"""Multi-resolution hash-grid encoding (Instant-NGP) in pure PyTorch.

Trilinear interpolation is written with differentiable tensor ops, so autograd gives the SDF gradient
and its derivative (for the eikonal loss) without custom kernels. Coarse levels that fit the table are
indexed densely; finer ones are hashed.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import torch
from torch import nn

_PRIMES = (1, 2654435761, 805459861)


@dataclass(frozen=True)
class GridConfig:
    """Hash-grid encoding settings."""

    levels: int = 12  #: resolution levels
    features: int = 2  #: features per level
    log2_table: int = 17  #: log2 of the entries per level
    base_resolution: int = 16  #: coarsest grid cells per side
    max_resolution: int = 512  #: finest grid cells per side
    init_scale: float = 1e-4  #: features start uniform in +-init_scale


class HashGrid(nn.Module):
    """``(N, 3)`` points in ``[-bound, bound]^3`` -> ``(N, levels * features)``."""

    def __init__(self, config: GridConfig, bound: float):
        super().__init__()
        self.config = config
        self.bound = bound
        growth = math.exp(
            (math.log(config.max_resolution) - math.log(config.base_resolution)) / max(1, config.levels - 1)
        )
        self.resolutions = [math.floor(config.base_resolution * growth**i) for i in range(config.levels)]
        table = 2**config.log2_table
        self.sizes = [min(table, (r + 1) ** 3) for r in self.resolutions]
        self.offsets = [0]
        for s in self.sizes:
            self.offsets.append(self.offsets[-1] + s)
        self.table = nn.Parameter((torch.rand(self.offsets[-1], config.features) * 2 - 1) * config.init_scale)
        #: levels in use, coarsest first; finer ones output zeros (coarse-to-fine training sets this)
        self.active_levels = config.levels
        self.primes: torch.Tensor
        self.register_buffer("primes", torch.tensor(_PRIMES), persistent=False)

    @property
    def out_dim(self) -> int:
        return self.config.levels * self.config.features

    def _index(self, lo: torch.Tensor, level: int) -> torch.Tensor:
        """``(N, 3)`` lower cell corners -> ``(N, 8)`` table rows of the cell's corners, corner ``i`` at
        offset ``(i >> 2 & 1, i >> 1 & 1, i & 1)``."""
        res, size = self.resolutions[level], self.sizes[level]
        ends = torch.stack([lo, lo + 1], -1)  # (N, 3, 2): per axis, the low and high corner coordinate
        dense = size == (res + 1) ** 3
        if dense:
            ends = ends * torch.tensor([(res + 1) ** 2, res + 1, 1], device=lo.device)[None, :, None]
        else:
            ends = ends * self.primes[None, :, None]
        x, y, z = ends[:, 0, :, None, None], ends[:, 1, None, :, None], ends[:, 2, None, None, :]
        idx = x + y + z if dense else (x ^ y ^ z) % size
        return idx.reshape(-1, 8) + self.offsets[level]

    def forward(self, points: torch.Tensor) -> torch.Tensor:
        # One level at a time: measured faster on CPU than one gather over all levels (smaller tensors).
        # The 8 corner weights are outer products of per-axis weights, not a prod() over corners: prod's
        # backward (and its double backward, for the eikonal term) costs several times the forward.
        x = ((points + self.bound) / (2 * self.bound)).clamp(0.0, 1.0)
        out = []
        for level, res in enumerate(self.resolutions):
            if level >= self.active_levels:
                out.append(x.new_zeros(len(x), self.config.features))
                continue
            pos = x * res
            base = pos.floor().clamp(max=res - 1)
            frac = pos - base  # (N, 3), differentiable in x
            w = torch.stack([1 - frac, frac], -1)  # (N, 3, 2)
            w = (w[:, 0, :, None, None] * w[:, 1, None, :, None] * w[:, 2, None, None, :]).reshape(-1, 8)
            feats = self.table[self._index(base.long(), level)]  # (N, 8, F)
            out.append(torch.bmm(w[:, None, :], feats)[:, 0])
        return torch.cat(out, dim=-1)
