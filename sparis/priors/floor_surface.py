"""The floor as a gently curved surface: a quadratic height field over the floor plane, fitted robustly
to the prior points near it, so the floor's plane priors follow what the images see where one plane
cannot (the TUM cabinet: the floor its stereo sees falls 5 cm under the plane fitted near the cabinet
at 3.5-4 m from the cameras, and those stereo points lie 98 % within 5 cm of the GT there).

The height of a world point ``X`` over the floor ``n . X = d`` (``n`` up) is ``n . X - d``; the surface
is ``height = f(a, b)``, ``a, b`` the point's coordinates along two axes in the plane, clamped to the
range its fit points span (the surface does not extrapolate a curve into floor no prior saw). World
frame, metres.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

#: the surface's array fields, as its JSON form lists them
_ARRAYS = ("n", "axes", "centre", "lo", "hi", "coeffs")


@dataclass(frozen=True)
class FloorSurface:
    """A height field over the floor plane ``n . X = d``: ``height = coeffs . [1, a, b, a^2, ab, b^2]``
    with ``(a, b)`` the point's plane coordinates, centred on ``centre`` and scaled by ``scale``,
    clamped to ``[lo, hi]`` (``(2,)`` each, in scaled units)."""

    n: np.ndarray  #: (3,) the floor's unit normal, up
    d: float
    axes: np.ndarray  #: (2, 3) orthonormal axes in the plane
    centre: np.ndarray  #: (2,)
    scale: float
    lo: np.ndarray  #: (2,)
    hi: np.ndarray  #: (2,)
    coeffs: np.ndarray  #: (6,)

    def to_json(self) -> dict:
        """The surface as plain lists (the priors summary records it)."""
        arrays = {k: getattr(self, k).tolist() for k in _ARRAYS}
        return {"d": self.d, "scale": self.scale, **arrays}

    @classmethod
    def from_json(cls, data: dict) -> FloorSurface:
        """The surface :meth:`to_json` wrote."""
        arrays = {k: np.asarray(data[k], float) for k in _ARRAYS}
        return cls(d=float(data["d"]), scale=float(data["scale"]), **arrays)

    def _design(self, points: np.ndarray) -> np.ndarray:
        ab = np.clip((points @ self.axes.T - self.centre) / self.scale, self.lo, self.hi)
        return _quadratic(ab)

    def height(self, points: np.ndarray) -> np.ndarray:
        """``(N,)`` the surface's height over the plane under each world point ``(N, 3)``."""
        return self._design(points) @ self.coeffs

    def residual(self, points: np.ndarray) -> np.ndarray:
        """``(N,)`` each world point's height over the surface (positive: above)."""
        return points @ self.n - self.d - self.height(points)

    def depth(self, origin: np.ndarray, dirs: np.ndarray, iters: int = 4) -> np.ndarray:
        """``(N,)`` where the rays ``origin + t dirs`` (``(3,)``, ``(N, 3)`` world) meet the surface, in
        units of ``dirs`` (nan where a ray runs parallel to the plane or meets it behind the origin).

        Fixed-point: meet the plane shifted by the surface's height at the last hit. The surface is
        nearly flat and the rays cross it steeply, so four rounds settle it to well under a mm."""
        dot = dirs @ self.n
        ok = np.abs(dot) > 1e-9
        safe = np.where(ok, dot, 1.0)
        t = (self.d - origin @ self.n) / safe
        for _ in range(iters):
            hit = origin + t[:, None] * dirs
            t = (self.d + self.height(hit) - origin @ self.n) / safe
        return np.where(ok & (t > 0), t, np.nan)


def _quadratic(ab: np.ndarray) -> np.ndarray:
    a, b = ab[:, 0], ab[:, 1]
    return np.stack([np.ones_like(a), a, b, a * a, a * b, b * b], 1)


def plane_axes(n: np.ndarray) -> np.ndarray:
    """``(2, 3)`` two orthonormal axes orthogonal to the unit ``n`` ``(3,)``."""
    helper = np.eye(3)[int(np.argmin(np.abs(n)))]
    a = np.cross(n, helper)
    a /= np.linalg.norm(a)
    return np.stack([a, np.cross(n, a)])


