# sdm.fit and sdm.eval: the CLI's results from arrays, its options and messages, progress,
# Ctrl-C, and fits on several threads at once.
import _thread
import json
import os
import signal
import threading
import time

import numpy as np
import pytest

import sdm
from conftest import cli_error, run_cli

# Quick settings: a sphere:L2 template onto an ellipsoid:L3 file takes about a second.
QUICK = {"finish_retries": 0, "backend": "cpu", "threads": 1}


def test_fit_from_arrays_equals_the_cli(files, tmp_path):
    out = tmp_path / "cli.off"
    run_cli("fit", files["template"], files["target"], "-o", out, "--seed", 7, "--finish-retries", 0,
            "--backend", "cpu", "--threads", 1, "--report", tmp_path / "cli.json")
    template, target = sdm.load(files["template"]), sdm.load(files["target"])
    result = sdm.fit((template.vertices, template.faces), (target.vertices, target.faces), seed=7, **QUICK)
    sdm.save(result.mesh, tmp_path / "py.off")
    assert (tmp_path / "py.off").read_bytes() == out.read_bytes()
    assert result.vertices.shape == template.vertices.shape and result.vertices.dtype == np.float32
    np.testing.assert_array_equal(result.faces, template.faces)
    np.testing.assert_array_equal(result.error, result.mesh.attributes["_ERROR"])
    cli_report = json.loads((tmp_path / "cli.json").read_text())
    assert result.report["quality"] == {**cli_report["quality"], "seconds": result.report["quality"]["seconds"]}
    assert result.report["parameters"] == cli_report["parameters"]
    assert result.report["inputs"]["template"]["mesh"] == "template"
    assert result.report["inputs"]["target"]["mesh"] == "target"
    assert result.report["output"] is None


def test_fit_of_meshes_paths_and_specs_equals_the_cli(files, tmp_path):
    features = tmp_path / "features.json"
    features.write_text(json.dumps({"features": [{"vertex": 0, "target_vertex": 5}]}))
    run_cli("fit", files["template"], "ellipsoid:L3", "-o", tmp_path / "cli.off", "--seed", 3, "--features", features,
            "--density", "uniform", "--finish-retries", 0, "--backend", "cpu", "--threads", 1)
    result = sdm.fit(sdm.load(files["template"]), "ellipsoid:L3", seed=3, features=features, density="uniform", **QUICK)
    sdm.save(result.mesh, tmp_path / "py.off")
    assert (tmp_path / "py.off").read_bytes() == (tmp_path / "cli.off").read_bytes()
    from_path = sdm.fit(str(files["template"]), files["target"], seed=3, verbose=False, **QUICK)
    assert from_path.report["inputs"]["template"]["file"] == str(files["template"])
    assert sdm.fit(files["template"], "ellipsoid:L2", verbose=True, **QUICK).vertices.shape == (162, 3)


def test_point_cloud_target(files):
    target = sdm.load(files["target"])
    cloud = sdm.point_cloud(target.vertices, normals=target.attributes.get("NORMAL"))
    result = sdm.fit("sphere:L2", cloud, seed=1, **QUICK)
    assert result.report["inputs"]["target"]["point_cloud"] is True
    assert result.report["quality"]["flipped_faces"] == 0
    bare = sdm.fit("sphere:L2", target.vertices, seed=1, **QUICK)
    assert bare.report["inputs"]["target"]["point_cloud"] is True


def test_eval_equals_the_cli(files, tmp_path):
    result = sdm.fit(files["template"], files["target"], seed=2, **QUICK)
    sdm.save(result.mesh, tmp_path / "fit.off")
    cli = json.loads(run_cli("eval", tmp_path / "fit.off", "-t", files["target"], "--json", "--samples", 2000,
                             "--source", files["template"], "--list-defects").stdout)
    ours = sdm.eval(result.mesh, sdm.load(files["target"]), source=files["template"], samples=2000, list_defects=True)
    assert ours == cli
    assert sdm.eval(tmp_path / "fit.off", files["target"], samples=2000)["faces"] == 320
    with pytest.raises(ValueError, match="^coverage: "):
        sdm.eval(result.mesh, files["target"], coverage=2)
    with pytest.raises(ValueError, match="^samples: "):
        sdm.eval(result.mesh, files["target"], samples=-1)


def test_options_are_checked():
    with pytest.raises(TypeError, match="'finish_retriez'"):
        sdm.fit("sphere:L2", "sphere", finish_retriez=0)
    with pytest.raises(TypeError, match="'progress_mode'"):
        sdm.fit("sphere:L2", "sphere", progress_mode="json")
    with pytest.raises(ValueError, match="--finish-retries"):
        sdm.fit("sphere:L2", "sphere", finish_retries=1000)
    with pytest.raises(ValueError) as error:
        sdm.fit("sphere:L2", "sphere", method="magic")
    assert str(error.value) == cli_error("fit", "sphere:L2", "sphere", "-o", "/tmp/never.off", "--method", "magic")
    with pytest.raises(TypeError, match="verbose: expected True or False"):
        sdm.fit("sphere:L2", "sphere", verbose=1)
    with pytest.raises(TypeError, match="threads: expected a value, not a bool"):
        sdm.fit("sphere:L2", "sphere", threads=True)
    with pytest.raises(TypeError, match="template: expected a Mesh"):
        sdm.fit(42, "sphere")


