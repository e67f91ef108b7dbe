"""The authors' code, GranFrix (https://doi.org/10.5281/zenodo.13765084), run on this project's protocols: its input
files written from this project's config and its outputs read back (:mod:`granfrix.adapter`). No YADE."""
