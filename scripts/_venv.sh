# Sourced by scripts/demo and scripts/test: create .venv if missing and install mjsnap into it.
# Usage: mjsnap_extras="test,dask" . scripts/_venv.sh   (extras optional)
set -euo pipefail
repo_root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$repo_root"
python_bin="${PYTHON:-python3}"
if ! "$python_bin" -c 'import sys; sys.exit(sys.version_info < (3, 11))' 2>/dev/null; then
    echo "mjsnap needs Python >= 3.11; '$python_bin' is $("$python_bin" --version 2>&1)" >&2
    exit 2
fi
if [ ! -x .venv/bin/python ]; then
    echo "creating .venv with $("$python_bin" --version)"
    "$python_bin" -m venv .venv
fi
extras="${mjsnap_extras:-}"
spec="."
[ -n "$extras" ] && spec=".[${extras}]"
# Reinstall only when pyproject.toml changed since the last install (an editable install tracks the code).
stamp=".venv/.mjsnap-installed-${extras:-base}"
if [ ! -f "$stamp" ] || [ pyproject.toml -nt "$stamp" ]; then
    echo "installing mjsnap${extras:+[$extras]} into .venv"
    .venv/bin/python -m pip install --quiet --disable-pip-version-check --upgrade pip
    .venv/bin/python -m pip install --quiet --disable-pip-version-check -e "$spec"
    touch "$stamp"
fi
export PATH="$repo_root/.venv/bin:$PATH"
export MPLBACKEND=Agg
