# sdm.average: the CLI's mean and report from Python, the modes as arrays, and its refusals.
import json

import numpy as np
import pytest

import sdm
from conftest import cli_error, run_cli

# Numbers that depend on the run, not on the inputs.
RUN_ONLY = ("output", "modes_written", "wall_seconds", "peak_memory_mb")


@pytest.fixture(scope="module")
def shapes(tmp_path_factory):
    """Three shapes of one template (icospheres of level 2) as OFF files, and a level-3 one."""
    folder = tmp_path_factory.mktemp("shapes")
    paths = [folder / name for name in ("sphere.off", "ellipsoid.off", "stretched.off", "fine.off")]
    run_cli("primitive", "sphere:L2", "-o", paths[0])
    run_cli("primitive", "ellipsoid:L2", "-o", paths[1])
    sdm.save(sdm.primitive("ellipsoid", level=2, radii=(2, 1, 0.5), center=(0.3, 0, 0)), paths[2])
    run_cli("primitive", "sphere:L3", "-o", paths[3])
    return paths


@pytest.mark.parametrize("extension", ["glb", "off"])
def test_average_equals_the_cli(shapes, tmp_path, extension):
    fits = shapes[:3]
    out = tmp_path / f"cli.{extension}"
    run_cli("average", *fits, "-o", out, "--align", "similarity", "--report", tmp_path / "cli.json")
    result = sdm.average(fits, align="similarity", modes=0)
    sdm.save(result.mean, tmp_path / f"py.{extension}")
    assert (tmp_path / f"py.{extension}").read_bytes() == out.read_bytes()
    cli_report = json.loads((tmp_path / "cli.json").read_text())
    assert {k: v for k, v in result.report.items() if k not in RUN_ONLY} == \
        {k: v for k, v in cli_report.items() if k not in RUN_ONLY}
    assert result.report["output"] is None and result.report["modes_written"] is False
    assert result.modes.shape == (0, 162, 3) and result.coefficients.shape == (3, 0)


def test_modes_are_the_reports_and_rebuild_the_inputs(shapes):
    fits = [sdm.load(path) for path in shapes[:3]]
    result = sdm.average(fits, modes=2)
    assert result.modes.shape == (2, 162, 3) and result.modes.dtype == np.float32
    assert result.coefficients.shape == (3, 2)
    np.testing.assert_allclose(result.variance_shares, [m["variance_share"] for m in result.report["modes"]])
    np.testing.assert_allclose(result.coefficients, [i["coefficients"] for i in result.report["inputs"]])
    assert [i["file"] for i in result.report["inputs"]] == ["fits[0]", "fits[1]", "fits[2]"]
    # With inputs - 1 modes, every input is the mean plus its coefficients times the modes.
    rebuilt = result.mean.vertices + np.einsum("ik,kvc->ivc", result.coefficients, result.modes)
    for fit, shape in zip(fits, rebuilt):
        np.testing.assert_allclose(shape, fit.vertices, atol=1e-4)


def test_identical_inputs_average_to_the_input(shapes):
    fit = sdm.load(shapes[2])
    result = sdm.average([fit, shapes[2], fit], align="rigid")
    np.testing.assert_array_equal(result.mean.vertices, fit.vertices)
    np.testing.assert_array_equal(result.mean.faces, fit.faces)


def test_average_of_a_batch_summary(shapes, tmp_path):
    summary = tmp_path / "summary.json"
    summary.write_text(json.dumps({"items": [{"status": "ok", "output": str(p)} for p in shapes[:2]] +
                                   [{"status": "failed", "error": "x"}]}))
    run_cli("average", "--manifest", summary, "-o", tmp_path / "cli.off")
    sdm.save(sdm.average(manifest=summary).mean, tmp_path / "py.off")
    assert (tmp_path / "py.off").read_bytes() == (tmp_path / "cli.off").read_bytes()


def test_average_refusals_are_the_cli_messages(shapes, tmp_path):
    out = tmp_path / "never.off"
    with pytest.raises(ValueError) as error:
        sdm.average([shapes[0], shapes[3]])
    assert str(error.value) == cli_error("average", shapes[0], shapes[3], "-o", out)
    assert "vertices, but" in str(error.value)
    with pytest.raises(ValueError) as error:
        sdm.average(shapes[:3], modes=3)
    assert str(error.value) == cli_error("average", *shapes[:3], "-o", out, "--modes", 3)
    with pytest.raises(ValueError) as error:
        sdm.average(shapes[:2], manifest=tmp_path / "summary.json")
    assert str(error.value) == cli_error("average", *shapes[:2], "--manifest", tmp_path / "summary.json", "-o", out)
    with pytest.raises(ValueError, match="--align"):
        sdm.average(shapes[:2], align="affine")
    with pytest.raises(TypeError):
        sdm.average(str(shapes[0]))
