"""The README's HTTP client snippet runs as pasted, against ``serve --transport http``."""

from __future__ import annotations

import re
import socket
import subprocess
import sys
import time
from pathlib import Path

import pytest
from cli_helpers import COMMAND, env_for

pytestmark = [pytest.mark.e2e, pytest.mark.timeout(180)]

README = Path(__file__).resolve().parents[2] / "README.md"


def http_snippet() -> str:
    section = README.read_text(encoding="utf-8").split("## Streamable HTTP", 1)[1]
    found = re.search(r"```python\n(.*?)```", section, flags=re.S)
    assert found is not None, "the Streamable HTTP section has no python block"
    return found.group(1)


def free_port() -> int:
    with socket.socket(socket.AF_INET, socket.SOCK_STREAM) as s:
        s.bind(("127.0.0.1", 0))
        port: int = s.getsockname()[1]
        return port


def test_the_http_client_snippet_runs_as_pasted(tmp_path: Path) -> None:
    snippet = http_snippet()
    assert "http://127.0.0.1:8000/mcp" in snippet
    port = free_port()
    script = tmp_path / "client.py"
    script.write_text(snippet.replace(":8000/", f":{port}/"))  # the one change: a free port
    server = [*COMMAND, "serve", "--transport", "http", "--port", str(port)]
    with (
        open(tmp_path / "server.log", "wb") as log,
        subprocess.Popen(
            server, stdout=log, stderr=subprocess.STDOUT, env=env_for(tmp_path)
        ) as proc,
    ):
        try:
            deadline = time.monotonic() + 60
            while True:
                assert proc.poll() is None, (tmp_path / "server.log").read_text()
                try:
                    socket.create_connection(("127.0.0.1", port), timeout=0.5).close()
                    break
                except OSError:
                    assert time.monotonic() < deadline, "the server did not listen"
                    time.sleep(0.2)
            ran = subprocess.run(
                [sys.executable, str(script)], capture_output=True, text=True, timeout=60,
                env=env_for(tmp_path), check=False,
            )  # fmt: skip
        finally:
            proc.terminate()
            proc.wait(timeout=10)
    assert ran.returncode == 0, ran.stderr
    assert "'check_feasibility'" in ran.stdout and "'plan_mission'" in ran.stdout
