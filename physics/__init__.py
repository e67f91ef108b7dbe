"""The physics of a scene as plain functions of its parameters (SI units; no YADE, no config objects).

:mod:`physics.contact`: grain scales and the contact law (t0, V*, kn, cn, the critical step);
:mod:`physics.fluid`: the pore fluid's diffusivity and the stability bounds of its coupling.
configs/params.py exposes them as properties of a resolved config, and validates against the bounds; the
scene (engines/scene.py) and the pore-fluid engine read the same properties.
"""
