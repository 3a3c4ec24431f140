"""The poses stage with the photometric alignment on (``priors.photometric``), through the bundle, on the
small toy room: exact poses stay exact, and the stage records what the alignment did."""

import numpy as np

from sparis.data.bundle import Bundle
from sparis.data.importers import load_dataset
from sparis.data.sampling import SamplingConfig
from sparis.data.toy.export import write_toy_dataset
from sparis.data.toy.scene import make_room
from sparis.geometry.photo_align import PhotoAlignConfig
from sparis.pipeline.ingest import run_input
from sparis.pipeline.priors import run_matches, run_poses
from sparis.pipeline.stages import NAMES
from sparis.pipeline.views import run_sampling
from sparis.priors.build import PriorConfig


def test_photometric_alignment_keeps_exact_poses_and_reports(tmp_path):
    write_toy_dataset(make_room(seed=7, views=12, width=160, height=120), tmp_path / "data")
    bundle = Bundle.create(tmp_path / "scene.zarr", stages=NAMES)
    run_input(bundle, load_dataset(tmp_path / "data"))
    run_sampling(bundle, SamplingConfig())
    config = PriorConfig(photometric=PhotoAlignConfig(points=100))
    run_matches(bundle, config)
    info = run_poses(bundle, config)
    photo = info["photometric"]
    assert photo["points"] > 10 * 12 and photo["observations"] >= photo["points"]
    assert photo["median_ncc_after"] > 0.9
    views = bundle.sampling().selected.tolist()
    given, used = bundle.input_c2w[views], bundle.c2w[views]
    rel = np.einsum("vji,vjk->vik", given[:, :3, :3], used[:, :3, :3])
    angle = np.degrees(np.arccos(np.clip((np.trace(rel, axis1=1, axis2=2) - 1) / 2, -1, 1)))
    assert np.median(angle) < 0.1 and angle.max() < 0.3
    assert np.median(np.linalg.norm(given[:, :3, 3] - used[:, :3, 3], axis=1)) < 0.005
