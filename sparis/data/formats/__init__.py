"""Readers and writers of dataset formats; each converts to the canonical conventions on the way in."""
