"""The optimiser both fitting loops use: Adam with its own learning rate for hash-grid features."""

from __future__ import annotations

import torch
from torch import nn

from sparis.fields.encoding import HashGrid


def grid_adam(module: nn.Module, lr: float, lr_grid: float) -> torch.optim.Adam:
    """Adam over ``module``: group 0 the MLPs and the rest at ``lr``, group 1 the hash-grid tables at
    ``lr_grid`` (Instant-NGP's betas and epsilon)."""
    grid_ids = {id(p) for m in module.modules() if isinstance(m, HashGrid) for p in m.parameters()}
    grid = [p for p in module.parameters() if id(p) in grid_ids]
    rest = [p for p in module.parameters() if id(p) not in grid_ids]
    return torch.optim.Adam(
        [{"params": rest, "lr": lr}, {"params": grid, "lr": lr_grid}], betas=(0.9, 0.99), eps=1e-15
    )
