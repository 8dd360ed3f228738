"""The JSON Schema in an editor: the YAML language server (what VS Code's YAML extension, Neovim's
yamlls and others run) reads it from the ``# yaml-language-server: $schema=`` modeline and flags
mistakes, completes keys and explains them on hover. Spoken to over LSP, as an editor does."""

from __future__ import annotations

import json
import os
import queue
import shutil
import subprocess
import threading
import time
from pathlib import Path
from typing import Any

import pytest

ROOT = Path(__file__).resolve().parent.parent
SCHEMA = (ROOT / "docs" / "schema" / "system-file.schema.json").as_uri()

pytestmark = pytest.mark.timeout(120)


def language_server() -> str | None:
    local = ROOT / ".cache" / "node" / "node_modules" / ".bin" / "yaml-language-server"
    if local.exists():
        return str(local)
    return os.environ.get("YAML_LANGUAGE_SERVER") or shutil.which("yaml-language-server")


class Client:
    """A minimal LSP client over stdio: requests, notifications, and the server's messages."""

    def __init__(self, command: str) -> None:
        self.process = subprocess.Popen(
            [command, "--stdio"],
            stdin=subprocess.PIPE,
            stdout=subprocess.PIPE,
            stderr=subprocess.DEVNULL,
        )
        self.messages: queue.Queue[dict[str, Any]] = queue.Queue()
        self.reader = threading.Thread(target=self._read, daemon=True)
        self.reader.start()
        self.next_id = 0

    def _read(self) -> None:
        out = self.process.stdout
        assert out is not None
        while True:
            length = 0
            while line := out.readline().decode().strip():
                name, _, value = line.partition(":")
                if name.lower() == "content-length":
                    length = int(value)
            if not length:
                return
            self.messages.put(json.loads(out.read(length)))

    def send(self, message: dict[str, Any]) -> None:
        data = json.dumps({"jsonrpc": "2.0", **message}).encode()
        stdin = self.process.stdin
        assert stdin is not None
        stdin.write(b"Content-Length: %d\r\n\r\n" % len(data) + data)
        stdin.flush()

    def request(self, method: str, params: dict[str, Any]) -> Any:
        self.next_id += 1
        self.send({"id": self.next_id, "method": method, "params": params})
        wanted = self.next_id
        return self.wait(lambda m: m.get("id") == wanted)["result"]

    def wait(self, match: Any, timeout: float = 60) -> dict[str, Any]:
        end = time.monotonic() + timeout
        while time.monotonic() < end:
            try:
                message = self.messages.get(timeout=1)
            except queue.Empty:
                continue
            if message.get("method") == "workspace/configuration":  # the editor's settings
                items = message["params"]["items"]
                self.send({"id": message["id"], "result": [{"validate": True}] * len(items)})
            elif "id" in message and "method" in message:  # other server requests: accept
                self.send({"id": message["id"], "result": None})
            elif match(message):
                return message
        raise AssertionError("no answer from the language server")

    def close(self) -> None:
        self.process.kill()
        self.process.wait(timeout=10)
        self.reader.join(timeout=10)  # it stops at the end of the server's output
        for pipe in (self.process.stdin, self.process.stdout):
            if pipe is not None:
                pipe.close()


@pytest.fixture
def client(tmp_path: Path) -> Any:
    command = language_server()
    if command is None:
        pytest.skip("yaml-language-server is not installed (scripts/test.sh installs it)")
    c = Client(command)
    c.request("initialize", {"processId": None, "rootUri": tmp_path.as_uri(), "capabilities": {}})
    c.send({"method": "initialized", "params": {}})
    settings = {"yaml": {"validate": True, "completion": True, "hover": True}}
    c.send({"method": "workspace/didChangeConfiguration", "params": {"settings": settings}})
    yield c
    c.close()


MODELINE = f"# yaml-language-server: $schema={SCHEMA}\n"


def open_file(client: Client, uri: str, text: str) -> None:
    document = {"uri": uri, "languageId": "yaml", "version": 1, "text": text}
    client.send({"method": "textDocument/didOpen", "params": {"textDocument": document}})


def test_mistakes_are_flagged_where_they_are(client: Client, tmp_path: Path) -> None:
    text = MODELINE + (
        "coordinates: [theta]\n"
        "parameters: {m: 1, g: 9.81, l: 1}\n"
        "particles:\n"
        "  bob: {mass: m, position: [x, y, 0, 1]}\n"
        "potentail: m*g*l*cos(theta)\n"
        "rigid_bodies:\n"
        "  b: {mass: 1, position: [0, 0, 0], inertia: [1, 1, 1],"
        " orientation: {sequence: ZZX, angles: [theta, 0, 0]}}\n"
    )
    uri = (tmp_path / "pendulum.yaml").as_uri()
    open_file(client, uri, text)
    published = client.wait(
        lambda m: (
            m.get("method") == "textDocument/publishDiagnostics"
            and m["params"]["uri"] == uri
            and m["params"]["diagnostics"]
        )
    )
    found = {
        (d["range"]["start"]["line"] + 1, d["message"]) for d in published["params"]["diagnostics"]
    }
    lines = {line for line, _ in found}
    assert {5, 6, 8} <= lines, found  # the position, the misspelt key, the rotation sequence
    assert (6, "Property potentail is not allowed.") in found
    assert any(line == 8 and '"ZXZ"' in message for line, message in found)


def test_a_valid_file_has_no_diagnostics(client: Client, tmp_path: Path) -> None:
    uri = (tmp_path / "elastic.yaml").as_uri()
    text = MODELINE + (ROOT / "systems" / "elastic_pendulum.yaml").read_text(encoding="utf-8")
    open_file(client, uri, text + "potentail: 0\n")  # one mistake, so the server must answer
    published = client.wait(
        lambda m: (
            m.get("method") == "textDocument/publishDiagnostics"
            and m["params"]["uri"] == uri
            and m["params"]["diagnostics"]
        )
    )
    messages = [d["message"] for d in published["params"]["diagnostics"]]
    assert messages == ["Property potentail is not allowed."]  # and nothing about the rest


def test_keys_complete_and_explain_themselves(client: Client, tmp_path: Path) -> None:
    uri = (tmp_path / "new.yaml").as_uri()
    open_file(client, uri, MODELINE + "coordinates: [theta]\npot")
    result = client.request(
        "textDocument/completion",
        {"textDocument": {"uri": uri}, "position": {"line": 2, "character": 3}},
    )
    items = result["items"] if isinstance(result, dict) else result
    labels = {item["label"] for item in items}
    assert {"potential", "particles", "rigid_bodies", "initial"} <= labels
    assert "coordinates" not in labels  # already there
    hover = client.request(
        "textDocument/hover",
        {"textDocument": {"uri": uri}, "position": {"line": 1, "character": 3}},
    )
    assert "generalized coordinates, each a function of time" in hover["contents"]["value"]
