"""Devices: the form is the options' business; whether this machine has the device is checked here."""

import pytest
import torch

from sparis.engine.trainer import DeviceUnavailable, resolve_device
from sparis.pipeline.options import JobOptions
from sparis.pipeline.run import reconstruct


def test_cpu_and_auto_resolve():
    assert resolve_device("cpu") == torch.device("cpu")
    assert resolve_device("auto").type == ("cuda" if torch.cuda.is_available() else "cpu")


@pytest.mark.parametrize("name", ["cuda:99", "banana"])
def test_a_device_this_machine_lacks_is_device_unavailable(name):
    with pytest.raises(DeviceUnavailable) as err:
        resolve_device(name)
    assert err.value.code == "device_unavailable" and err.value.field == "device"


def test_a_job_on_a_missing_device_fails_before_its_first_stage(tiny_dataset, tmp_path):
    with pytest.raises(DeviceUnavailable):
        reconstruct(tiny_dataset.root, tmp_path / "out", JobOptions(profile="smoke", device="cuda:99"))
    assert not (tmp_path / "out" / "scene.zarr").exists()
