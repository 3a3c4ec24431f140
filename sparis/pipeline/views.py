"""Stage ``sampling``: choose the views a job uses and fix the scene normalisation from them."""

from __future__ import annotations

from dataclasses import asdict

import numpy as np

from sparis.data.bundle import Bundle, Sampling
from sparis.data.sampling import SamplingConfig, sample_views
from sparis.errors import SparisError
from sparis.geometry.conventions import normalisation_from_camera_centres


def run_sampling(bundle: Bundle, config: SamplingConfig) -> None:
    """Stage ``sampling``: choose views, store the choice and its scores, and fix the normalisation."""
    K, c2w = bundle.K, bundle.c2w
    w, h = bundle.image_size
    depth = bundle.extra("depth")
    selected, scores, partner, overlap = sample_views(K, c2w, w, h, config, depth_maps=depth)
    check_overlap(overlap, selected)
    world_from_normalised = normalisation_from_camera_centres(c2w[selected, :3, 3])
    bundle.write_sampling(
        Sampling(config.method, selected, scores, partner, overlap), asdict(config), world_from_normalised
    )


def check_overlap(overlap: np.ndarray, selected: np.ndarray) -> None:
    """Refuse views of which no two see a common part of the scene (``no_overlap``): the method needs
    matched pairs. ``overlap`` is the ``(V, V)`` estimate from the cameras alone (``sample_views``)."""
    sym = np.minimum(overlap, overlap.T)[np.ix_(selected, selected)]
    np.fill_diagonal(sym, 0.0)
    if len(selected) >= 2 and not (sym > 0).any():
        raise SparisError(
            "no_overlap",
            f"no two of the {len(selected)} views see a common part of the scene (estimated from the "
            "poses and intrinsics): reconstruction needs overlapping views; check the poses' convention",
            field="poses",
        )
