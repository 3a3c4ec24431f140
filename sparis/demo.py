"""``make demo``: the main job end to end on the embedded default, without the service (which lands
with its issue): the default toy room (20 views at 624 x 468, seed 7) -> ``sparis reconstruct`` with the
``fast`` profile -> mesh and metrics against the room's exact ground truth.

Writes ``out/demo/room`` (the dataset) and ``out/demo/result`` (scene.zarr, mesh.ply, metrics.json);
about 15 minutes on 2 CPU cores. A second run resumes or reuses what the first finished.
"""

from __future__ import annotations

import json
import sys
from pathlib import Path

from sparis.data.toy.export import write_toy_dataset
from sparis.data.toy.scene import make_room
from sparis.pipeline.run import JobOptions, reconstruct


def main(out: Path = Path("out/demo")) -> int:
    print("sparis demo: toy room -> reconstruct (fast profile) -> mesh and metrics", file=sys.stderr)
    room = out / "room"
    if not (room / "sparis.json").exists():
        write_toy_dataset(make_room(seed=7, views=20), room)

    def report(stage: str, seconds: float, info: dict) -> None:
        print(f"  {stage:<9} {seconds:7.1f} s", file=sys.stderr, flush=True)

    def progress(p) -> None:
        if p.stage == "training" and p.iteration % 100 == 0:
            print(f"  training  {p.iteration}/{p.total}, eta {p.eta_s:.0f} s", file=sys.stderr, flush=True)

    metrics = reconstruct(room, out / "result", JobOptions(profile="fast"), report=report, progress=progress)
    keys = ("fscore", "precision", "recall", "accuracy", "completeness", "chamfer_l1", "seconds")
    print(
        json.dumps({"mesh": str(out / "result" / "mesh.ply"), **{k: metrics.get(k) for k in keys}}, indent=1)
    )
    return 0


if __name__ == "__main__":
    sys.exit(main())
