"""Pure geometry: cameras, rays, SE(3), epipolar geometry, triangulation and the project's conventions.

Nothing here holds state, reads files or knows about configs; every function documents its shapes.
"""
