"""The assembly layer: validated case sections in, physics models out.

This is the only package that reads both the case schema (:mod:`tensim.case`) and builds
physics objects (:mod:`tensim.physics`); physics modules take numbers and arrays and never
see a case. Solvers call these builders; files the builders need (hydrodynamic databases,
mooring-table caches) are read through :mod:`tensim.io`.

- :mod:`tensim.model.waves`: the wave field of a ``waves`` section, its spectrum, the
  breaking check that needs the case's depth, the wave metadata stored with a result;
- :mod:`tensim.model.mooring`: the mooring system of a ``mooring`` section;
- :mod:`tensim.model.platform`: the platform's equation-of-motion arrays of a case;
- :mod:`tensim.model.riser`: the riser model of a ``riser`` section;
- :mod:`tensim.model.time_step`: the solver step of a case.

The tensioner's operating point (:mod:`tensim.solver.operating_point`) has not moved here
yet.
"""
