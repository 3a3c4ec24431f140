"""The ``sparis`` command line."""

from __future__ import annotations

import argparse
import json
import sys
import time
from collections.abc import Sequence
from pathlib import Path


class CliError(Exception):
    """A user error: printed as one line naming the file or option, exit status 2."""


def _positive(kind: str, minimum: int):
    def parse(text: str) -> int:
        try:
            value = int(text)
        except ValueError:
            raise argparse.ArgumentTypeError(f"{kind} must be an integer, got {text!r}") from None
        if value < minimum:
            raise argparse.ArgumentTypeError(f"{kind} must be >= {minimum}, got {value}")
        return value

    return parse


def _cmd_toy(args: argparse.Namespace) -> int:
    from sparis.data.toy.export import write_toy_dataset
    from sparis.data.toy.scene import make_room, make_tiny

    out = Path(args.out)
    if out.exists() and any(out.iterdir()) and not args.overwrite:
        raise CliError(f"{out}: folder exists and is not empty (pass --overwrite to write into it)")
    start = time.perf_counter()
    if args.tiny:
        scene = make_tiny(views=args.views or 4, size=args.width or 32)
    else:
        scene = make_room(
            seed=args.seed,
            views=args.views or 20,
            width=args.width or 624,
            height=args.height or 468,
            exposure_jitter=args.exposure_jitter,
        )
    dataset = write_toy_dataset(scene, out)
    summary = {
        "output": str(out),
        "views": len(dataset.frames),
        "width": scene.width,
        "height": scene.height,
        "room_size_m": [round(float(v), 3) for v in scene.room.size],
        "surfaces": len(scene.surfaces),
        "seconds": round(time.perf_counter() - start, 2),
    }
    print(json.dumps(summary))
    return 0


def build_parser() -> argparse.ArgumentParser:
    parser = argparse.ArgumentParser(prog="sparis", description=__doc__)
    sub = parser.add_subparsers(dest="command", required=True)
    toy = sub.add_parser(
        "toy", help="write a procedural toy room with exact ground truth as a dataset folder"
    )
    toy.add_argument("out", help="output dataset folder")
    toy.add_argument(
        "--views", type=_positive("--views", 1), default=None, help="number of views (20; tiny: 4)"
    )
    toy.add_argument("--seed", type=int, default=0, help="seed of the room layout, textures and cameras")
    toy.add_argument(
        "--width", type=_positive("--width", 8), default=None, help="image width (624; tiny: 32)"
    )
    toy.add_argument("--height", type=_positive("--height", 8), default=None, help="image height (468)")
    toy.add_argument("--exposure-jitter", type=float, default=0.0, help="std-dev of a per-view exposure gain")
    toy.add_argument(
        "--tiny", action="store_true", help="the tiny test scene (a cube room, a ball and a box)"
    )
    toy.add_argument("--overwrite", action="store_true", help="write into a non-empty folder")
    toy.set_defaults(run=_cmd_toy)
    return parser


def main(argv: Sequence[str] | None = None) -> int:
    args = build_parser().parse_args(argv)
    try:
        return int(args.run(args))
    except CliError as err:
        print(f"sparis {args.command}: error: {err}", file=sys.stderr)
        return 2


if __name__ == "__main__":
    sys.exit(main())
