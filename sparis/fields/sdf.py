"""The SDF and colour fields (MonoSDF / VolSDF design, small MLPs on a hash grid for CPU speed).

SDF sign: positive in free space. Initialisation "inside-out": the SDF is an analytic sphere seen from
inside, ``radius - |x|`` (as a room is from its cameras), plus an MLP whose SDF output starts near zero.
Adding the sphere analytically makes the start exact for any network width (the SAL/IDR weight
initialisation is only approximate for the small CPU networks).
"""

from __future__ import annotations

import itertools
import math
from dataclasses import dataclass, field

import torch
from torch import nn

from sparis.fields.encoding import GridConfig, HashGrid


@dataclass(frozen=True)
class FieldConfig:
    """Network sizes and initialisation."""

    grid: GridConfig = field(default_factory=GridConfig)  #: encoding of the SDF network
    use_grid: bool = True  #: False: positional encoding only (the paper's 8x256 network)
    frequencies: int = 6  #: positional-encoding frequencies when use_grid is False
    hidden: int = 64  #: SDF MLP width
    layers: int = 2  #: SDF MLP hidden layers
    feature_dim: int = 15  #: geometry features passed to the colour network
    colour_hidden: int = 64  #: colour MLP width
    colour_layers: int = 2  #: colour MLP hidden layers
    appearance_dim: int = 8  #: per-image appearance embedding (0: none)
    init_radius: float = 0.9  #: radius of the inside-out initial sphere (normalised units)
    softplus_beta: float = 100.0  #: activation sharpness


def positional_encoding(x: torch.Tensor, frequencies: int) -> torch.Tensor:
    """``(N, 3)`` -> ``(N, 3 + 6 * frequencies)``: x, then sin/cos of ``2^k pi x``."""
    out = [x]
    for k in range(frequencies):
        out += [torch.sin(2**k * math.pi * x), torch.cos(2**k * math.pi * x)]
    return torch.cat(out, -1)


class SDFField(nn.Module):
    """``(N, 3)`` normalised points -> ``sdf (N,)`` and ``features (N, feature_dim)``."""

    def __init__(self, config: FieldConfig, bound: float):
        super().__init__()
        self.config = config
        self.grid = HashGrid(config.grid, bound) if config.use_grid else None
        enc_dim = self.grid.out_dim if self.grid is not None else 6 * config.frequencies
        dims = [3 + enc_dim] + [config.hidden] * config.layers + [1 + config.feature_dim]
        self.linears = nn.ModuleList(nn.Linear(a, b) for a, b in itertools.pairwise(dims))
        self.act = nn.Softplus(beta=config.softplus_beta)
        self._geometric_init(enc_dim)

    def _layers(self) -> list[nn.Linear]:
        return [m for m in self.linears if isinstance(m, nn.Linear)]

    def _geometric_init(self, enc_dim: int) -> None:
        layers = self._layers()
        for lin in layers[:-1]:
            out_dim = lin.weight.shape[0]
            nn.init.normal_(lin.weight, 0.0, math.sqrt(2) / math.sqrt(out_dim))
            nn.init.constant_(lin.bias, 0.0)
        last = layers[-1]
        nn.init.normal_(last.weight, 0.0, 1e-4)  # the SDF row and the features start near zero
        nn.init.constant_(last.bias, 0.0)
        nn.init.normal_(last.weight[1:], 0.0, math.sqrt(2) / math.sqrt(last.weight.shape[1]))

    def forward(self, x: torch.Tensor) -> tuple[torch.Tensor, torch.Tensor]:
        enc = (
            self.grid(x) if self.grid is not None else positional_encoding(x, self.config.frequencies)[:, 3:]
        )
        return self._head(x, enc)[:2]

    def _head(self, x: torch.Tensor, enc: torch.Tensor):
        """The MLP on ``[x, enc]``: sdf ``(N,)``, features and each hidden layer's pre-activation."""
        h = torch.cat([x, enc], -1)
        layers = self._layers()
        pre = []
        for lin in layers[:-1]:
            pre.append(lin(h))
            h = self.act(pre[-1])
        out = layers[-1](h)
        sphere = self.config.init_radius - x.norm(dim=-1)
        return sphere + out[:, 0], out[:, 1:], pre

    def sdf(self, x: torch.Tensor) -> torch.Tensor:
        return self.forward(x)[0]

    def with_gradient(self, x: torch.Tensor, create_graph: bool = True):
        """SDF, features and ``d sdf / d x`` ``(N, 3)`` (differentiable when ``create_graph``).

        On the hash grid the gradient is the chain rule written out as tensor ops (the MLP's backward
        by hand, the grid's trilinear partials from its lookup), so the eikonal and normal terms need
        one ordinary backward pass instead of a double backward: the same values as
        :meth:`with_gradient_autograd` (tested), in about two thirds of its time on CPU."""
        if self.grid is None:
            return self.with_gradient_autograd(x, create_graph)
        enc, lookup = self.grid.lookup(x)
        sdf, feats, pre = self._head(x, enc)
        layers = self._layers()
        g = layers[-1].weight[0].expand(len(x), -1)  # d sdf / d (last hidden activation)
        for lin, z in zip(reversed(layers[:-1]), reversed(pre), strict=True):
            g = (g * torch.sigmoid(self.act.beta * z)) @ lin.weight  # softplus' = sigmoid(beta z)
        sphere = -x / x.norm(dim=-1, keepdim=True).clamp(min=1e-12)
        grad = g[:, :3] + lookup.input_vjp(g[:, 3:]) + sphere
        return sdf, feats, grad if create_graph else grad.detach()

    def with_gradient_autograd(self, x: torch.Tensor, create_graph: bool = True):
        """:meth:`with_gradient` by autograd (double backward for the eikonal term): the reference."""
        with torch.enable_grad():
            x = x.requires_grad_(True)
            sdf, feats = self.forward(x)
            (grad,) = torch.autograd.grad(sdf.sum(), x, create_graph=create_graph)
        return sdf, feats, grad


class ColourField(nn.Module):
    """Radiance from geometry features, view direction, normal and a per-image embedding."""

    def __init__(self, config: FieldConfig, num_images: int):
        super().__init__()
        self.embedding = nn.Embedding(num_images, config.appearance_dim) if config.appearance_dim else None
        in_dim = config.feature_dim + 6 + config.appearance_dim
        dims = [in_dim] + [config.colour_hidden] * config.colour_layers + [3]
        layers: list[nn.Module] = []
        for a, b in itertools.pairwise(dims[:-1]):
            layers += [nn.Linear(a, b), nn.ReLU()]
        layers.append(nn.Linear(dims[-2], dims[-1]))
        self.net = nn.Sequential(*layers)
        if self.embedding is not None:
            nn.init.zeros_(self.embedding.weight)

    def forward(self, feats, view_dirs, normals, image_ids):
        parts = [feats, view_dirs, normals]
        if self.embedding is not None:
            parts.append(self.embedding(image_ids))
        return torch.sigmoid(self.net(torch.cat(parts, -1)))
