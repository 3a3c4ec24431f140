"""Sparis: neural implicit surface reconstruction of indoor scenes from sparse posed views."""

__version__ = "0.1.0"
