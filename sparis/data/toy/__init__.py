"""Procedural toy rooms with exact ground truth: the data every test and benchmark starts from."""

from sparis.data.toy.render import ToyRender, render_view
from sparis.data.toy.scene import ToyScene, make_room, make_tiny

__all__ = ["ToyRender", "ToyScene", "make_room", "make_tiny", "render_view"]
