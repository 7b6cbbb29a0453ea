"""`make lab`: JupyterLab serves the notebooks and runs their cells with the project's Python.

The server is started headless, as ``make lab`` starts it (``python -m jupyterlab
notebooks/``, no browser), on a free local port with a token; the notebooks are listed
through its REST API (``/api/contents``), a kernel is started (``/api/kernels``) and one cell
of notebook 01 is run through the kernel's websocket; then the server is stopped.
"""

import json
import os
import socket
import subprocess
import sys
import time
import urllib.request
import uuid
from pathlib import Path

import nbformat
import pytest

from topotrack import paths

websocket = pytest.importorskip("websocket")

TOKEN = uuid.uuid4().hex


def _free_port():
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


def _get(url, method="GET", body=None):
    request = urllib.request.Request(url, method=method, data=body,
                                     headers={"Authorization": f"token {TOKEN}"})
    with urllib.request.urlopen(request, timeout=10) as reply:
        return json.loads(reply.read() or b"null")


@pytest.fixture(scope="module")
def server(tmp_path_factory):
    port = _free_port()
    home = tmp_path_factory.mktemp("jupyter")
    env = dict(os.environ, JUPYTER_RUNTIME_DIR=str(home / "runtime"),
               JUPYTER_CONFIG_DIR=str(home / "config"), IPYTHONDIR=str(home / "ipython"))
    command = [sys.executable, "-m", "jupyterlab", str(paths.NOTEBOOKS_DIR), "--no-browser",
               f"--ServerApp.port={port}", "--ServerApp.port_retries=0",
               "--ServerApp.ip=127.0.0.1", f"--IdentityProvider.token={TOKEN}"]
    if hasattr(os, "geteuid") and os.geteuid() == 0:  # containers and CI often run as root
        command.append("--allow-root")
    log = (home / "server.log").open("w")
    proc = subprocess.Popen(command, env=env, stdout=log, stderr=subprocess.STDOUT)
    base = f"http://127.0.0.1:{port}"
    deadline = time.monotonic() + 60
    while True:
        try:
            _get(f"{base}/api/status")
            break
        except OSError:
            if proc.poll() is not None or time.monotonic() > deadline:
                proc.kill()
                raise RuntimeError("JupyterLab did not start: "
                                   f"{(home / 'server.log').read_text()[-2000:]}") from None
            time.sleep(0.5)
    yield base, port
    try:
        _get(f"{base}/api/shutdown", method="POST", body=b"")
        proc.wait(timeout=30)
    finally:
        if proc.poll() is None:
            proc.kill()
            proc.wait()
        log.close()


def test_lab_lists_the_notebooks_through_its_rest_api(server):
    base, _ = server
    listing = _get(f"{base}/api/contents/")
    names = sorted(item["name"] for item in listing["content"] if item["type"] == "notebook")
    assert names == sorted(p.name for p in paths.NOTEBOOKS_DIR.glob("*.ipynb"))
    assert len(names) >= 6  # 01 ... 06, each listed
    page = urllib.request.urlopen(f"{base}/lab?token={TOKEN}", timeout=10)
    assert page.status == 200 and b"JupyterLab" in page.read()


def _execute(ws, code):
    """Run ``code`` on the kernel behind ``ws``; (reply status, printed text)."""
    msg_id = uuid.uuid4().hex
    ws.send(json.dumps({
        "header": {"msg_id": msg_id, "username": "test", "session": uuid.uuid4().hex,
                   "msg_type": "execute_request", "version": "5.3"},
        "parent_header": {}, "metadata": {}, "channel": "shell",
        "content": {"code": code, "silent": False, "store_history": False,
                    "user_expressions": {}, "allow_stdin": False},
    }))
    status, printed, idle = None, [], False
    deadline = time.monotonic() + 120
    while status is None or not idle:
        if time.monotonic() > deadline:
            raise TimeoutError(f"no reply to {code!r}")
        msg = json.loads(ws.recv())
        if msg.get("parent_header", {}).get("msg_id") != msg_id:
            continue
        kind = msg["msg_type"]
        if kind == "stream":
            printed.append(msg["content"]["text"])
        elif kind == "error":
            printed.append("\n".join(msg["content"]["traceback"]))
        elif kind == "execute_reply":
            status = msg["content"]["status"]
        idle = idle or (kind == "status" and msg["content"]["execution_state"] == "idle")
    return status, "".join(printed)


def test_a_kernel_runs_a_notebook_cell_with_the_projects_python(server):
    base, port = server
    kernel = _get(f"{base}/api/kernels", method="POST", body=json.dumps({"name": "python3"})
                  .encode())  # fmt: skip
    ws = websocket.create_connection(
        f"ws://127.0.0.1:{port}/api/kernels/{kernel['id']}/channels",
        header=[f"Authorization: token {TOKEN}"], timeout=120)
    try:
        nb = nbformat.read(paths.NOTEBOOKS_DIR / "01_persistence_tutorial.ipynb", as_version=4)
        imports = next(c for c in nb.cells if c.cell_type == "code"
                       and "import" in c.source and "parameters" not in c.metadata.get("tags", []))
        status, printed = _execute(ws, imports.source)
        assert status == "ok", printed
        status, printed = _execute(ws, "import sys, topotrack\nprint(sys.prefix)\n"
                                       "print(topotrack.__file__)")
        assert status == "ok", printed
        prefix, module = printed.split()
        assert Path(prefix) == Path(sys.prefix)  # the project's environment
        assert Path(module).parent == Path(paths.ROOT) / "topotrack"
    finally:
        ws.close()
        urllib.request.urlopen(urllib.request.Request(
            f"{base}/api/kernels/{kernel['id']}", method="DELETE",
            headers={"Authorization": f"token {TOKEN}"}), timeout=10)
