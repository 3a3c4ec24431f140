"""Inter-image priors: matching, triangulated depth priors, the angular source filter, epipolar weights."""
