"""experiments/study_results.py: what it copies from a running campaign into the committed results folder."""

import importlib.util
from pathlib import Path

import pytest

SCRIPT = Path(__file__).resolve().parents[1] / "experiments" / "study_results.py"


@pytest.fixture(scope="module")
def study_results():
    spec = importlib.util.spec_from_file_location("study_results", SCRIPT)
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


def _campaign(root: Path) -> Path:
    """A campaign directory with one finished run, one unfinished run and the resume state of both."""
    campaign = root / "campaign"
    finished = campaign / "recovery" / "all_legs" / "shape" / "controller_0"
    unfinished = campaign / "recovery" / "all_legs" / "shape" / "controller_1"
    for folder in (finished, unfinished):
        folder.mkdir(parents=True)
        (folder / "checkpoint.npz").write_bytes(b"resume state")
        (folder / ".mjshift.lock").write_text("pid")
    (finished / "champion.npz").write_bytes(b"champion")
    (finished / "log.csv").write_text("generation,best\n")
    for name in ("campaign.json", "campaign_log.txt", "curves.csv", ".mjshift.lock"):
        (campaign / name).write_text(name)
    return campaign


def test_sync_copies_finished_runs_and_no_resume_state(tmp_path, study_results):
    campaign, out = _campaign(tmp_path), tmp_path / "out"
    assert study_results.sync(campaign, out) == (1, 2)
    copied = sorted(path.relative_to(out).as_posix() for path in out.rglob("*") if path.is_file())
    assert copied == ["campaign.json", "campaign_log.txt", "curves.csv",
                      "recovery/all_legs/shape/controller_0/champion.npz",
                      "recovery/all_legs/shape/controller_0/log.csv"]


def test_sync_refuses_a_symbolic_link(tmp_path, study_results):
    campaign, out = _campaign(tmp_path), tmp_path / "out"
    outside = tmp_path / "outside.txt"
    outside.write_text("not the study's")
    (out / "recovery" / "all_legs" / "shape" / "controller_0").mkdir(parents=True)
    (out / "recovery" / "all_legs" / "shape" / "controller_0" / "log.csv").symlink_to(outside)
    with pytest.raises(SystemExit, match="symbolic link"):
        study_results.sync(campaign, out)
    assert outside.read_text() == "not the study's"


def test_the_gallery_links_each_still_to_its_video(tmp_path, study_results):
    for name in ("recovery-all_legs-shape-controller_3", "pretrain-run_0"):
        (tmp_path / f"{name}.png").write_bytes(b"png")
        (tmp_path / f"{name}.mp4").write_bytes(b"mp4")
    (tmp_path / "size_effect-big-run_0.png").write_bytes(b"png")  # its video could not be written
    (tmp_path / "contact_sheet.png").write_bytes(b"png")
    text = study_results.write_gallery(tmp_path).read_text()
    assert ("| recovery/all_legs/shape/controller_3 | [![recovery-all_legs-shape-controller_3]"
            "(recovery-all_legs-shape-controller_3.png)](recovery-all_legs-shape-controller_3.mp4) |") in text
    assert "| size_effect/big/run_0 | ![size_effect-big-run_0](size_effect-big-run_0.png) |" in text
    assert "contact_sheet" not in text and text.count("\n| ") == 5  # header, rule and the three champions


def test_the_report_links_the_gallery_once(tmp_path, study_results):
    (tmp_path / "report").mkdir()
    (tmp_path / "pictures").mkdir()
    report = tmp_path / "report" / "report.md"
    report.write_text("# Report\n\nclaims\n")
    for _ in range(2):
        study_results.link_gallery(report, tmp_path / "pictures" / "README.md")
    text = report.read_text()
    assert text.startswith("# Report\n\nclaims\n\n## Pictures\n")
    assert text.count("[../pictures/README.md](../pictures/README.md)") == 1


def test_the_gallery_and_the_report_are_never_written_through_a_symbolic_link(tmp_path, study_results):
    outside = tmp_path / "outside.md"
    outside.write_text("not ours\n")
    for folder in ("pictures", "report"):
        (tmp_path / folder).mkdir()
    (tmp_path / "pictures" / "README.md").symlink_to(outside)
    with pytest.raises(SystemExit, match="symbolic link"):
        study_results.write_gallery(tmp_path / "pictures")
    (tmp_path / "report" / "report.md").symlink_to(outside)
    with pytest.raises(SystemExit, match="symbolic link"):
        study_results.link_gallery(tmp_path / "report" / "report.md", tmp_path / "pictures" / "README.md")
    assert outside.read_text() == "not ours\n"
