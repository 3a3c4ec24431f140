"""The bad-input corpus (issue 19): one-shot submissions a hostile or careless client sends, each with
the status and code the server must answer. Data, run by ``test_hostile.py`` against the app; every
refused submission must leave no job and no file behind."""

from __future__ import annotations

import io
import json
import struct
import tarfile
import zipfile
from collections.abc import Callable
from typing import Any

import httpx

from tests.service.conftest import multipart

Files = list[tuple[str, bytes]]


def zip_of(files, prefix="room/", method=zipfile.ZIP_DEFLATED) -> bytes:
    buf = io.BytesIO()
    with zipfile.ZipFile(buf, "w", compression=method) as zf:
        for name, data in files:
            zf.writestr(prefix + name, data)
    return buf.getvalue()


def tgz_of(files, link: bool = False) -> bytes:
    """A .tar.gz of (name, bytes); ``link`` adds a symlink member pointing out of the dataset."""
    buf = io.BytesIO()
    with tarfile.open(fileobj=buf, mode="w:gz") as tf:
        for name, data in files:
            info = tarfile.TarInfo(name)
            info.size = len(data)
            tf.addfile(info, io.BytesIO(data))
        if link:
            info = tarfile.TarInfo("images/evil.png")
            info.type, info.linkname = tarfile.SYMTYPE, "/etc/passwd"
            tf.addfile(info)
    return buf.getvalue()


def _corrupt_member(files) -> bytes:
    """A zip whose last member's deflate stream is garbage (zlib error or bad CRC on read)."""
    data = bytearray(zip_of([*files, ("notes.txt", b"n" * 5000 + bytes(range(256)) * 40)]))
    start = data.rfind(b"PK\x03\x04")
    name_len, extra_len = struct.unpack("<HH", data[start + 26 : start + 30])
    body = start + 30 + name_len + extra_len
    data[body + 2 : body + 40] = b"\xff" * 38
    return bytes(data)


def _lying_sizes(files) -> bytes:
    """A zip whose member declares 1,000 bytes but holds 10 MB (sizes patched in both headers)."""
    data = bytearray(zip_of([*files, ("pad.bin", b"\0" * 10_000_000)]))
    local = data.rfind(b"PK\x03\x04")
    data[local + 22 : local + 26] = struct.pack("<I", 1000)
    central = data.rfind(b"PK\x01\x02")
    data[central + 24 : central + 28] = struct.pack("<I", 1000)
    return bytes(data)


def _archive(name, data):
    return {"files": [("archive", (name, data, "application/octet-stream"))]}


def _files(files):
    return {"files": multipart(files)}


def _opts(options: Any) -> Callable[[Files], dict]:
    return lambda tiny: {"files": multipart(tiny), "data": {"options": json.dumps(options)}}


def _doc(change: Callable[[dict], Any]) -> Callable[[Files], dict]:
    """The tiny dataset with its sparis.json changed by ``change(doc)``."""

    def build(tiny: Files) -> dict:
        doc = json.loads(dict(tiny)["sparis.json"])
        change(doc)
        text = json.dumps(doc).encode()
        return {"files": multipart([(n, text if n == "sparis.json" else b) for n, b in tiny])}

    return build


def _set(*path: Any, value: Any) -> Callable[[dict], None]:
    def change(doc: dict) -> None:
        for key in path[:-1]:
            doc = doc[key]
        doc[path[-1]] = value

    return change


def _drop(*path: Any) -> Callable[[dict], None]:
    def change(doc: dict) -> None:
        for key in path[:-1]:
            doc = doc[key]
        del doc[path[-1]]

    return change


def _replace(name: str, data: bytes) -> Callable[[Files], dict]:
    return lambda tiny: _files([(n, data if n == name else b) for n, b in tiny])


def _without(name: str) -> Callable[[Files], dict]:
    return lambda tiny: _files([(n, b) for n, b in tiny if n != name])


