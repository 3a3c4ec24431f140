"""The installed environment is the one the project asks for."""

import importlib.util

import cv2


def test_opencv_contrib_modules_are_importable():
    # Another package pulling plain opencv-python-headless would overwrite cv2 and lose these.
    assert hasattr(cv2, "xfeatures2d")
    assert hasattr(cv2, "ximgproc")
    assert cv2.SIFT_create() is not None


def test_no_generic_top_level_package_is_installed():
    # Our own code lives under sparis*: a site-packages module called `service` would shadow users'.
    spec = importlib.util.find_spec("service")
    assert spec is None or "site-packages" not in str(spec.origin)
