"""Surface materials of the toy rooms: photographs bundled with scikit-image, procedural noise and
near-textureless paint, tiled over a surface by its metric ``uv`` coordinates."""

from __future__ import annotations

from dataclasses import dataclass
from functools import lru_cache

import numpy as np
from scipy.ndimage import gaussian_filter

#: Images shipped inside scikit-image (no download). Grey ones are tinted by the material.
PHOTOS = (
    "astronaut",
    "brick",
    "camera",
    "chelsea",
    "coffee",
    "coins",
    "grass",
    "gravel",
    "hubble_deep_field",
    "immunohistochemistry",
    "moon",
    "rocket",
    "retina",
    "page",
    "text",
)
#: Size of procedural textures, texels per side (they tile seamlessly).
NOISE_SIZE = 512
#: Blur applied to every texture, texels: a cheap prefilter against aliasing at toy resolutions.
PREFILTER_SIGMA = 0.7


@dataclass(frozen=True)
class Material:
    """How a surface looks: a texture name, its tile size in metres, a tint and a contrast.

    ``texture`` is a name from :data:`PHOTOS`, ``"noise:<seed>"`` (multi-octave noise) or ``"paint:<seed>"``
    (nearly textureless: a flat colour with faint low-frequency variation, as painted walls have).
    """

    texture: str
    tile_m: float = 1.0
    tint: tuple[float, float, float] = (1.0, 1.0, 1.0)
    contrast: float = 1.0


def _noise(seed: int, octaves: int, falloff: float) -> np.ndarray:
    """Tileable band-limited noise in [0, 1], ``(NOISE_SIZE, NOISE_SIZE)``: filtered white noise via FFT."""
    rng = np.random.default_rng(seed)
    out = np.zeros((NOISE_SIZE, NOISE_SIZE))
    f = np.fft.fftfreq(NOISE_SIZE)
    radius = np.sqrt(f[:, None] ** 2 + f[None, :] ** 2)
    for k in range(octaves):
        centre = 2.0 ** (k + 1) / NOISE_SIZE
        band = np.exp(-(((radius - centre) / (0.6 * centre)) ** 2))
        layer = np.real(np.fft.ifft2(np.fft.fft2(rng.standard_normal(out.shape)) * band))
        out += layer / (layer.std() + 1e-12) * falloff**k
    out -= out.min()
    return out / out.max()


@lru_cache(maxsize=64)
def texture_image(name: str) -> np.ndarray:
    """The texture of a name as ``(H, W, 3)`` float32 in [0, 1] (cached; do not modify)."""
    kind, _, arg = name.partition(":")
    if kind == "noise":
        seed = int(arg or 0)
        rgb = np.stack([_noise(seed * 3 + c, octaves=8, falloff=1.0) for c in range(3)], axis=-1)
        grey = _noise(seed * 3 + 99, octaves=8, falloff=1.0)[..., None]
        img = 0.6 * grey + 0.4 * rgb
    elif kind == "paint":
        seed = int(arg or 0)
        img = np.repeat(0.8 + 0.05 * (_noise(seed, octaves=3, falloff=0.5)[..., None] - 0.5), 3, axis=-1)
    elif name in PHOTOS:
        import skimage.data

        raw = np.asarray(getattr(skimage.data, name)(), dtype=np.float64)
        if raw.ndim == 2:
            raw = np.repeat(raw[..., None], 3, axis=-1)
        img = raw[..., :3] / 255.0
    else:
        raise ValueError(f"unknown texture {name!r}: use one of {PHOTOS}, 'noise:<seed>' or 'paint:<seed>'")
    img = gaussian_filter(img, sigma=(PREFILTER_SIGMA, PREFILTER_SIGMA, 0), mode="wrap")
    out = np.ascontiguousarray(img, dtype=np.float32)
    out.setflags(write=False)
    return out


def sample(material: Material, uv: np.ndarray) -> np.ndarray:
    """Albedo of a material at surface coordinates.

    Args:
        material: the surface's material.
        uv: ``(N, 2)`` surface coordinates in metres.
    Returns:
        ``(N, 3)`` albedo in [0, 1]; the texture repeats every ``tile_m`` metres (bilinear, wrapping).
    """
    img = texture_image(material.texture)
    h, w = img.shape[:2]
    # Scale so a tile spans tile_m metres along its longer side, keeping the image's aspect.
    scale = max(h, w) / material.tile_m
    x = uv[:, 0] * scale
    y = -uv[:, 1] * scale  # image rows grow downwards, surface v grows upwards
    x0, y0 = np.floor(x), np.floor(y)
    fx, fy = (x - x0)[:, None], (y - y0)[:, None]
    x0i, y0i = x0.astype(np.int64) % w, y0.astype(np.int64) % h
    x1i, y1i = (x0i + 1) % w, (y0i + 1) % h
    top = img[y0i, x0i] * (1 - fx) + img[y0i, x1i] * fx
    bottom = img[y1i, x0i] * (1 - fx) + img[y1i, x1i] * fx
    albedo = top * (1 - fy) + bottom * fy
    albedo = 0.5 + material.contrast * (albedo - 0.5)
    return np.clip(albedo * np.asarray(material.tint), 0.0, 1.0)
