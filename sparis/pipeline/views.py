"""Stage ``sampling``: choose the views a job uses and fix the scene normalisation from them."""

from __future__ import annotations

from dataclasses import asdict

from sparis.data.bundle import Bundle, write_array
from sparis.data.sampling import SamplingConfig, sample_views
from sparis.geometry.conventions import normalisation_from_camera_centres


def run_sampling(bundle: Bundle, config: SamplingConfig) -> None:
    """Stage ``sampling``: choose views, store the choice and its scores, and fix the normalisation."""
    K, c2w = bundle.K, bundle.c2w
    w, h = bundle.image_size
    depth = bundle.extra("depth")
    selected, scores, partner, overlap = sample_views(K, c2w, w, h, config, depth_maps=depth)
    with bundle.stage("sampling", method=config.method) as g:
        write_array(g, "selected", selected)
        write_array(g, "scores", scores)
        write_array(g, "partner", partner)
        write_array(g, "overlap", overlap)
        g.attrs.update({"method": config.method, "config": asdict(config)})
        world_from_normalised = normalisation_from_camera_centres(c2w[selected, :3, 3])
        bundle.group.attrs["normalisation"] = {
            "world_from_normalised": world_from_normalised.tolist(),
            "scale": float(1.0 / world_from_normalised[0, 0]),
            "from": "camera centres of the selected views (MonoSDF)",
        }
