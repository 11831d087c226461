"""Stage "studies"."""
