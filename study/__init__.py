"""A study's plan and its draws, without YADE: the rows of its tables (:mod:`study.sweeps`,
:mod:`study.clock_tables`, :mod:`study.margin_scan`, the stiff and accuracy cases), which of their runs are done
and what is left (:mod:`study.entries`), the scheduler (:mod:`study.schedule`), collecting records
(:mod:`study.collect`), the draws figures and reports read (:mod:`study.draws`, :mod:`study.thickness_series`) and
the starts that slid at the mean load (:mod:`study.mean_load_slide`)."""
