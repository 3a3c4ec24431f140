"""Mesh metrics (Accuracy, Completeness, Precision, Recall, F-score, Chamfer, normal consistency) and the
visibility culling that decides which surfaces count."""