def test_bad_inputs_give_the_cli_message(tmp_path):
    missing = tmp_path / "missing.obj"
    with pytest.raises(ValueError) as error:
        sdm.fit("sphere:L2", missing, **QUICK)
    assert str(error.value) == cli_error("fit", "sphere:L2", missing, "-o", tmp_path / "out.off")
    open_mesh = sdm.Mesh(np.eye(3), [[0, 1, 2]])
    with pytest.raises(ValueError, match="^template: ") as error:
        sdm.fit(open_mesh, "sphere", **QUICK)
    sdm.save(open_mesh, tmp_path / "open.off")
    cli_message = cli_error("fit", tmp_path / "open.off", "sphere", "-o", tmp_path / "out.off")
    assert str(error.value) == cli_message.replace(str(tmp_path / "open.off"), "template")
    with pytest.raises(ValueError, match="template vertices: row 0 is not finite"):
        sdm.fit(([[np.inf, 0, 0], [1, 0, 0], [0, 1, 0]], [[0, 1, 2]]), "sphere")


def test_progress_events(files):
    events = []
    sdm.fit(files["template"], files["target"], progress=events.append, **QUICK)
    assert events and all(set(e) >= {"phase", "fraction", "rate", "unit", "elapsed_s"} for e in events)
    assert any(e.get("done") for e in events)
    assert {"learning", "relaxing"} <= {e["phase"] for e in events}


def test_keyboard_interrupt_stops_the_fit(files):
    def interrupt(event):
        raise KeyboardInterrupt

    with pytest.raises(KeyboardInterrupt):
        sdm.fit(files["template"], files["target"], progress=interrupt, **QUICK)

    def signal(event):
        _thread.interrupt_main()  # as Ctrl-C: handled at the fit's next check

    seen = []
    with pytest.raises(KeyboardInterrupt):
        sdm.fit(files["template"], files["target"], progress=lambda e: (seen.append(e), signal(e)), **QUICK)
    assert len(seen) < 5
    # The module is still usable, and a later fit gives the usual result.
    assert sdm.fit(files["template"], files["target"], seed=4, **QUICK).report["quality"]["flipped_faces"] == 0


def test_ctrl_c_stops_a_fit_without_a_callback(files):
    # A real SIGINT, as a terminal sends it, while the fit runs with the GIL let go.
    timer = threading.Timer(0.3, os.kill, (os.getpid(), signal.SIGINT))
    timer.start()
    try:
        with pytest.raises(KeyboardInterrupt):
            sdm.fit("sphere:L4", files["target"], **QUICK)  # about 5 s to the end
    finally:
        timer.cancel()


def test_a_progress_callback_error_reaches_the_caller(files):
    def fail(event):
        raise RuntimeError("from the callback")

    with pytest.raises(RuntimeError, match="from the callback"):
        sdm.fit(files["template"], files["target"], progress=fail, **QUICK)


def test_two_threads_at_once_equal_one_after_the_other(files):
    seeds = [11, 12]
    alone = [sdm.fit(files["template"], files["target"], seed=s, **QUICK).vertices for s in seeds]
    together, times = [None, None], [[], []]

    def run(i):
        record = lambda event: times[i].append(time.monotonic())
        together[i] = sdm.fit(files["template"], files["target"], seed=seeds[i], progress=record, **QUICK).vertices

    threads = [threading.Thread(target=run, args=(i,)) for i in range(2)]
    for t in threads:
        t.start()
    for t in threads:
        t.join()
    for a, b in zip(alone, together):
        np.testing.assert_array_equal(a, b)
    assert not np.array_equal(alone[0], alone[1])
    # They ran at the same time: each began before the other ended (the GIL is let go).
    assert max(t[0] for t in times) < min(t[-1] for t in times)


def test_vulkan_backend_equals_the_cli_and_refusals_are_the_clis(files, tmp_path):
    run_cli("fit", files["template"], files["target"], "-o", tmp_path / "cli.off", "--seed", 5, "--finish-retries", 0,
            "--backend", "vulkan", "--threads", 1)
    result = sdm.fit(files["template"], files["target"], seed=5, finish_retries=0, backend="vulkan", threads=1)
    assert result.report["backend"]["selected"].startswith("vulkan")
    sdm.save(result.mesh, tmp_path / "py.off")
    assert (tmp_path / "py.off").read_bytes() == (tmp_path / "cli.off").read_bytes()
    with pytest.raises(ValueError) as error:
        sdm.fit(files["template"], files["target"], backend="vulkan", device="no such device")
    assert str(error.value) == cli_error("fit", files["template"], files["target"], "-o", tmp_path / "x.off",
                                         "--backend", "vulkan", "--device", "no such device")
