"""``make demo``: the best end-to-end path the project has so far.

Today that is the data layer and the priors: it generates the default toy room (20 views at 624 x 468,
seed 7) with its ground truth, imports it into a scene bundle, matches the views and builds the
triangulated depth priors, and prints their accuracy against the GT depth. Training, meshing, metrics
and the job service land with their issues; this module then becomes toy scene -> ``sparis serve`` ->
client -> mesh and metrics.
"""

from __future__ import annotations

import json
import sys
import time
from pathlib import Path

from sparis.data.bundle import Bundle
from sparis.data.importers import load_dataset
from sparis.data.sampling import SamplingConfig
from sparis.data.toy.export import write_toy_dataset
from sparis.data.toy.scene import make_room
from sparis.pipeline.ingest import run_input
from sparis.pipeline.priors import run_matches, run_priors
from sparis.pipeline.views import run_sampling
from sparis.priors.build import PriorConfig


def main(out: Path = Path("out/demo")) -> int:
    print(
        "sparis demo: toy room -> bundle -> priors (training and meshing are not built yet)", file=sys.stderr
    )
    start = time.perf_counter()
    write_toy_dataset(make_room(seed=7, views=20), out / "room")
    dataset = load_dataset(out / "room")
    bundle = Bundle.create(out / "scene.zarr", overwrite=True)
    run_input(bundle, dataset)
    run_sampling(bundle, SamplingConfig())
    run_matches(bundle, PriorConfig())
    priors = run_priors(bundle, PriorConfig())
    seconds = time.perf_counter() - start
    depths = bundle.extra("depth")
    assert depths is not None
    print(
        json.dumps(
            {
                "dataset": str(out / "room"),
                "bundle": bundle.summary(),
                "priors": priors,
                "depth_range_m": [round(float(depths[depths > 0].min()), 3), round(float(depths.max()), 3)],
                "seconds": round(seconds, 2),
                "next": "the reconstruction pipeline (issues 4-7) will turn this into a mesh and metrics",
            },
            indent=1,
        )
    )
    return 0


if __name__ == "__main__":
    sys.exit(main())
