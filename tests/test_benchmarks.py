"""The reconstruction benchmark's tiny mode runs end to end and prints its document (the CI sanity check)."""

from __future__ import annotations

import json

from benchmarks.reconstruct import main
from sparis.pipeline.stages import NAMES


def test_reconstruct_benchmark_tiny_mode(capsys):
    assert main(["--tiny"]) == 0
    doc = json.loads(capsys.readouterr().out)
    assert doc["mode"] == "tiny" and doc["machine"]["cpus"] >= 1
    (row,) = doc["scenes"]
    assert "error" not in row, row
    assert 0 <= row["fscore"] <= 1 and row["peak_rss_mb"] > 0
    assert set(row["seconds"]) == set(NAMES)  # every stage of the registry
    assert "fscore" in row["baseline_tsdf"] and doc["medians"]["fscore"] == row["fscore"]
    # COLMAP runs (or says why not); 32 x 32 images give SIFT too little to triangulate, so F is 0
    assert "fscore" in row["baseline_colmap"] or "bench" in row["baseline_colmap"]["error"]
    assert row["range_m"][1] > 2.0 and row["kind"] == "tiny" and doc["by_kind"]["tiny"]
