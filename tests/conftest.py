"""Shared fixtures: the one tiny synthetic scene every test layer uses, and a small toy room."""

from __future__ import annotations

import logging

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


@pytest.fixture(scope="session")
def s3_server():
    """An S3-compatible server in this process (moto): its endpoint, for every test that needs one."""
    pytest.importorskip("s3fs", reason="pip install '.[s3]'")
    server_mod = pytest.importorskip("moto.server", reason="pip install 'moto[server]' (dev extra)")
    logging.getLogger("werkzeug").setLevel(logging.WARNING)  # one line per request otherwise
    server = server_mod.ThreadedMotoServer(ip_address="127.0.0.1", port=0, verbose=False)
    server.start()
    host, port = server.get_host_and_port()
    yield f"http://{host}:{port}"
    server.stop()


@pytest.fixture
def s3_bucket(s3_server):
    """A fresh bucket: ``(storage_url, storage_options)`` as the settings take them."""
    import uuid

    import fsspec

    options = {"endpoint_url": s3_server, "key": "testing", "secret": "testing"}
    bucket = f"sparis-{uuid.uuid4().hex[:12]}"
    fsspec.filesystem("s3", **options).mkdir(bucket)
    return f"s3://{bucket}/deploy", options
