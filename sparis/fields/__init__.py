"""Neural fields: grid encodings, the SDF and colour MLPs."""
