"""Ray sampling and volume rendering (VolSDF)."""
