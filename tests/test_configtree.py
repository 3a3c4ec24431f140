"""One config tree (issue 20): every field by its dotted name, the same from the CLI, a file, the
service's options and Python; checked against the generated table, never silently ignored."""

from __future__ import annotations

import json
import subprocess
import sys

import pytest

from sparis.cli import main
from sparis.geometry.photo_align import PhotoAlignConfig
from sparis.pipeline.configtree import (
    TABLE,
    ConfigError,
    JobConfig,
    apply,
    check_overrides,
    read_file,
    table,
)
from sparis.pipeline.options import JobOptions, OptionError, parse_options
from sparis.pipeline.priors import run_poses
from sparis.pipeline.run import configs
from sparis.priors.build import PriorConfig


def test_the_committed_table_is_the_dataclasses():
    assert json.loads(TABLE.read_text()) == table(), "run python -m sparis.pipeline.configtree"
    names = {row["name"] for row in table()}
    assert {"loss.depth", "train.iterations", "priors.matcher.max_keypoints", "sampling.depths"} <= names
    assert {"priors.poses", "priors.geometry_normals.max_planes", "mesh.resolution"} <= names
    assert all(row["help"] for row in table())  # every field says what it is
    from sparis.data.sampling import METHODS

    by_name = {row["name"]: row for row in table()}
    assert by_name["sampling.method"]["choices"] == list(METHODS)  # read from the comment, as the code has
    assert by_name["priors.matcher.xfeat_matcher"]["choices"] == ["guided", "lighterglue", "star"]


def test_field_help_is_its_doc_comment_not_a_plain_comment():
    from dataclasses import dataclass

    from sparis.pipeline.configtree import _comments

    @dataclass
    class Example:
        # why the default is what it is (for the code's readers)
        #: the help
        a: float = 0.2
        b: int = 1  #: inline help
        # a plain comment alone
        c: int = 2

    assert _comments(Example) == {"a": "the help", "b": "inline help", "c": ""}


def test_overrides_reach_every_part_of_the_config():
    base = JobConfig(*configs(parse_options({"profile": "fast"})))
    done = apply(
        base,
        {
            "loss.depth": 0.02,
            "train.rays": 128,
            "priors.matcher.max_keypoints": 1024,
            "priors.geometry_normals.max_planes": 5,
            "sampling.depths": [1, 3],
            "mesh.resolution": 128,
        },
    )
    assert done.recon.loss.depth == 0.02 and done.recon.train.rays == 128
    assert done.priors.matcher.max_keypoints == 1024 and done.priors.geometry_normals.max_planes == 5
    assert done.sampling.depths == (1.0, 3.0) and done.recon.mesh.resolution == 128
    assert done.recon.loss.normal == base.recon.loss.normal  # the rest untouched
    off = apply(base, {"priors.poses": None})
    assert off.priors.poses is None
    back = apply(off, {"priors.poses.iterations": 7})  # setting a field turns the part back on
    assert back.priors.poses is not None and back.priors.poses.iterations == 7
    # through the options, as the service and the CLI pass them
    options = parse_options({"profile": "smoke", "iterations": 30, "config": {"train.rays": 64}})
    assert configs(options)[2].train.iterations == 30 and configs(options)[2].train.rays == 64


@pytest.mark.parametrize(
    ("overrides", "field", "words"),
    [
        ({"loss.dept": 1}, "loss.dept", "no such config field"),
        ({"loss.depth": -0.1}, "loss.depth", ">= 0"),
        ({"loss.depth": float("inf")}, "loss.depth", "finite"),
        ({"loss.depth": "a lot"}, "loss.depth", "expected number"),
        ({"train.rays": 1.5}, "train.rays", "expected integer"),
        ({"train.rays": True}, "train.rays", "expected integer"),
        ({"priors.poses": {}}, "priors.poses", "only null"),
        ({"mesh.crop_to_views": None}, "mesh.crop_to_views", "may not be null"),
        ([], "config", "JSON object"),
        # what bounds a job's memory and time has a maximum; what an option checks is the option's
        ({"mesh.resolution": 100_000}, "mesh.resolution", "<= 2048"),
        ({"train.rays": 10**9}, "train.rays", "<= 65536"),
        ({"loss.plane": 1e9}, "loss.plane", "<= 1000000"),
        ({"priors.epipolar_variant": "sampson"}, "priors.epipolar_variant", "one of ['code', 'paper']"),
        ({"priors.matcher.onnx_model": "/etc/passwd"}, "priors.matcher.onnx_model", "option 'onnx_model'"),
        ({"train.iterations": 10**12}, "train.iterations", "option 'iterations'"),
        ({"train.device": "cuda:7"}, "train.device", "option 'device'"),
        ({"sampling.views": 100_000}, "sampling.views", "option 'views'"),
    ],
)
def test_bad_overrides_name_their_field(overrides, field, words):
    with pytest.raises(ConfigError) as err:
        check_overrides(overrides)
    assert err.value.field == field and words in err.value.message
    with pytest.raises(OptionError) as opt:
        parse_options({"config": overrides})
    assert opt.value.field == ("config" if field == "config" else f"config.{field}")


