import numpy as np
import pytest
import torch

from sparis.data.bundle import Bundle
from sparis.data.importers import load_dataset
from sparis.data.sampling import SamplingConfig
from sparis.pipeline.ingest import run_input
from sparis.pipeline.priors import run_matches, run_priors
from sparis.pipeline.stages import NAMES
from sparis.pipeline.views import run_sampling
from sparis.priors.build import PriorConfig
from sparis.priors.codec import read_priors
from sparis.priors.matching import MatcherConfig, MatcherUnavailable
from sparis.priors.normals import OnnxNormalEstimator


class FacingCamera(torch.nn.Module):
    """Every pixel's normal is (0, 0, -1) in OpenCV axes, unnormalised to exercise the renormalisation."""

    def forward(self, image):
        h, w = image.shape[-2:]
        n = torch.zeros(1, 3, h, w) + 1e-6 * image.mean()
        n[:, 2] = -2.0
        return n


@pytest.fixture(scope="module")
def normal_model(tmp_path_factory):
    path = tmp_path_factory.mktemp("onnx") / "normals.onnx"
    torch.onnx.export(
        FacingCamera(),
        (torch.zeros(1, 3, 16, 16),),
        str(path),
        input_names=["image"],
        output_names=["normal"],
        dynamo=False,
    )
    return path


def test_estimator_resizes_and_normalises(normal_model):
    n = OnnxNormalEstimator(normal_model).estimate(np.zeros((30, 40, 3), np.uint8))
    assert n.shape == (30, 40, 3)
    assert np.allclose(n, [0.0, 0.0, -1.0], atol=1e-5)
    flipped = OnnxNormalEstimator(normal_model, axes_flip=(1.0, -1.0, -1.0)).estimate(
        np.zeros((8, 8, 3), np.uint8)
    )
    assert np.allclose(flipped, [0.0, 0.0, 1.0], atol=1e-5)


def test_priors_stage_stores_estimated_normals(tiny_dataset, tmp_path, normal_model):
    bundle = Bundle.create(tmp_path / "b.zarr", stages=NAMES)
    run_input(bundle, load_dataset(tiny_dataset.root))
    run_sampling(bundle, SamplingConfig())
    config = PriorConfig(matcher=MatcherConfig(backend="sift"))
    run_matches(bundle, config)
    summary = run_priors(bundle, config, normal_model=normal_model)
    assert summary["normal_source"] == "onnx"
    normals = read_priors(bundle).normals
    assert sorted(normals) == [0, 1, 2, 3]
    assert normals[0].shape == (32, 32, 3) and np.allclose(normals[0][..., 2], -1.0, atol=1e-3)
    assert run_priors(bundle, config)["normal_source"] == "input"  # the toy input carries normal maps


def test_bad_normal_models_are_refused(tmp_path):
    with pytest.raises(MatcherUnavailable, match="not found"):
        OnnxNormalEstimator(tmp_path / "missing.onnx")
