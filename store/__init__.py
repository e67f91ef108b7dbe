"""What a run leaves behind, without YADE: the HDF5 run file (:mod:`store.runfile`, its writer and one reader), the
figure-ready records of results/ (:mod:`store.records`), run names from the resolved config (:mod:`store.naming`,
:mod:`store.name_history`) and a run's status with the lock of a live run (:mod:`store.status`). Below analysis:
it imports only configs and physics."""
