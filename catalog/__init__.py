"""Run files and study records without YADE: names, status (with the run's lock), study catalogue, results.

What needs no simulation lives here, so status tools, sweep generators and figures never boot YADE:
:mod:`catalog.runfile` (the HDF5 run-file format: writer and the one reader), :mod:`catalog.naming` (run names from the resolved config), :mod:`catalog.status` (complete / running /
dead / failed / unreadable, with the holder of a live run's lock), :mod:`catalog.records` (the
figure-ready records of results/), :mod:`catalog.study` (which runs a study is made of, and what is left).
"""
