"""A surface model: SDF and colour fields, a sampler and a renderer, trained by gated losses."""
