#!/usr/bin/env bash
# The ns-3 peer of docs/validation.md: ns-3.44 from PyPI (ns3==3.44.post0, CPython 3.11;
# pip builds cppyy from source, about 8 minutes the first time, 520 MB) and the rosbags
# reader, into target/ns3/venv. Idempotent.
set -euo pipefail
cd "$(dirname "$0")/../../.."
venv=target/ns3/venv
if [[ ! -x $venv/bin/python ]]; then
  python3 -m venv "$venv"
fi
"$venv/bin/pip" install --quiet --disable-pip-version-check ns3==3.44.post0 rosbags==0.11.9
"$venv/bin/python" -c 'import ns, rosbags' 2>/dev/null || { echo "setup: ns3 or rosbags do not import from $venv" >&2; exit 1; }
echo "setup: ns-3 peer ready: $venv/bin/python tests/peers/ns3/validate.py"
