"""Stage "report"."""
