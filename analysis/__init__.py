"""Pure functions over run files and arrays (numpy/scipy only, no YADE import)."""
