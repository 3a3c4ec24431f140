"""Monocular normal priors from a user-supplied ONNX model (an Omnidata-style estimator).

Contract (docs/priors.md): input ``image`` ``(1, 3, H, W)`` float32 RGB in [0, 1] at the model's size
(resized); output ``normal`` ``(1, 3, H, W)``: unit normals in the camera frame with OpenCV axes
(+x right, +y down, +z forward), pointing towards the camera. Models with other axes (Omnidata's
exports differ) are adapted with ``axes_flip``: a per-axis sign multiplied into the output.
"""

from __future__ import annotations

from pathlib import Path

import cv2
import numpy as np

from sparis.priors.matching import MatcherUnavailable


class OnnxNormalEstimator:
    def __init__(self, model: str | Path, axes_flip: tuple[float, float, float] = (1.0, 1.0, 1.0)):
        path = Path(model)
        if not path.exists():
            raise MatcherUnavailable(f"{path}: ONNX normal model not found")
        import onnxruntime as ort

        try:
            self.session = ort.InferenceSession(str(path), providers=["CPUExecutionProvider"])
        except Exception as err:  # onnxruntime raises its own exception types
            raise MatcherUnavailable(f"{path}: cannot load ONNX model ({err})") from None
        inputs = self.session.get_inputs()
        names = {o.name for o in self.session.get_outputs()}
        if [i.name for i in inputs] != ["image"] or "normal" not in names:
            raise MatcherUnavailable(f"{path}: expected input 'image' and output 'normal'")
        shape = inputs[0].shape
        self.size = (int(shape[3]), int(shape[2])) if all(isinstance(s, int) for s in shape[2:]) else None
        self.flip = np.asarray(axes_flip, dtype=np.float32)

    def estimate(self, image: np.ndarray) -> np.ndarray:
        """``(H, W, 3)`` uint8 RGB -> ``(H, W, 3)`` float32 unit camera-frame normals at the image size."""
        h, w = image.shape[:2]
        size = self.size or (w, h)
        x = cv2.resize(image, size, interpolation=cv2.INTER_AREA).astype(np.float32) / 255.0
        (normal,) = self.session.run(["normal"], {"image": x.transpose(2, 0, 1)[None]})
        n = normal[0].transpose(1, 2, 0) * self.flip
        n = cv2.resize(n, (w, h), interpolation=cv2.INTER_LINEAR)
        return (n / np.maximum(np.linalg.norm(n, axis=-1, keepdims=True), 1e-8)).astype(np.float32)
