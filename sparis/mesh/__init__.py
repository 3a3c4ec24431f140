"""Mesh extraction from the trained SDF, cleanup and export."""
