"""Shared fixtures: the one tiny synthetic scene every test layer uses, and a small toy room."""

from __future__ import annotations

import pytest

from sparis.data.toy.export import write_toy_dataset
from sparis.data.toy.scene import make_room, make_tiny


@pytest.fixture(scope="session")
def tiny_scene():
    return make_tiny()


@pytest.fixture(scope="session")
def tiny_dataset(tiny_scene, tmp_path_factory):
    return write_toy_dataset(tiny_scene, tmp_path_factory.mktemp("tiny"))


@pytest.fixture(scope="session")
def small_room():
    """A full procedural room at a low resolution, so geometry tests stay fast."""
    return make_room(seed=7, views=20, width=160, height=120)
