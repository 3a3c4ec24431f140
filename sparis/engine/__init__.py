"""Training: configs and profiles, the trainer, checkpoints, progress callbacks."""
