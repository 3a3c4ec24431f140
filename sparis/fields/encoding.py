"""Multi-resolution hash-grid encoding (Instant-NGP) in pure PyTorch.

Trilinear interpolation is written with differentiable tensor ops, so autograd can differentiate it
twice; a lookup also returns its partial derivatives (``GridLookup``), from which the SDF field builds
its input gradient as ordinary tensor ops, without custom kernels. Coarse levels that fit the table
are indexed densely; finer ones are hashed.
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
        self.cells: torch.Tensor  #: (levels,) cells per side, on the table's device (no copy per lookup)
        self.register_buffer("cells", torch.tensor(self.resolutions, dtype=torch.float32), persistent=False)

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
        return self.lookup(points)[0]

    def lookup(self, points: torch.Tensor) -> tuple[torch.Tensor, GridLookup]:
        """``(N, 3)`` points -> the encoding ``(N, levels * features)`` and what its input gradient
        needs (:meth:`GridLookup.input_vjp`). Differentiable in the points and the table."""
        # All active levels in one gather (index_select: several times faster on CPU than advanced
        # indexing) and trilinear interpolation as three lerps, whose differences are the partial
        # derivatives the input gradient reuses.
        n, feat = len(points), self.config.features
        raw = (points + self.bound) / (2 * self.bound)
        x = raw.clamp(0.0, 1.0)
        levels = max(0, min(self.active_levels, self.config.levels))
        res = self.cells[:levels].to(x.dtype)
        pos = x[:, None, :] * res[None, :, None]  # (N, L, 3)
        base = torch.minimum(pos.floor(), (res - 1)[None, :, None])
        frac = pos - base
        lo = base.long()
        rows = torch.stack([self._index(lo[:, i], i) for i in range(levels)], 1) if levels else lo[:, :0]
        rows = rows.reshape(n, levels, 8)  # (N, L, 8) table rows of each level's cell corners
        c = _Gather.apply(self.table, rows).reshape(n, levels, 2, 2, 2, feat)  # corners (x, y, z)
        fx, fy, fz = frac[..., 0, None], frac[..., 1, None, None], frac[..., 2, None, None, None]
        dz = c[..., 1, :] - c[..., 0, :]  # (N, L, 2, 2, F): along z, per (x, y) corner
        cz = c[..., 0, :] + fz * dz
        dy = cz[:, :, :, 1] - cz[:, :, :, 0]  # (N, L, 2, F)
        cy = cz[:, :, :, 0] + fy * dy
        dx = cy[:, :, 1] - cy[:, :, 0]  # (N, L, F)
        enc = (cy[:, :, 0] + fx * dx).reshape(n, levels * feat)
        if levels < self.config.levels:  # finer levels output zeros until coarse-to-fine reaches them
            enc = torch.cat([enc, enc.new_zeros(n, (self.config.levels - levels) * feat)], -1)
        # clamp passes gradients on [0, 1] inclusive, and so does this mask
        scale = ((raw >= 0) & (raw <= 1)).to(x.dtype) / (2 * self.bound)
        return enc, GridLookup(frac, dx, dy, dz, res, scale)


@dataclass
class GridLookup:
    """One lookup's trilinear partial derivatives, per point and level (``F`` features per level)."""

    frac: torch.Tensor  #: (N, L, 3) position inside the cell, per axis in [0, 1]
    dx: torch.Tensor  #: (N, L, F) d enc / d frac_x
    dy: torch.Tensor  #: (N, L, 2, F) z-interpolated differences along y, per x corner
    dz: torch.Tensor  #: (N, L, 2, 2, F) corner differences along z, per (x, y) corner
    res: torch.Tensor  #: (L,) cells per side of each level
    scale: torch.Tensor  #: (N, 3) d frac / d point per cell, 0 outside the box (the clamp)

    def input_vjp(self, u: torch.Tensor) -> torch.Tensor:
        """``u (N, levels * F)`` -> ``(N, 3)``: the gradient of ``sum(u * enc)`` w.r.t. the points, as
        differentiable tensor ops (no double backward needed for the eikonal term)."""
        n, levels, feat = self.dx.shape
        u = u[:, : levels * feat].reshape(n, levels, feat)
        fx, fy = self.frac[..., 0, None], self.frac[..., 1, None, None]
        d_y = self.dy[:, :, 0] + fx * (self.dy[:, :, 1] - self.dy[:, :, 0])
        dzy = self.dz[:, :, :, 0] + fy * (self.dz[:, :, :, 1] - self.dz[:, :, :, 0])  # (N, L, 2, F)
        d_z = dzy[:, :, 0] + fx * (dzy[:, :, 1] - dzy[:, :, 0])
        g = torch.stack([(self.dx * u).sum(-1), (d_y * u).sum(-1), (d_z * u).sum(-1)], -1)  # (N, L, 3)
        return (g * self.res[None, :, None]).sum(1) * self.scale


class _Gather(torch.autograd.Function):
    """``table[rows]`` whose backward sums by ``bincount`` (float64, deterministic, about 3x faster on
    CPU than the scatter that ``table[rows]``'s own backward runs)."""

    @staticmethod
    def forward(ctx, table: torch.Tensor, rows: torch.Tensor) -> torch.Tensor:
        ctx.save_for_backward(rows)
        ctx.table_rows = table.shape[0]
        return table.index_select(0, rows.reshape(-1)).reshape(*rows.shape, table.shape[1])

    @staticmethod
    def backward(ctx, grad: torch.Tensor):
        (rows,) = ctx.saved_tensors
        flat, g = rows.reshape(-1), grad.reshape(-1, grad.shape[-1])
        if torch.is_grad_enabled():  # a double backward through the table: keep it differentiable
            return g.new_zeros(ctx.table_rows, g.shape[1]).index_add(0, flat, g), None
        sums = [torch.bincount(flat, weights=g[:, k], minlength=ctx.table_rows) for k in range(g.shape[1])]
        return torch.stack(sums, -1).to(grad.dtype), None
