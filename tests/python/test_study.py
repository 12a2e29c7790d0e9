"""fracdem.study, the study scripts' shared parts: runs in worker processes, skipping what is done; the summaries'
numbers and checks; the crack state of a run's last frame."""

import json
import math

import fracdem
import numpy as np
from fracdem import study
from conftest import LATTICE, LATTICE_SET, RUNNER

SETS = [f"{k}={v}" for k, v in LATTICE_SET.items()]


def test_runs_run_once_and_rerun_when_their_scene_changes(tmp_path):
    runs = [study.Run("k1", LATTICE, SETS + ["bonds[0].k=1.0"]), study.Run("k2", LATTICE, SETS + ["bonds[0].k=2.0"])]
    quiet = lambda *a: None  # noqa: E731
    states, _ = study.run_all(runs, tmp_path, jobs=2, say=quiet)
    assert states == {"k1": "ran", "k2": "ran"}
    states, _ = study.run_all(runs, tmp_path, jobs=2, say=quiet)
    assert states == {"k1": "skipped", "k2": "skipped"}
    runs[1] = study.Run("k2", LATTICE, SETS + ["bonds[0].k=3.0"])
    states, _ = study.run_all(runs, tmp_path, jobs=2, say=quiet)
    assert states == {"k1": "skipped", "k2": "ran"}
    r = study.result(runs[1], tmp_path)
    assert isinstance(r, fracdem.Run) and r.status == "completed" and r.observables["step"][-1] == 1500
    bad = study.Run("bad", LATTICE, SETS + ["bonds[0].k=stiff"])
    states, _ = study.run_all([bad], tmp_path, say=quiet)
    assert states["bad"].startswith("failed (SceneError") and "bonds[0].k" in states["bad"]


def test_the_runners_command_line_writes_what_the_module_writes(tmp_path):
    run = study.Run("k1", LATTICE, SETS)
    quiet = lambda *a: None  # noqa: E731
    study.run_all([run], tmp_path / "module", say=quiet)
    study.run_all([run], tmp_path / "runner", runner=RUNNER, say=quiet)
    for name in ("observables.csv", "breaks.csv", "scene.resolved.yaml"):
        assert (tmp_path / "module" / "k1" / name).read_bytes() == (tmp_path / "runner" / "k1" / name).read_bytes()


def test_a_study_writes_its_summary_with_the_failures_and_checks(tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)
    doc = "A test study.\n\nIts epilog."
    args = study.parser(doc, "out", "fewer runs").parse_args(["--jobs", "1"])
    s = study.Study(args, tmp_path, "figs")
    good, bad = study.Run("good", LATTICE, SETS), study.Run("bad", LATTICE, SETS + ["bonds[0].k=stiff"])
    s.run([good, bad, good])  # each key once
    assert [r.key for r in s.planned] == ["good", "bad"] and s.result(bad) is None
    d, m = s.analyse(good, lambda d, k: {"k": k, "last_step": float(d["step"][-1])}, 1.0)
    assert m == {"k": 1.0, "last_step": 1500.0, "run_folder": "out/runs/good", "seed": None, "sets": SETS}
    assert s.draw("broken.png", lambda path: 1 / 0) is None and s.figures == []
    s.check("a finding")
    sections = ["## Section", ("Table", "run", [("r1", {"a": 1})], [("a", "A")])]   # a study.markdown() spec
    assert s.finish("Test study", {"answer": 42}, sections) == 1
    summ = json.loads((tmp_path / "figs" / "summary.json").read_text())
    assert summ["answer"] == 42 and summ["mode"] == "default" and summ["run_seconds_total"] > 0
    assert summ["checks"][:2] == ["broken.png not drawn: ZeroDivisionError: division by zero", "a finding"]
    assert summ["checks"][2].startswith("failed: bad: failed (SceneError")
    md = (tmp_path / "figs" / "summary.md").read_text()
    assert md.startswith("# Test study") and "## Section\n\n## Table\n\n| run | A |" in md and "- a finding" in md


