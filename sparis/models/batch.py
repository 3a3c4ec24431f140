"""Keys of a training batch: priors enter as data under these names, and each loss runs only when its
keys are present and its weight is positive."""

from __future__ import annotations

from enum import StrEnum


class Key(StrEnum):
    RGB = "rgb"  #: (N, 3) target colours of the colour rays
    RGB_RAYS = "rgb_rays"  #: number of colour rays at the head of the batch
    PRIOR_DEPTH = "prior_depth"  #: (P,) prior ray depth of the reference rays (normalised units)
    PRIOR_DEPTH_SRC = "prior_depth_src"  #: (P,) prior ray depth of the matched source rays
    PRIOR_CERTAINTY = "prior_certainty"  #: (P,) match certainty
    PRIOR_WEIGHT = "prior_weight"  #: (P,) epipolar weight
    PIXEL_SRC = "pixel_src"  #: (P, 2) matched pixels in the source view
    PIXEL_REF = "pixel_ref"  #: (P, 2) the reference pixels
    K_REF = "K_ref"  #: (3, 3)
    K_SRC = "K_src"  #: (3, 3)
    C2W_REF = "c2w_ref"  #: (4, 4) world frame
    C2W_SRC = "c2w_src"  #: (4, 4) world frame
    NORMAL = "normal"  #: (N, 3) prior normals of the colour rays, world frame
    PLANE_DEPTH = "plane_depth"  #: (Q,) plane-prior ray depth of the plane rays (after the prior rays)
    PLANE_CERTAINTY = "plane_certainty"  #: (Q,)
