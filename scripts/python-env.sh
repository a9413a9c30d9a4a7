#!/usr/bin/env bash
# Creates (once) the project's Python virtual environment in .venv and installs the package
# servo_tools (pyproject.toml, tools/servo_tools) into it, editable, with its requirements
# (requirements.txt) and pytest. Idempotent and fast: when the stamp (a hash of
# pyproject.toml and requirements.txt) matches and the package imports, it only checks.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
venv="$root/.venv"
py=${PYTHON:-python3}
if [ ! -x "$venv/bin/python" ]; then
  if ! "$py" -m venv "$venv"; then
    rm -rf "$venv"
    echo "python-env.sh: '$py -m venv' failed; on Debian and Ubuntu the venv module is the package" \
      "python3-venv (or set PYTHON to a Python 3 that has it)" >&2
    exit 1
  fi
fi
stamp="$venv/.servo-tools.sha"
want=$(cat "$root/pyproject.toml" "$root/requirements.txt" | sha256sum | cut -d' ' -f1)
# the import also catches an editable install that points at another checkout
installed() {
  "$venv/bin/python" - "$root/tools/servo_tools" <<'PY' 2>/dev/null
import os, sys
import servo_tools
sys.exit(os.path.realpath(os.path.dirname(servo_tools.__file__)) != os.path.realpath(sys.argv[1]))
PY
}
if [ ! -f "$stamp" ] || [ "$(cat "$stamp")" != "$want" ] || ! installed; then
  "$venv/bin/python" -m pip install --quiet --disable-pip-version-check --upgrade pip
  "$venv/bin/python" -m pip install --quiet --disable-pip-version-check -e "$root[test]"
  installed || { echo "python-env.sh: servo_tools is not importable from $root/tools after the install" >&2; exit 1; }
  echo "$want" > "$stamp"
fi