@pytest.mark.parametrize(
    "values",
    [
        {"config": {"priors.photometric.points": 400, "priors.stereo": None}},
        {"config": {"priors.photometric.points": 400, "priors.poses": None}},
        {"refine_poses": False, "config": {"priors.photometric.window": 5}},
    ],
)
def test_a_part_beside_what_it_needs_switched_off_is_refused_not_skipped(values):
    with pytest.raises(OptionError) as err:  # the API's early check (no dataclasses)
        parse_options(dict(values))
    assert err.value.code == "invalid_option" and err.value.field == "config.priors.photometric"
    assert "needs priors." in err.value.message and "switches off" in err.value.message
    with pytest.raises(OptionError) as resolved:  # the resolved config, for options built in Python
        configs(JobOptions(**values))
    assert resolved.value.field == "config.priors.photometric"
    with pytest.raises(ValueError, match=r"needs priors\.poses and priors\.stereo"):  # a hand-built config
        run_poses(None, PriorConfig(photometric=PhotoAlignConfig(), stereo=None))  # type: ignore[arg-type]


def test_a_part_with_what_it_needs_on_passes():
    options = parse_options({"config": {"priors.photometric.points": 300}})
    priors = configs(options)[1]
    assert priors.photometric is not None and priors.photometric.points == 300
    assert priors.poses is not None and priors.stereo is not None
    # the part switched off again by its own null needs nothing
    off = parse_options({"config": {"priors.photometric": None, "priors.stereo": None}})
    assert configs(off)[1].stereo is None


def test_config_files_yaml_nested_or_json_dotted(tmp_path):
    yaml_file = tmp_path / "run.yaml"
    yaml_file.write_text("loss:\n  depth: 0.03\ntrain:\n  rays: 200\n")
    assert read_file(yaml_file) == {"loss.depth": 0.03, "train.rays": 200}
    json_file = tmp_path / "run.json"
    json_file.write_text(json.dumps({"priors.gamma": 0.2, "mesh": {"resolution": 96}}))
    assert read_file(json_file) == {"priors.gamma": 0.2, "mesh.resolution": 96}
    bad = tmp_path / "bad.yaml"
    bad.write_text("loss: [unclosed\n")
    with pytest.raises(ConfigError, match="not YAML"):
        read_file(bad)


def test_config_show_prints_the_resolved_config(tmp_path, capsys):
    file = tmp_path / "run.yaml"
    file.write_text("loss:\n  depth: 0.03\n  normal: 0.5\n")
    args = ["config", "show", "--profile", "smoke", "--views", "3", "--config", str(file)]
    assert main([*args, "--loss.depth", "0.02", "--priors.poses", "null", "--json"]) == 0
    shown = json.loads(capsys.readouterr().out)
    assert shown["loss"]["depth"] == 0.02 and shown["loss"]["normal"] == 0.5  # the flag wins over the file
    assert shown["sampling"]["views"] == 3 and shown["sampling"]["method"] == "coverage"
    assert shown["train"]["iterations"] == 150 and shown["priors"]["poses"] is None  # smoke's
    assert main(["config", "show", "--loss.depth", "much"]) == 2
    err = capsys.readouterr().err
    assert "loss.depth" in err and "expected number" in err and "Traceback" not in err
    yaml_text = subprocess.run(
        [sys.executable, "-m", "sparis.cli", "config", "show", "--angular-filter", "false"],
        capture_output=True,
        text=True,
        check=True,
    ).stdout
    assert "use_angular_filter: false" in yaml_text and yaml_text.startswith("sampling:")
