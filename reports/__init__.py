"""The generated blocks of README.md and docs/ (:mod:`reports.blocks`, :mod:`reports.pages`), one module per page
(:mod:`reports.readme`, :mod:`reports.results`, :mod:`reports.clocks`, :mod:`reports.stability`,
:mod:`reports.accuracy`), and the records they read back (:mod:`study.clock_records`, :mod:`reports.study_cost`).
The report drivers in yade_scripts/ print what these return. No YADE."""