def fit_floor_surface(
    points: np.ndarray,
    floor: np.ndarray,
    band_m: float,
    scale_m: float,
    above_m: float,
    min_points: int = 200,
    rounds: int = 8,
    curvature_cell_m: float | None = None,
    folds: int = 5,
) -> FloorSurface | None:
    """The floor's height field from the world prior points ``(N, 3)`` within ``band_m`` of the plane
    ``floor`` ``(4,)`` ``(n, d)`` (``n`` up): least squares reweighted by Cauchy's weight at ``scale_m``
    under the surface and at ``above_m`` over it, starting from the plane. The floor lies beneath
    everything and what stands on it has its feet in the band, so points over the surface fade sooner
    (the TUM cabinet's windows: the GT floor within 5 cm of the surface 75 / 71 % symmetric at 2 cm,
    77 / 79 % with 1 cm above). None when under ``min_points`` lie in the band.

    With ``curvature_cell_m`` the quadratic terms are kept only where the points support them
    (:func:`needs_curvature`); else the surface is a tilted plane (its curvature coefficients 0).
    """
    n, d = floor[:3] / np.linalg.norm(floor[:3]), float(floor[3])
    height = points @ n - d
    near = points[np.abs(height) < band_m]
    if len(near) < min_points:
        return None
    axes = plane_axes(n)
    ab = near @ axes.T
    centre = np.median(ab, 0)
    scale = float(max(np.percentile(np.abs(ab - centre), 95), 1e-3))
    ab = (ab - centre) / scale
    lo, hi = np.percentile(ab, 2, axis=0), np.percentile(ab, 98, axis=0)
    # the model is the clamped quadratic the surface evaluates, tails included: fitting the unclamped
    # one and clamping it afterwards moved the cabinet's far floor 2-7 cm (a throw-away comparison)
    A = _quadratic(np.clip(ab, lo, hi))
    y = near @ n - d
    terms = 6
    if curvature_cell_m is not None:
        cells = np.floor(near @ axes.T / curvature_cell_m).astype(np.int64)
        terms = 6 if needs_curvature(ab, y, cells, scale_m, above_m, rounds, folds) else 3
    coeffs = _robust_fit(A, y, np.ones(len(y), bool), terms, scale_m, above_m, rounds)
    return FloorSurface(n, d, axes, centre, scale, lo, hi, coeffs)


def _robust_fit(
    A: np.ndarray, y: np.ndarray, use: np.ndarray, terms: int, scale_m: float, above_m: float, rounds: int
) -> np.ndarray:
    """``(6,)`` the coefficients of the first ``terms`` columns of ``A`` ``(N, 6)`` (the rest 0), fitted
    to ``y`` ``(N,)`` at rows ``use`` by least squares reweighted with the asymmetric Cauchy weight."""
    A, y = A[use], y[use]
    coeffs = np.zeros(6)
    for _ in range(rounds):
        r = y - A @ coeffs
        w = 1.0 / (1.0 + (r / np.where(r > 0, above_m, scale_m)) ** 2)
        sw = np.sqrt(w)
        coeffs[:terms] = np.linalg.lstsq(A[:, :terms] * sw[:, None], y * sw, rcond=None)[0]
    return coeffs


def _cauchy_loss(r: np.ndarray, scale_m: float, above_m: float) -> float:
    return float(np.log1p((r / np.where(r > 0, above_m, scale_m)) ** 2).sum())


def needs_curvature(
    ab: np.ndarray,
    y: np.ndarray,
    cells: np.ndarray,
    scale_m: float,
    above_m: float,
    rounds: int = 8,
    folds: int = 5,
) -> bool:
    """Whether the quadratic height field predicts floor it was not fitted to better than the tilted
    plane does: ``folds``-fold cross-validation over blocks of the floor (``cells`` ``(N, 2)``, each
    point's integer cell in the plane), by the Cauchy loss the fit minimises. ``ab`` ``(N, 2)`` the
    points' scaled plane coordinates, ``y`` ``(N,)`` their heights over the plane. Each fold's surface
    is clamped to its own points' 2-98 % range, as the surface is to all of them: beyond its points it
    is flat, and so it predicts a held-out block.

    Blocks, not points: the points crowd round what the cameras look at, and a curve fitted to one
    crowd bends away where there is none (the TUM cabinet's frames 29-57 at 540 pixels across: 11 cm
    down 1.5 m from the cabinet, the GT floor within 5 cm of the surface 62 %, of the tilted plane
    90 %); a held-out block tells whether the curve carries across the floor. Fold of a block: seeded
    (0), so the same points choose the same."""
    _, block = np.unique(cells, axis=0, return_inverse=True)
    block = block.ravel()
    fold = np.random.default_rng(0).integers(0, folds, block.max() + 1)[block]
    loss = {3: 0.0, 6: 0.0}
    for f in range(folds):
        held = fold == f
        if not held.any() or held.all():
            continue
        lo, hi = np.percentile(ab[~held], 2, axis=0), np.percentile(ab[~held], 98, axis=0)
        A = _quadratic(np.clip(ab, lo, hi))
        for terms in loss:
            coeffs = _robust_fit(A, y, ~held, terms, scale_m, above_m, rounds)
            loss[terms] += _cauchy_loss(y[held] - A[held] @ coeffs, scale_m, above_m)
    return loss[6] < loss[3]
