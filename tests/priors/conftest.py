import pytest

from sparis.data.bundle import Bundle
from sparis.data.importers import load_dataset
from sparis.data.sampling import SamplingConfig
from sparis.data.toy.export import write_toy_dataset
from sparis.data.toy.scene import make_room
from sparis.pipeline.ingest import run_input
from sparis.pipeline.stages import NAMES
from sparis.pipeline.views import run_sampling


@pytest.fixture(scope="session")
def room_bundle(tmp_path_factory):
    """A toy room at 320 x 240 with 20 views, imported and sampled (all views)."""
    root = tmp_path_factory.mktemp("room")
    write_toy_dataset(make_room(seed=7, views=20, width=320, height=240), root / "data")
    bundle = Bundle.create(root / "scene.zarr", stages=NAMES)
    run_input(bundle, load_dataset(root / "data"))
    run_sampling(bundle, SamplingConfig())
    return bundle