def test_stats_aggregate_and_their_table_cells():
    s = study.stats([1.0, 3.0, None, float("nan"), 2.0])
    assert (s["mean"], s["std"], s["pm"], s["n"]) == (2.0, 1.0, 1.0, 3) and len(s["values"]) == 5
    assert study.fmt_stats(s, 3) == "2 ± 1 (3 of 5)" and study.fmt_stats(s, 3, "pm") == "2 ± 1 (3 of 5)"
    assert study.stats([4])["std"] == 0.0 and study.stats([])["n"] == 0 and study.fmt_stats(study.stats([])) == "–"
    agg = study.aggregate([{"a": 1, "b": True, "c": "x"}, {"a": 3, "b": False, "c": "y"}])
    assert agg == {"a": study.stats([1, 3]), "realisations": 2}
    assert [study.fmt(v) for v in (None, float("inf"), True, 1.234567, 7)] == ["–", "–", "yes", "1.235", "7"]
    table = ["| run | A |", "| --- | --- |", "| r1 | 1.5 |", ""]
    assert study.table(None, "run", [("r1", {"a": 1.5})], [("a", "A")]) == table
    spec = ["Some text.", ("Runs", "run", [("r1", {"a": 1.5})], [("a", "A")]),
            (None, "run", [("r1", {"a": 1.5, "b": "x"})], [("a", "A")], str, ("B", lambda m: m["b"]))]
    assert study.markdown(spec) == (["Some text.", "", "## Runs", ""] + table
                                    + ["| run | A | B |", "| --- | --- | --- |", "| r1 | 1.5 | x |", ""])


def test_trend_checks_say_whether_a_mean_grows_with_the_parameter():
    assert study.trend("stiffening", [1, 2, 3], [1.0, 2.0, 3.0]).endswith("monotone holds; highest v_f above lowest: "
                                                                          "holds")
    assert "monotone does not hold; highest v_f above lowest: holds" in study.trend("t", [1, 2, 3], [1.0, 0.5, 3.0])
    assert "monotone holds; highest v_f below lowest: holds" in study.trend("t", [1, 2], [2.0, 1.0], increasing=False)
    assert "not decidable" in study.trend("t", [1, 2], [math.nan, 1.0])


def write_frame(path, points, lines, cells):
    """A bonds frame as the kernel writes it: points, lines, cell arrays."""
    from vtkmodules.util.numpy_support import numpy_to_vtk
    from vtkmodules.vtkCommonCore import vtkPoints
    from vtkmodules.vtkCommonDataModel import vtkCellArray, vtkPolyData
    from vtkmodules.vtkIOXML import vtkXMLPolyDataWriter
    pd, pts, ca = vtkPolyData(), vtkPoints(), vtkCellArray()
    pts.SetData(numpy_to_vtk(np.asarray(points, float), deep=True))
    for a, b in lines:
        ca.InsertNextCell(2, [a, b])
    pd.SetPoints(pts)
    pd.SetLines(ca)
    for name, values in cells.items():
        arr = numpy_to_vtk(np.asarray(values, np.int32), deep=True)
        arr.SetName(name)
        pd.GetCellData().AddArray(arr)
    w = vtkXMLPolyDataWriter()
    w.SetFileName(str(path))
    w.SetInputData(pd)
    w.Write()


def crack_run(folder, breaks):
    """A run of two bond tables (families a: 2 bonds, b: 1 bond) with one frame at step 10; breaks: breaks.csv rows."""
    folder.mkdir()
    write_frame(folder / "bonds_000000000010.vtp", [[0, 0, 0], [1, 0, 0], [2, 0, 0]], [(0, 1), (1, 2), (0, 2)],
                {"bond_law": [0, 0, 1], "break_cause": [0, 1, 0]})
    (folder / "scene.pvd").write_text('<?xml version="1.0"?>\n<VTKFile type="Collection"><Collection>\n'
                                      '<DataSet timestep="0.5" part="1" name="bonds" file="bonds_000000000010.vtp"/>\n'
                                      '</Collection></VTKFile>\n')
    (folder / "run.json").write_text(json.dumps({"status": "completed", "steps": 20,
                                                 "scene": {"bonds": [{"family": "a"}, {"family": "b"}]}}))
    (folder / "breaks.csv").write_text("step,time,element,bond_law,family,bond,x,y,cause\n"
                                       + "".join(f"{s},0,0,spring,{f},{b},{x},0.5,{c}\n" for s, f, b, x, c in breaks))
    return fracdem.read_run(str(folder))


