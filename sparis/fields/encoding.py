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
        self.corners: torch.Tensor
        self.register_buffer(
            "corners", torch.tensor([[i >> 2 & 1, i >> 1 & 1, i & 1] for i in range(8)]), persistent=False
        )

    @property
    def out_dim(self) -> int:
        return self.config.levels * self.config.features

    def _index(self, cell: torch.Tensor, level: int) -> torch.Tensor:
        res, size = self.resolutions[level], self.sizes[level]
        if size == (res + 1) ** 3:  # dense
            idx = cell[..., 0] * (res + 1) ** 2 + cell[..., 1] * (res + 1) + cell[..., 2]
        else:
            idx = (cell[..., 0] * _PRIMES[0]) ^ (cell[..., 1] * _PRIMES[1]) ^ (cell[..., 2] * _PRIMES[2])
            idx = idx % size
        return idx + self.offsets[level]

    def forward(self, points: torch.Tensor) -> torch.Tensor:
        # One level at a time: measured faster on CPU than one gather over all levels (smaller tensors).
        x = ((points + self.bound) / (2 * self.bound)).clamp(0.0, 1.0)
        corner = self.corners.bool()[None]
        out = []
        for level, res in enumerate(self.resolutions):
            pos = x * res
            base = pos.floor().clamp(max=res - 1)
            frac = pos - base  # (N, 3), differentiable in x
            cell = base.long()[:, None, :] + self.corners[None]  # (N, 8, 3)
            w = torch.where(corner, frac[:, None, :], 1 - frac[:, None, :]).prod(-1)  # (N, 8)
            feats = self.table[self._index(cell, level)]  # (N, 8, F)
            out.append((w[..., None] * feats).sum(1))
        return torch.cat(out, dim=-1)
