"""``make demo``: the best end-to-end path the project has so far.

Today that is the data layer: it generates the default toy room (20 views at 624 x 468, seed 7) with its
ground truth and checks it. Matching, priors, training, meshing, metrics and the job service land with
their issues; this module then becomes toy scene -> ``sparis serve`` -> client -> mesh and metrics.
"""

from __future__ import annotations

import json
import sys
import time
from pathlib import Path

import numpy as np

from sparis.data.formats.native import read_native
from sparis.data.toy.export import write_toy_dataset
from sparis.data.toy.scene import make_room


def main(out: Path = Path("out/demo/room")) -> int:
    print("sparis demo: generating the toy room (reconstruction stages are not built yet)", file=sys.stderr)
    start = time.perf_counter()
    dataset = write_toy_dataset(make_room(seed=7, views=20), out)
    seconds = time.perf_counter() - start
    back = read_native(out)
    depths = np.stack([np.load(out / f.depth) for f in back.frames if f.depth])
    print(
        json.dumps(
            {
                "dataset": str(out),
                "views": len(back.frames),
                "resolution": [back.frames[0].width, back.frames[0].height],
                "gt_mesh": str(out / dataset.gt_mesh) if dataset.gt_mesh else None,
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
