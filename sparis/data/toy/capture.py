"""What a real camera does to a toy room's exact render: the capture model of ``sparis toy --realistic``.

Real captures (phones, headsets, scanners) differ from the exact renders in ways that break what
matching and photometric losses assume. Each effect is a field that is 0 (off) or a strength, seeded
separately from the room so the same room can be captured several ways:

- ``exposure``: per-view gain ``exp(N(0, exposure))`` as auto-exposure does between shots;
- ``white_balance``: per-view, per-channel gain ``exp(N(0, white_balance))`` (auto white balance);
- ``vignetting``: radial fall-off ``1 - vignetting * r^2`` (``r`` = 1 at the image corner);
- ``blur_px``: linear motion blur along each camera's own image motion (towards the next view on the
  walk), its length drawn uniformly in ``[0.5, 1] * blur_px`` pixels at 624 px width;
- ``noise``: sensor noise, Gaussian with variance ``noise^2 * (0.2 + 0.8 * intensity)`` (read + shot);
- ``jpeg_quality``: the image is written as JPEG at this quality (0: lossless PNG);
- ``pose_translation_m``, ``pose_rotation_deg``: each input pose is perturbed by a random translation
  and rotation of about this size (RMS), as SLAM poses are. The true poses stay the evaluation's.

Order, as in a camera: blur (during exposure) -> vignetting -> exposure and white balance -> noise ->
8-bit quantisation -> JPEG.
"""

from __future__ import annotations

import dataclasses
import math
from dataclasses import dataclass

import cv2
import numpy as np
from scipy.spatial.transform import Rotation

#: Image width the blur length refers to (the toy rooms' default).
BLUR_REFERENCE_WIDTH = 624


@dataclass(frozen=True)
class CaptureEffects:
    """Strength of each capture effect (0 turns it off); ``seed`` draws every random part."""

    exposure: float = 0.0  #: std-dev of the per-view log gain (auto-exposure)
    white_balance: float = 0.0  #: std-dev of the per-view, per-channel log gain (auto white balance)
    vignetting: float = 0.0  #: relative brightness lost at the image corners
    blur_px: float = 0.0  #: longest motion-blur streak, pixels at 624 px width
    noise: float = 0.0  #: sensor noise std-dev at full intensity (images in [0, 1])
    jpeg_quality: int = 0  #: JPEG quality of the written images (0: PNG)
    pose_translation_m: float = 0.0  #: RMS translation error of the input poses, metres
    pose_rotation_deg: float = 0.0  #: RMS rotation error of the input poses, degrees
    seed: int = 0  #: seed of every random draw (independent of the room's seed)

    @classmethod
    def realistic(cls, seed: int = 0) -> CaptureEffects:
        """The defaults of ``--realistic``: a hand-held phone or headset capture with SLAM poses."""
        return cls(
            exposure=0.25,
            white_balance=0.05,
            vignetting=0.3,
            blur_px=5.0,
            noise=0.015,
            jpeg_quality=85,
            pose_translation_m=0.01,
            pose_rotation_deg=0.5,
            seed=seed,
        )

    def without(self, *names: str) -> CaptureEffects:
        """The same effects with ``names`` turned off."""
        unknown = set(names) - set(EFFECT_FIELDS)
        if unknown:
            raise ValueError(f"unknown capture effects {sorted(unknown)}; effects are {list(EFFECT_FIELDS)}")
        off = {f: 0 for n in names for f in EFFECT_FIELDS[n]}
        return dataclasses.replace(self, **off)

    @property
    def any(self) -> bool:
        return any(getattr(self, f.name) for f in dataclasses.fields(self) if f.name != "seed")


#: Switch name -> the fields it turns off (``--no-<name>`` on the CLI).
EFFECT_FIELDS: dict[str, tuple[str, ...]] = {
    "exposure": ("exposure",),
    "white-balance": ("white_balance",),
    "vignetting": ("vignetting",),
    "blur": ("blur_px",),
    "noise": ("noise",),
    "jpeg": ("jpeg_quality",),
    "pose-noise": ("pose_translation_m", "pose_rotation_deg"),
}


@dataclass(frozen=True)
class ViewCapture:
    """The random draws of one view: gain ``(3,)`` (exposure x white balance), blur kernel ``(k, k)``."""

    gain: np.ndarray
    blur: np.ndarray | None


def _stream(effects: CaptureEffects, what: int) -> np.random.Generator:
    # One generator per effect, so turning one effect off leaves the others' draws unchanged.
    return np.random.default_rng([effects.seed, what])


def motion_kernel(dx: float, dy: float) -> np.ndarray | None:
    """A normalised linear blur kernel for an image motion of ``(dx, dy)`` pixels (None below 1 px)."""
    length = math.hypot(dx, dy)
    if length < 1.0:
        return None
    size = math.ceil(length) | 1
    kernel = np.zeros((size, size), np.float32)
    c = size // 2
    steps = max(2, math.ceil(length * 2))
    for t in np.linspace(-0.5, 0.5, steps):
        x, y = c + t * dx, c + t * dy
        x0, y0 = math.floor(x), math.floor(y)
        fx, fy = x - x0, y - y0
        for xx, yy, w in ((x0, y0, (1 - fx) * (1 - fy)), (x0 + 1, y0, fx * (1 - fy))):
            if 0 <= xx < size and 0 <= yy < size:
                kernel[yy, xx] += w
        for xx, yy, w in ((x0, y0 + 1, (1 - fx) * fy), (x0 + 1, y0 + 1, fx * fy)):
            if 0 <= xx < size and 0 <= yy < size:
                kernel[yy, xx] += w
    return kernel / kernel.sum()


