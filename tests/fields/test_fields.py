import torch

from sparis.fields.encoding import GridConfig, HashGrid
from sparis.fields.sdf import ColourField, FieldConfig, SDFField


def test_geometric_init_is_a_sphere_seen_from_inside():
    torch.manual_seed(0)
    field = SDFField(FieldConfig(grid=GridConfig(levels=4, log2_table=12, max_resolution=32)), bound=2.0)
    x = torch.nn.functional.normalize(torch.randn(200, 3), dim=-1)
    # r - |x|: positive inside the sphere (the free space around the cameras), negative beyond it.
    for r in (0.2, 0.9, 1.5):
        sdf = field.sdf(x * r)
        assert torch.allclose(sdf, torch.full_like(sdf, 0.9 - r), atol=1e-2)


def test_hash_grid_interpolates_and_differentiates_twice():
    torch.manual_seed(0)
    grid = HashGrid(
        GridConfig(levels=3, features=2, log2_table=10, base_resolution=4, max_resolution=32), 1.0
    )
    with torch.no_grad():
        grid.table.normal_()
    x = (torch.rand(20, 3, dtype=torch.float32) * 2 - 1) * 0.9
    # Continuity across a cell face: moving by a tiny step changes the encoding by a tiny amount.
    assert (grid(x) - grid(x + 1e-5)).abs().max() < 1e-2
    # Gradient w.r.t. x matches finite differences; and it is itself differentiable (eikonal).
    x.requires_grad_(True)
    y = grid(x)[:, 0].sum()
    (g,) = torch.autograd.grad(y, x, create_graph=True)
    h = 1e-3
    fd = (grid(x + torch.tensor([h, 0, 0]))[:, 0] - grid(x - torch.tensor([h, 0, 0]))[:, 0]) / (2 * h)
    assert torch.allclose(g[:, 0], fd, atol=5e-2)
    g.square().sum().backward()
    assert grid.table.grad is not None and grid.table.grad.abs().sum() > 0


def test_colour_field_outputs_colours():
    field = ColourField(FieldConfig(), num_images=3)
    rgb = field(torch.zeros(5, 15), torch.zeros(5, 3), torch.zeros(5, 3), torch.tensor([0, 1, 2, 0, 1]))
    assert rgb.shape == (5, 3) and ((rgb >= 0) & (rgb <= 1)).all()


def test_hash_grid_trilinear_weights_by_hand():
    # One dense level of 2 cells per side on [-1, 1]^3 (3^3 corners); table row = corner index.
    grid = HashGrid(GridConfig(levels=1, features=1, log2_table=10, base_resolution=2, max_resolution=2), 1.0)
    with torch.no_grad():
        grid.table.copy_(torch.arange(27, dtype=torch.float32)[:, None])
    # (0.25, -0.5, 0.5) -> grid units (1.25, 0.5, 1.5): cell (1, 0, 1), fractions (0.25, 0.5, 0.5).
    # Row = 9 i + 3 j + k is linear in the corner, so the interpolation is 9*1.25 + 3*0.5 + 1.5.
    assert torch.allclose(grid(torch.tensor([[0.25, -0.5, 0.5]])), torch.tensor([[14.25]]))


def test_hash_grid_hashed_rows_match_the_per_corner_formula():
    grid = HashGrid(GridConfig(levels=2, log2_table=6, base_resolution=4, max_resolution=8), 1.0)
    lo = torch.tensor([[0, 1, 2], [7, 3, 5]])
    rows = grid._index(lo, 1)  # 9^3 corners > 64 entries: hashed
    primes = (1, 2654435761, 805459861)
    for n in range(2):
        for i in range(8):
            c = [int(lo[n, a]) + (i >> (2 - a) & 1) for a in range(3)]
            want = ((c[0] * primes[0]) ^ (c[1] * primes[1]) ^ (c[2] * primes[2])) % 64 + grid.offsets[1]
            assert rows[n, i] == want
