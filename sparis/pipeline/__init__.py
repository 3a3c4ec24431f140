"""The stages a job runs; each reads earlier groups of the scene bundle and writes its own."""
