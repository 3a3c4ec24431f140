"""The Sparis job service: a REST API over the reconstruction pipeline (``sparis serve``).

The API process never imports torch: the pipeline runs in spawned worker processes (``service.job_process``).
"""

__version__ = "0.1.0"
