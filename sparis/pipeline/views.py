"""Stage ``sampling``: choose the views a job uses and fix the scene normalisation from them."""

from __future__ import annotations

from dataclasses import asdict

from sparis.data.bundle import Bundle, Sampling
from sparis.data.sampling import SamplingConfig, sample_views
from sparis.geometry.conventions import normalisation_from_camera_centres


def run_sampling(bundle: Bundle, config: SamplingConfig) -> None:
    """Stage ``sampling``: choose views, store the choice and its scores, and fix the normalisation."""
    K, c2w = bundle.K, bundle.c2w
    w, h = bundle.image_size
    depth = bundle.extra("depth")
    selected, scores, partner, overlap = sample_views(K, c2w, w, h, config, depth_maps=depth)
    world_from_normalised = normalisation_from_camera_centres(c2w[selected, :3, 3])
    bundle.write_sampling(
        Sampling(config.method, selected, scores, partner, overlap), asdict(config), world_from_normalised
    )
