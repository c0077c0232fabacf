"""Independent references shared by the benchmarks and the tests (on pytest's pythonpath): the
vectorised numpy path evaluation (``reference_numpy``) and the TOPP-RA timing (``toppra_reference``)."""
