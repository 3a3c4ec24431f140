import pytest
import torch

from sparis.fields.encoding import GridConfig
from sparis.fields.sdf import FieldConfig
from sparis.models.surface import RenderConfig, SurfaceModel, transmittance_cut


def test_transmittance_cut_hand_worked():
    t = torch.tensor([[0.0, 1, 2, 3, 4, 5]] * 3)
    weights = torch.tensor(
        [
            [0.0, 0.5, 0.4995, 0.0005, 0, 0],  # T after each: 1, .5, .0005, 0, 0, 0: below 1e-3 at 2
            [0.1, 0.1, 0.1, 0.1, 0.1, 0.1],  # never below: the far end
            [0.0, 0.0, 0.0, 0.0, 0.9995, 0.0005],  # below at 4: the margin runs past the last sample
        ]
    )
    far = torch.tensor([9.0, 8.0, 7.0])
    assert transmittance_cut(t, weights, far, 1e-3).tolist() == [4.0, 8.0, 7.0]


def _model(cull: float, free_betas: float) -> SurfaceModel:
    torch.manual_seed(0)
    grid = GridConfig(levels=4, log2_table=12, max_resolution=32)
    field = FieldConfig(grid=grid, hidden=16, colour_hidden=16)
    render = RenderConfig(32, 16, cull_transmittance=cull, cull_free_betas=free_betas)
    model = SurfaceModel(field, render, 2)
    model.set_beta(0.01)  # the initial sphere (r = 0.9) as an opaque wall: nothing is seen behind it
    return model


@pytest.mark.parametrize(("cull", "free_betas", "kept"), [(1e-4, 0.0, 0.65), (1e-4, 10.0, 0.45)])
def test_culled_render_matches_the_full_render_and_its_gradients(cull, free_betas, kept):
    torch.manual_seed(1)
    dirs = torch.nn.functional.normalize(torch.randn(64, 3), dim=-1)
    origins = torch.randn(64, 3) * 0.2
    ids = torch.zeros(64, dtype=torch.long)
    outs, grads = [], []
    for model in (_model(0.0, 0.0), _model(cull, free_betas)):
        out = model.render(origins, dirs, ids, perturb=False)
        loss = out["rgb"].sum() + out["depth"].sum() + out["normal"].sum()
        loss.backward()
        outs.append(out)
        grads.append(torch.cat([p.grad.reshape(-1) for p in model.parameters() if p.grad is not None]))
    full, culled = outs
    # the samples behind the sphere (and those deep in the free space inside it) are skipped
    assert len(culled["grad"]) < kept * len(full["grad"])
    for key in ("rgb", "depth", "normal", "opacity"):
        torch.testing.assert_close(culled[key], full[key], atol=2e-4, rtol=1e-3)
    torch.testing.assert_close(grads[1], grads[0], atol=1e-3, rtol=1e-2)
