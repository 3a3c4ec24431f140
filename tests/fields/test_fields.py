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


def _eikonal_style_loss(sdf, feats, grad):
    return sdf.abs().mean() + feats.square().mean() + (grad.norm(dim=-1) - 1).square().mean()


def test_explicit_sdf_gradient_matches_autograd_in_value_and_parameter_gradient():
    # The fast path writes the chain rule out (MLP backward by hand, grid partials from the lookup);
    # the reference is autograd's double backward. Points beyond the box (|x| > bound) check the clamp.
    torch.manual_seed(0)
    field = SDFField(FieldConfig(grid=GridConfig(levels=5, log2_table=10, max_resolution=64)), bound=2.0)
    with torch.no_grad():
        field.grid.table.normal_(0.0, 0.1)
    x = (torch.rand(500, 3) * 2 - 1) * 2.3
    for levels in (0, 2, 5):
        field.grid.active_levels = levels
        fast, ref = field.with_gradient(x.clone()), field.with_gradient_autograd(x.clone())
        for a, b in zip(fast, ref, strict=True):
            assert torch.allclose(a, b, atol=1e-5)
        grads = []
        for fn in (field.with_gradient, field.with_gradient_autograd):
            field.zero_grad()
            _eikonal_style_loss(*fn(x.clone())).backward()
            grads.append([p.grad.clone() for p in field.parameters()])
        for a, b in zip(*grads, strict=True):
            assert torch.allclose(a, b, rtol=1e-4, atol=1e-7)
    assert not field.with_gradient(x, create_graph=False)[2].requires_grad


def test_grid_input_gradient_of_one_cell_by_hand():
    # One dense level, 1 cell on [-1, 1]^3 (corners 0/1 per axis), table row 4i + 2j + k holds i + 10 j
    # + 100 k + 1000 ijk: d enc / d frac = (1 + 1000 yz, 10 + 1000 xz, 100 + 1000 xy), and
    # d frac / d x = 1/2 (two units across one cell).
    grid = HashGrid(GridConfig(levels=1, features=1, log2_table=10, base_resolution=1, max_resolution=1), 1.0)
    with torch.no_grad():
        for i in range(2):
            for j in range(2):
                for k in range(2):
                    grid.table[4 * i + 2 * j + k] = i + 10 * j + 100 * k + 1000 * i * j * k
    p = torch.tensor([[0.0, 0.5, -0.5]])  # frac (0.5, 0.75, 0.25)
    enc, lookup = grid.lookup(p)
    assert torch.allclose(enc, torch.tensor([[0.5 + 7.5 + 25 + 1000 * 0.5 * 0.75 * 0.25]]))
    g = lookup.input_vjp(torch.ones(1, 1))
    want = torch.tensor([[1 + 1000 * 0.75 * 0.25, 10 + 1000 * 0.5 * 0.25, 100 + 1000 * 0.5 * 0.75]]) / 2
    assert torch.allclose(g, want)
    assert torch.equal(grid.lookup(torch.tensor([[1.5, 0.0, 0.0]]))[1].scale, torch.tensor([[0.0, 0.5, 0.5]]))


def test_grid_table_gradient_sums_repeated_rows():
    # The lookup's backward sums by bincount: every use of a row adds its weight.
    grid = HashGrid(GridConfig(levels=1, features=2, log2_table=10, base_resolution=2, max_resolution=2), 1.0)
    x = torch.zeros(3, 3)  # three points on the same corner (1, 1, 1) of the 3^3 grid: weight 1 there
    grid(x).sum().backward()
    row = 9 + 3 + 1
    assert torch.allclose(grid.table.grad[row], torch.tensor([3.0, 3.0]))
    assert float(grid.table.grad.abs().sum()) == 6.0
