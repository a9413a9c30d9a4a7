"""servo_tools: the Python side of servo-fmu, one package installed (editable) into the
project's .venv by scripts/python-env.sh.

Modules:

- `cosim`: the plant + controller (+ load) system and three co-simulation masters
  (libcosim, ecos, a Python master over fmpy's FMU2Slave);
- `ssp`, `osp`: SSP 1.0 packages and OspSystemStructure.xml files of that system;
- `paper_figures`: the paper's Figures 1-6 and the constraint summary;
- `sweep`: Monte Carlo parameter sweeps on Dask (`sweep.cli` is the command);
- `load`: the third-party load FMU RodLoad (a PythonFMU script) and its build;
- `icons`: the FMUs' model.png icons;
- `models`: the list of FMUs the exporter writes;
- `cli`: what the commands share (where the checkout is, `inst.var=value` overrides).

Console commands (pyproject.toml): servo-sweep, servo-ssp, servo-osp, servo-figures,
servo-load-fmu, servo-icons, servo-cosim.

Importing the package imports nothing else: the sweep ships `servo_tools.sweep` to remote
Dask workers that have only numpy and fmpy.
"""
