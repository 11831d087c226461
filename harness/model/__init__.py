"""Stage "model"."""
