"""Monte Carlo parameter sweeps of an FMI 2.0 Co-Simulation FMU (here: the closed-loop
`ServoLoop`) on Dask.

Modules:

- `sampling`: the ranges to vary (defaults from the FMU's start values, `--vary` specs) and
  the deterministic design (Latin hypercube or plain random, numpy `Generator(seed)`);
- `simulate`: the worker side: one extracted FMU and one instantiated `FMU2Slave` per worker
  thread, `fmi2Reset` between samples, per-sample metrics and captured log messages;
- `runner`: Dask orchestration (a `LocalCluster` or an existing scheduler);
- `report`: the CSV, the summary table and the PNG;
- `cli`: the `servo-sweep` command.

The worker side (`simulate`) needs only numpy and fmpy; `servo_tools.sweep` (with the empty
top-level `servo_tools/__init__.py`) is shipped to the workers with `Client.upload_file`, so
remote workers need neither a checkout of the project nor this package installed.
"""
