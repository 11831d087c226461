"""Stage "slug"."""
