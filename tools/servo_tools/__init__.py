"""servo_tools: the Python side of servo-fmu, one package installed (editable) into the
project's .venv by scripts/python-env.sh.

Modules:

- `system`: the plant + controller (+ load) system, the components' variables, a run's
  `Result`, `FunctionLoad` (a load as a Python function), the default paths;
- `cosim`: three co-simulation masters over that system (libcosim, ecos, the Python
  master of `python_master`) and the load hook `run_load_hook`;
- `python_master`: the Python master over fmpy's FMU2Slave (Jacobi, Gauss-Seidel);
- `ssp`, `osp`: SSP 1.0 packages and OspSystemStructure.xml files of that system;
  `ssv`: SSP parameter-value files;
- `presets`: the presets of docs/model.md 4 as .ssv parameter sets (and their generation
  from servo-sim); `presets_cli`: the servo-preset command;
- `paper_figures`: the paper's Figures 1-6 and the constraint summary;
- `sweep`: Monte Carlo parameter sweeps on Dask (`sweep.cli` is the command);
- `load`: the third-party load FMU RodLoad (a PythonFMU script) and its build;
- `icons`: the FMUs' model.png icons;
- `models`: the list of FMUs the exporter writes;
- `cli`: what the commands share (system arguments, `inst.var=value` overrides).

Console commands (pyproject.toml): servo-sweep, servo-ssp, servo-osp, servo-figures,
servo-load-fmu, servo-icons, servo-cosim, servo-preset.

Importing the package imports nothing else: the sweep ships `servo_tools.sweep` to remote
Dask workers that have only numpy and fmpy.
"""