def image_motion(K: np.ndarray, c2w: np.ndarray, nxt: np.ndarray, depth: float) -> tuple[float, float]:
    """Pixels the image centre's scene point (at z ``depth``) moves from pose ``c2w`` to ``nxt``.

    Args:
        K: ``(3, 3)``; c2w, nxt: ``(4, 4)`` OpenCV axes, metres.
    """
    centre = np.array([K[0, 2], K[1, 2], 1.0])
    ray = np.linalg.inv(K) @ centre
    point = c2w[:3, :3] @ (ray * depth) + c2w[:3, 3]
    w2c = np.linalg.inv(nxt)
    cam = w2c[:3, :3] @ point + w2c[:3, 3]
    uv = (K @ (cam / max(cam[2], 1e-6)))[:2]
    return float(uv[0] - centre[0]), float(uv[1] - centre[1])


def draw_views(
    effects: CaptureEffects, K: np.ndarray, c2w: np.ndarray, width: int, depths: np.ndarray
) -> list[ViewCapture]:
    """Per-view draws: exposure x white-balance gain and a blur kernel along the walk's motion.

    Args:
        K: ``(3, 3)``; c2w: ``(V, 4, 4)`` true poses; depths: ``(V,)`` a typical scene z-depth per view.
    """
    V = len(c2w)
    gain = np.ones((V, 3))
    if effects.exposure:
        gain *= np.exp(_stream(effects, 1).normal(0, effects.exposure, (V, 1)))
    if effects.white_balance:
        gain *= np.exp(_stream(effects, 2).normal(0, effects.white_balance, (V, 3)))
    kernels: list[np.ndarray | None] = [None] * V
    if effects.blur_px and V > 1:
        rng = _stream(effects, 3)
        scale = width / BLUR_REFERENCE_WIDTH
        for v in range(V):
            dx, dy = image_motion(K, c2w[v], c2w[(v + 1) % V], float(depths[v]))
            norm = math.hypot(dx, dy)
            length = rng.uniform(0.5, 1.0) * effects.blur_px * scale
            if norm > 1e-9:
                kernels[v] = motion_kernel(dx / norm * length, dy / norm * length)
    return [ViewCapture(gain[v], kernels[v]) for v in range(V)]


def vignette(width: int, height: int, strength: float) -> np.ndarray:
    """``(H, W)`` brightness factor ``1 - strength * r^2``, ``r`` = 1 at the corners."""
    y, x = np.mgrid[0:height, 0:width].astype(np.float64)
    r2 = ((x - (width - 1) / 2) ** 2 + (y - (height - 1) / 2) ** 2) / (
        ((width - 1) / 2) ** 2 + ((height - 1) / 2) ** 2
    )
    return 1.0 - strength * r2


def apply_capture(
    rgb: np.ndarray, view: ViewCapture, effects: CaptureEffects, rng: np.random.Generator
) -> np.ndarray:
    """An exact ``(H, W, 3)`` uint8 render as the camera records it, before JPEG: ``(H, W, 3)`` uint8."""
    img: np.ndarray = rgb.astype(np.float32) / 255.0
    if view.blur is not None:
        img = np.asarray(cv2.filter2D(img, -1, view.blur, borderType=cv2.BORDER_REFLECT))
    if effects.vignetting:
        img *= vignette(img.shape[1], img.shape[0], effects.vignetting)[..., None].astype(np.float32)
    img *= view.gain[None, None, :].astype(np.float32)
    if effects.noise:
        sigma = effects.noise * np.sqrt(0.2 + 0.8 * np.clip(img, 0.0, 1.0))
        img += (rng.standard_normal(img.shape) * sigma).astype(np.float32)
    return (np.clip(img, 0.0, 1.0) * 255.0 + 0.5).astype(np.uint8)


def perturb_poses(effects: CaptureEffects, c2w: np.ndarray) -> np.ndarray:
    """``(V, 4, 4)`` poses as a SLAM system reports them: each true pose moved by a random translation
    (RMS ``pose_translation_m``) and rotated about a random axis (RMS ``pose_rotation_deg``)."""
    out = np.array(c2w, dtype=np.float64, copy=True)
    V = len(out)
    rng = _stream(effects, 4)
    if effects.pose_translation_m:
        out[:, :3, 3] += rng.normal(0, effects.pose_translation_m / math.sqrt(3), (V, 3))
    if effects.pose_rotation_deg:
        rotvec = rng.normal(0, math.radians(effects.pose_rotation_deg) / math.sqrt(3), (V, 3))
        out[:, :3, :3] = Rotation.from_rotvec(rotvec).as_matrix() @ out[:, :3, :3]
    return out