def test_crack_state_adds_the_breaks_after_the_last_frame(tmp_path, monkeypatch):
    run = crack_run(tmp_path / "ok", [(8, "a", 1, 1.5, "strain"), (15, "b", 0, 1.0, "peeling")])
    c = study.crack_state(run, tmp_path)
    assert c["cause"].tolist() == [0, 1, study.CAUSES["peeling"]] and c["markers"] == []
    assert c["families"] == ["a", "b"] and c["conn"].tolist() == [[0, 1], [1, 2], [0, 2]]
    assert c["info"] == {"frame": "ok/bonds_000000000010.vtp", "frame_step": 10, "run_steps": 20, "breaks_in_frame": 1,
                         "breaks_after_frame": 1, "added_from_breaks_csv": 1, "drawn_as_points": 0,
                         "mapping_checked": True, "breaks_csv_rows": 2}
    # breaks.csv not matching the frame: the later breaks come back as points
    run = crack_run(tmp_path / "bad", [(8, "a", 0, 0.5, "strain"), (15, "b", 0, 1.0, "peeling")])
    c = study.crack_state(run, tmp_path)
    assert c["cause"].tolist() == [0, 1, 0] and c["markers"] == [(1.0, 0.5, "b", study.CAUSES["peeling"])]
    assert not c["info"]["mapping_checked"] and c["info"]["drawn_as_points"] == 1
    # a Study's cracks(): the same state, a mismatch or a frame not read is a check
    monkeypatch.chdir(tmp_path)
    s = study.Study(study.parser("A test.\n\nEpilog.", "out", "fewer").parse_args([]), tmp_path, "figs")
    assert s.cracks(run, "bad")["markers"] == c["markers"] and s.cracks(object(), "none") is None
    assert s.checks[0] == "bad: breaks.csv did not match the frame's broken bonds; 1 later breaks drawn as points"
    assert s.checks[1].startswith("none: crack frame not read: AttributeError")
    # crack_panel() draws the layers in mm and the breaks drawn as points, and fits the axes to the points
    fig, ax = study.plt.subplots()
    P = study.crack_panel(ax, c, [(c["cause"] == 0, "0.7", 0.5, 1), (c["cause"] != 0, "red", 2.0, 2)],
                          lambda family, cause: "blue", pad=0.1)
    assert P.tolist() == [[0, 0], [1000, 0], [2000, 0]] and len(ax.collections) == 2 and len(ax.lines) == 1
    assert ax.get_xlim() == (-0.1, 2000.1) and ax.get_aspect() == 1.0
    study.plt.close(fig)


def test_the_runners_warnings_and_unrelaxed_steps_become_checks(tmp_path):
    runs = [study.Run(k, LATTICE) for k in ("a", "b", "c")]
    for k, n in (("a", 1), ("b", 7)):
        (tmp_path / k).mkdir()
        (tmp_path / k / "run.log").write_text(f"scene.yaml: warning: load step {n} did not relax within 400 steps\n")
    assert study.log_warnings(tmp_path, runs) == ["runner warning in 2 runs (a, b), 2 times, the first: load step 1 "
                                                  "did not relax within 400 steps"]

    class Result:  # what unrelaxed() reads of a fracdem.Run
        observables = {"load_step": np.array([0.0, 1.0, 2.0]), "relaxed": np.array([1.0, 0.0, 1.0])}

    assert study.unrelaxed({"a": Result(), "b": None}) == ["a: 1 of 2 load steps not relaxed within max_relax_steps"]