def _extra(*parts: tuple[str, bytes]) -> Callable[[Files], dict]:
    return lambda tiny: _files([*tiny, *parts])


def _raw(content: bytes, kind: str) -> Callable[[Files], dict]:
    return lambda tiny: {"content": content, "headers": {"content-type": kind}}


def _truncated(tiny: Files) -> dict:
    """The tiny scene as one multipart body that stops in its last file, as a dropped upload does."""
    request = httpx.Request("POST", "http://x/v1/jobs", files=multipart(tiny))
    body = request.read()
    cut = body.rfind(b"\r\n--") - 100  # inside the last part's data
    return {"content": body[:cut], "headers": {"content-type": request.headers["content-type"]}}


DEEP = "[" * 100_000 + "]" * 100_000
MULTIPART = "multipart/form-data; boundary=x"
#: one part with these Content-Disposition parameters (after "form-data")
MP = b"--x\r\nContent-Disposition: form-data; %s\r\n\r\nabc\r\n--x--\r\n"
POSE = ("frames", 0, "c2w")

#: (id, request builder (the tiny dataset's files -> TestClient.post keyword arguments), status, code)
CORPUS: list[tuple[str, Callable[[Files], dict], int, str]] = [
    # archives
    ("zip member corrupt", lambda t: _archive("room.zip", _corrupt_member(t)), 400, "invalid_archive"),
    ("zip sizes lie (CRC)", lambda t: _archive("room.zip", _lying_sizes(t)), 400, "invalid_archive"),
    ("tar.gz truncated", lambda t: _archive("room.tar.gz", tgz_of(t)[:-200]), 400, "invalid_archive"),
    (
        "tar.gz cut in half",
        lambda t: _archive("room.tgz", tgz_of(t)[: len(tgz_of(t)) // 2]),
        400,
        "invalid_archive",
    ),
    ("not an archive", lambda t: _archive("room.zip", b"PK but not really"), 400, "invalid_archive"),
    ("empty zip", lambda t: _archive("room.zip", zip_of([])), 400, "invalid_archive"),
    (
        "zip with ../",
        lambda t: _archive("r.zip", zip_of([*t, ("../../x.txt", b"x")], prefix="")),
        400,
        "invalid_path",
    ),
    (
        "zip with an absolute name",
        lambda t: _archive("r.zip", zip_of([*t, ("/etc/x", b"x")], prefix="")),
        400,
        "invalid_path",
    ),
    (
        "archive component too long",
        lambda t: _archive("r.zip", zip_of([*t, ("b" * 240, b"x")])),
        400,
        "invalid_path",
    ),
    (
        "file and folder (archive)",
        lambda t: _archive("r.zip", zip_of([*t, ("images", b"x")])),
        400,
        "path_conflict",
    ),
    (
        "zip bomb",
        lambda t: _archive("r.zip", zip_of([*t, ("pad.bin", b"\0" * 20_000_000)])),
        413,
        "archive_bomb",
    ),
    (
        "archive and files together",
        lambda t: {"files": [*multipart(t), ("archive", ("r.zip", zip_of(t), "x"))]},
        422,
        "invalid_part",
    ),
    # names of files parts
    ("component of 250 chars", _extra(("images/" + "a" * 250 + ".png", b"x")), 400, "invalid_path"),
    ("component of 200 x é", _extra(("images/" + "é" * 200, b"x")), 400, "invalid_path"),
    ("absolute file name", _extra(("/etc/passwd", b"x")), 400, "invalid_path"),
    ("file name with ..", _extra(("images/../../x.png", b"x")), 400, "invalid_path"),
    ("file name with a backslash", _extra(("images\\x.png", b"x")), 400, "invalid_path"),
    (  # raw: an HTTP client would escape the character
        "file name with a control character",
        _raw(MP % b'name="files"; filename="images/a\x01.png"', MULTIPART),
        400,
        "invalid_path",
    ),
    ("file name in .sparis", _extra((".sparis/state", b"x")), 400, "invalid_path"),
    ("file and folder (files)", _extra(("images", b"x")), 400, "path_conflict"),
    # the request itself
    (
        "deep JSON options",
        lambda t: {"files": multipart(t), "data": {"options": DEEP}},
        422,
        "invalid_options",
    ),
    ("deep JSON body", _raw(DEEP.encode(), "application/json"), 422, "invalid_request"),
    (
        "options not JSON",
        lambda t: {"files": multipart(t), "data": {"options": "{nope"}},
        422,
        "invalid_options",
    ),
    ("options a list", _opts([]), 422, "invalid_options"),
    (
        "unknown form part",
        lambda t: {"files": [*multipart(t), ("extra", ("x", b"x", "text/plain"))]},
        422,
        "unknown_part",
    ),
    ("text/plain body", _raw(b"hello", "text/plain"), 415, "unsupported_media_type"),
    ("JSON body not an object", _raw(b"[1, 2]", "application/json"), 422, "invalid_request"),
    (
        "JSON body with unknown keys",
        _raw(b'{"options": {}, "x": 1}', "application/json"),
        422,
        "invalid_request",
    ),
    ("multipart part without a name", _raw(MP % b"", MULTIPART), 400, "invalid_multipart"),
    ("multipart garbage", _raw(b"garbage without a boundary", MULTIPART), 400, "invalid_multipart"),
    ("multipart without a boundary", _raw(b"abc", "multipart/form-data"), 400, "invalid_multipart"),
    ("multipart cut short (no closing boundary)", _truncated, 400, "invalid_multipart"),
    (
        "gt_mesh of the wrong kind",
        lambda t: {"files": [*multipart(t), ("gt_mesh", ("gt.stl", b"solid", "x"))]},
        422,
        "invalid_gt_mesh",
    ),
    (
        "gt_mesh unreadable",
        lambda t: {"files": [*multipart(t), ("gt_mesh", ("gt.ply", b"ply\nbroken", "x"))]},
        422,
        "invalid_gt_mesh",
    ),
    # options
    ("unknown option", _opts({"profil": "smoke"}), 422, "unknown_option"),
    ("profile unknown", _opts({"profile": "turbo"}), 422, "invalid_option"),
    ("views a string", _opts({"views": "ten"}), 422, "invalid_option"),
    ("views a boolean", _opts({"views": True}), 422, "invalid_option"),
    ("views 1", _opts({"views": 1}), 422, "invalid_option"),
    ("views 100000", _opts({"views": 100_000}), 422, "invalid_option"),
    ("views beyond the dataset", _opts({"views": 50}), 422, "invalid_option"),
    ("iterations 1e12", _opts({"iterations": 10**12}), 422, "invalid_option"),
    ("iterations 0", _opts({"iterations": 0}), 422, "invalid_option"),
    ("device banana", _opts({"device": "banana"}), 422, "invalid_option"),
    ("config field unknown", _opts({"config": {"loss.dept": 0.1}}), 422, "invalid_option"),
    ("config value of the wrong type", _opts({"config": {"loss.depth": "much"}}), 422, "invalid_option"),
    ("config beyond its maximum", _opts({"config": {"mesh.resolution": 100_000}}), 422, "invalid_option"),
    (
        "config a server path",
        _opts({"config": {"priors.matcher.onnx_model": "/etc/passwd"}}),
        422,
        "invalid_option",
    ),
    ("config not an object", _opts({"config": [1]}), 422, "invalid_option"),
    ("device cuda:999", _opts({"device": "cuda:999"}), 422, "invalid_option"),
    ("matcher onnx without a model", _opts({"matcher": "onnx"}), 422, "invalid_option"),
    (
        "onnx_model a server path",
        _opts({"matcher": "onnx", "onnx_model": "/etc/passwd"}),
        422,
        "invalid_option",
    ),
    ("onnx_model not uploaded", _opts({"matcher": "onnx", "onnx_model": "m.onnx"}), 422, "model_not_found"),
    ("ablation unknown", _opts({"ablation": "everything"}), 422, "invalid_option"),
    ("profile null", _opts({"profile": None}), 422, "invalid_option"),
    # the dataset
    ("format wrong", _doc(_set("format", value="other")), 422, "invalid_field"),
    ("version 99", _doc(_set("version", value=99)), 422, "invalid_field"),
    ("units feet", _doc(_set("units", value="feet")), 422, "invalid_field"),
    ("camera axes opengl", _doc(_set("camera_axes", value="opengl")), 422, "invalid_field"),
    ("world-to-camera poses", _doc(_set("pose", value="world_to_camera")), 422, "invalid_field"),
    ("ray depth", _doc(_set("depth", value="ray")), 422, "invalid_field"),
    ("no frames", _doc(_set("frames", value=[])), 422, "no_views"),
    ("frames not a list", _doc(_set("frames", value={})), 422, "invalid_field"),
    ("a frame not an object", _doc(_set("frames", 0, value=5)), 422, "invalid_field"),
    ("K missing", _doc(_drop("frames", 0, "K")), 422, "invalid_field"),
    ("K 2x2", _doc(_set("frames", 0, "K", value=[[1, 0], [0, 1]])), 422, "invalid_field"),
    ("negative focal length", _doc(_set("frames", 0, "K", 0, 0, value=-25.6)), 422, "invalid_field"),
    ("c2w 3x3", _doc(_set(*POSE, value=[[1, 0, 0], [0, 1, 0], [0, 0, 1]])), 422, "invalid_field"),
    ("c2w a string", _doc(_set(*POSE, value="identity")), 422, "invalid_field"),
    ("c2w scaled", _doc(_set(*POSE, 0, 0, value=2.0)), 422, "non_rigid_pose"),
    ("c2w infinite", _doc(_set(*POSE, 0, 3, value=1e999)), 422, "non_finite_pose"),
    ("image file missing", _doc(_set("frames", 1, "image", value="images/nope.png")), 422, "missing_file"),
    (
        "image path absolute",
        _doc(_set("frames", 1, "image", value="/etc/passwd")),
        422,
        "path_escapes_dataset",
    ),
    (
        "image path escapes",
        _doc(_set("frames", 1, "image", value="../../x.png")),
        422,
        "path_escapes_dataset",
    ),
    ("views of two sizes", _doc(_set("frames", 0, "width", value=64)), 422, "mixed_image_sizes"),
    ("width zero", _doc(_set("frames", 0, "width", value=0)), 422, "invalid_field"),
    ("depth file missing", _doc(_set("frames", 0, "depth", value="depth/nope.npy")), 422, "missing_file"),
    ("normal file missing", _doc(_set("frames", 0, "normal", value="normals/nope.png")), 422, "missing_file"),
    ("gt mesh file missing", _doc(_set("gt_mesh", value="nope.ply")), 422, "missing_file"),
    ("two views of one name", _doc(_set("frames", 1, "name", value="0000")), 422, "duplicate_name"),
    ("sparis.json not JSON", _replace("sparis.json", b"{nope"), 422, "invalid_field"),
    ("sparis.json a list", _replace("sparis.json", b"[]"), 422, "invalid_field"),
    ("an image that is text", _replace("images/0000.png", b"hello"), 422, "unreadable_image"),
    ("an empty image", _replace("images/0000.png", b""), 422, "unreadable_image"),
    ("a depth map that is garbage", _replace("depth/0000.npy", b"garbage"), 422, "invalid_field"),
    ("a normal map that is garbage", _replace("normals/0000.png", b"garbage"), 422, "unreadable_image"),
    ("the dataset's gt mesh broken", _replace("gt_mesh.ply", b"ply\ngarbage"), 422, "invalid_field"),
    ("an image missing", _without("images/0001.png"), 422, "missing_file"),
    (
        "no dataset description",
        lambda t: _files([(n, b) for n, b in t if n.endswith(".png")]),
        422,
        "unknown_format",
    ),
]
