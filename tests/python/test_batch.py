# sdm.batch: the CLI's files and summary from Python, its progress events and its refusals.
import _thread
import json
import os
import signal
import threading

import pytest

import sdm
from conftest import cli_error, run_cli

QUICK = {"finish_retries": 0, "backend": "cpu", "threads": 1}
CLI_QUICK = ["--finish-retries", 0, "--backend", "cpu", "--threads", 1]
KINDS = ("ellipsoid", "box", "capsule")


@pytest.fixture(scope="module")
def targets(tmp_path_factory):
    """Three small closed targets as OFF files, written by the CLI."""
    folder = tmp_path_factory.mktemp("targets")
    paths = [folder / f"{kind}.off" for kind in KINDS]
    for kind, path in zip(KINDS, paths):
        run_cli("primitive", kind, "-o", path)
    return paths


def test_batch_writes_the_cli_bytes_and_returns_its_summary(targets, tmp_path):
    run_cli("batch", "sphere:L2", *targets, "-o", tmp_path / "cli", "--seed", 4, "--jobs", 2, "--progress", "none", *CLI_QUICK)
    events = []
    summary = sdm.batch("sphere:L2", targets, output_dir=tmp_path / "py", seed=4, jobs=2, progress=events.append, **QUICK)
    assert (tmp_path / "py" / "summary.json").read_bytes() == (tmp_path / "cli" / "summary.json").read_bytes()
    assert summary == json.loads((tmp_path / "cli" / "summary.json").read_text())
    for kind in KINDS:
        assert (tmp_path / "py" / f"{kind}.glb").read_bytes() == (tmp_path / "cli" / f"{kind}.glb").read_bytes()
    finished = [e for e in events if e.get("item")]
    assert sorted(e["item"]["name"] for e in finished) == sorted(KINDS)
    assert finished[-1]["finished"] == 3 and finished[-1]["left"] == 0
    assert all(e["item"]["status"] == "ok" and not e["item"]["kept"] for e in finished)
    # A rerun keeps every item, as the CLI's does.
    again = []
    assert sdm.batch("sphere:L2", targets, output_dir=tmp_path / "py", seed=4, progress=again.append, **QUICK) == summary
    assert all(e["item"]["kept"] for e in again if e.get("item"))


def test_batch_from_a_manifest_in_another_format(targets, tmp_path):
    manifest = tmp_path / "items.csv"
    manifest.write_text("target,name\n" + "".join(f"{p},{p.stem}-m\n" for p in targets[:2]))
    run_cli("batch", "sphere:L2", "--manifest", manifest, "-o", tmp_path / "cli", "--format", "off", "--progress", "none", *CLI_QUICK)
    summary = sdm.batch("sphere:L2", manifest=manifest, output_dir=tmp_path / "py", format="off", **QUICK)
    assert [item["name"] for item in summary["items"]] == ["ellipsoid-m", "box-m"]
    assert (tmp_path / "py" / "box-m.off").read_bytes() == (tmp_path / "cli" / "box-m.off").read_bytes()


def test_batch_refusals_are_the_cli_messages(targets, tmp_path):
    out = tmp_path / "out"
    with pytest.raises(ValueError) as error:
        sdm.batch("sphere:L2", targets, manifest=tmp_path / "m.csv", output_dir=out)
    assert str(error.value) == cli_error("batch", "sphere:L2", *targets, "--manifest", tmp_path / "m.csv", "-o", out)
    with pytest.raises(ValueError) as error:
        sdm.batch("sphere:L2", targets, output_dir=out, format="stl")
    assert str(error.value) == cli_error("batch", "sphere:L2", *targets, "-o", out, "--format", "stl")
    with pytest.raises(ValueError) as error:
        sdm.batch("sphere:L2", targets, output_dir=out, jobs=-1)
    # The parser's message, without the "sdm: " and "(see sdm --help)" the CLI puts around it.
    assert str(error.value) in cli_error("batch", "sphere:L2", *targets, "-o", out, "--jobs", -1)
    with pytest.raises(ValueError) as error:
        sdm.batch("sphere:L2", targets, output_dir=out, shard_index=0)
    assert str(error.value) == cli_error("batch", "sphere:L2", *targets, "-o", out, "--shard-index", 0)
    with pytest.raises(TypeError):
        sdm.batch("sphere:L2", targets, output_dir=out, no_such_option=1)
    with pytest.raises(TypeError):
        sdm.batch("sphere:L2", targets, output=out)
    with pytest.raises(TypeError):
        sdm.batch("sphere:L2", str(targets[0]), output_dir=out)


def test_an_exception_in_progress_is_raised_after_the_run(targets, tmp_path):
    def fail(event):
        raise RuntimeError("stop here")

    with pytest.raises(RuntimeError, match="stop here"):
        sdm.batch("sphere:L2", targets[:1], output_dir=tmp_path, progress=fail, **QUICK)
    assert (tmp_path / "summary.json").exists()


def test_ctrl_c_stops_the_batch_and_a_rerun_fits_the_rest(targets, tmp_path):
    out = tmp_path / "out"

    def interrupt_after_the_first(event):
        if event.get("item"):
            _thread.interrupt_main()  # as Ctrl-C: the batch's waiting thread sees it at its next check

    with pytest.raises(KeyboardInterrupt):
        sdm.batch("sphere:L2", targets, output_dir=out, seed=4, jobs=1, progress=interrupt_after_the_first, **QUICK)
    first = KINDS[0]
    assert (out / f"{first}.glb").exists() and (out / f"{first}.json").exists()
    assert not (out / "summary.json").exists()
    meshes = sorted(p.name for p in out.glob("*.glb"))
    assert len(meshes) < len(KINDS), "the batch ran to its end"
    assert not [p.name for p in out.iterdir() if p.name.startswith(".")], "temporaries left"
    # A rerun keeps the finished item and fits the rest, giving the files of an uninterrupted run.
    events = []
    summary = sdm.batch("sphere:L2", targets, output_dir=out, seed=4, jobs=1, progress=events.append, **QUICK)
    kept = {e["item"]["name"] for e in events if e.get("item") and e["item"]["kept"]}
    assert first in kept and len(kept) == len(meshes)
    whole = sdm.batch("sphere:L2", targets, output_dir=tmp_path / "whole", seed=4, jobs=1, **QUICK)
    assert summary == whole
    for kind in KINDS:
        assert (out / f"{kind}.glb").read_bytes() == (tmp_path / "whole" / f"{kind}.glb").read_bytes()


def test_a_real_sigint_stops_a_batch_of_two_jobs(targets, tmp_path):
    # A SIGINT as a terminal sends it, while two workers fit with the GIL let go.
    timer = threading.Timer(0.3, os.kill, (os.getpid(), signal.SIGINT))
    timer.start()
    try:
        with pytest.raises(KeyboardInterrupt):
            sdm.batch("sphere:L4", targets, output_dir=tmp_path, jobs=2, **QUICK)  # seconds per item
    finally:
        timer.cancel()
    assert not (tmp_path / "summary.json").exists()
    assert len(list(tmp_path.glob("*.glb"))) < len(KINDS)
