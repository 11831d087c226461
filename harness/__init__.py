"""DEM validation harness for Goel, Wadley & Deshpande (granular slugs on rigid targets)."""
