"""Runs: a short evolution, the CSV log, the fitness cache, exact resume after interruptions, and refusals."""

import csv
import io
import re
import os
import subprocess
import sys
import textwrap
import time
from pathlib import Path

import numpy as np
import pytest

from mjshift.evolve import (
    LOG_COLUMNS,
    Afpo,
    AfpoConfig,
    CheckpointError,
    Encoding,
    LocalBackend,
    ProgressBar,
    evaluate_cached,
    load_checkpoint,
    run,
    tall_top,
    travelling_wave,
)
from mjshift.evolve import loop as loop_module
from mjshift.evolve.loop import CHECKPOINT_NAME

GENERATIONS = 6


class Interrupted(Exception):
    """Stands in for the process being killed at a chosen point."""


def read_log(run_dir):
    with open(Path(run_dir) / "log.csv", newline="") as file:
        return list(csv.DictReader(file))


def log_bytes(run_dir):
    return (Path(run_dir) / "log.csv").read_bytes()


@pytest.fixture(scope="module")
def reference(tmp_path_factory):
    """An uninterrupted run of GENERATIONS generations: (run_dir, result, per-generation champion fitness)."""
    run_dir = tmp_path_factory.mktemp("reference")
    afpo = Afpo(AfpoConfig(population=8), Encoding("phase"))
    best = []
    result = run(afpo, travelling_wave, GENERATIONS, seed=7, run_dir=run_dir, hooks=[lambda s: best.append(s.champion.fitness)])
    return run_dir, result, best


def test_short_evolution_improves_and_best_never_decreases(reference):
    _, result, best = reference
    assert len(best) == GENERATIONS + 1
    assert all(b >= a for a, b in zip(best, best[1:]))
    assert best[-1] > best[0]
    assert result.champion.fitness == best[-1] == max(float(r["fitness"]) for r in read_log(reference[0]))


def test_log_has_a_row_per_individual_and_generation(reference):
    rows = read_log(reference[0])
    assert tuple(rows[0]) == LOG_COLUMNS
    gens = [int(r["gen"]) for r in rows]
    assert gens.count(0) == 8 and all(gens.count(g) == 8 + 9 for g in range(1, GENERATIONS + 1))
    for g in range(GENERATIONS + 1):
        assert sum(int(r["survived"]) for r in rows if int(r["gen"]) == g) == 8
    variations = {r["variation"] for r in rows}
    assert {"random", "immigrant"} <= variations and any(v.startswith("phase.") for v in variations)
    assert all(int(r["parent_id"]) >= 0 for r in rows if r["variation"].startswith("phase."))


def test_log_reads_with_pandas(reference):
    pandas = pytest.importorskip("pandas")
    frame = pandas.read_csv(Path(reference[0]) / "log.csv")
    assert list(frame.columns) == list(LOG_COLUMNS) and len(frame) == 8 + GENERATIONS * 17
    assert frame["fitness"].dtype == float and frame["id"].dtype == int


def test_same_seed_same_run_other_seed_other_run(reference, tmp_path):
    afpo = Afpo(AfpoConfig(population=8), Encoding("phase"))
    again = run(afpo, travelling_wave, GENERATIONS, seed=7, run_dir=tmp_path / "a")
    run(afpo, travelling_wave, GENERATIONS, seed=8, run_dir=tmp_path / "b")
    assert log_bytes(tmp_path / "a") == log_bytes(reference[0]) and again.champion == reference[1].champion
    assert log_bytes(tmp_path / "b") != log_bytes(reference[0])


def test_resume_after_a_clean_stop_is_bit_identical(reference, tmp_path):
    afpo = Afpo(AfpoConfig(population=8), Encoding("phase"))
    run(afpo, travelling_wave, 2, seed=7, run_dir=tmp_path)
    result = run(afpo, travelling_wave, GENERATIONS, seed=7, run_dir=tmp_path)
    assert log_bytes(tmp_path) == log_bytes(reference[0])
    assert result.champion == reference[1].champion and result.state == reference[1].state
    assert result.evaluations == reference[1].evaluations  # the cache came back with the checkpoint
    assert load_checkpoint(tmp_path / CHECKPOINT_NAME).cache == load_checkpoint(reference[0] / CHECKPOINT_NAME).cache


def test_a_finished_run_is_not_run_again(reference, tmp_path):
    afpo = Afpo(AfpoConfig(population=8), Encoding("phase"))
    first = run(afpo, travelling_wave, 3, seed=7, run_dir=tmp_path)
    calls = []
    again = run(afpo, travelling_wave, 3, seed=7, run_dir=tmp_path, hooks=[calls.append])
    assert again == first and calls == []


@pytest.mark.parametrize("crash_generation", [0, 3])
def test_kill_after_the_log_write_before_the_checkpoint_write(reference, tmp_path, monkeypatch, crash_generation):
    afpo = Afpo(AfpoConfig(population=8), Encoding("phase"))
    real_save = loop_module.save_checkpoint

    def save_or_die(path, checkpoint):
        if checkpoint.generation == crash_generation:
            raise Interrupted
        real_save(path, checkpoint)

    monkeypatch.setattr(loop_module, "save_checkpoint", save_or_die)
    with pytest.raises(Interrupted):
        run(afpo, travelling_wave, GENERATIONS, seed=7, run_dir=tmp_path)
    monkeypatch.setattr(loop_module, "save_checkpoint", real_save)
    rows = read_log(tmp_path)
    assert int(rows[-1]["gen"]) == crash_generation  # logged, but not checkpointed
    assert load_checkpoint(tmp_path / CHECKPOINT_NAME).generation == crash_generation - 1
    result = run(afpo, travelling_wave, GENERATIONS, seed=7, run_dir=tmp_path)
    assert log_bytes(tmp_path) == log_bytes(reference[0])
    assert result.champion == reference[1].champion and result.evaluations == reference[1].evaluations


def test_kill_in_the_middle_of_the_log_write(reference, tmp_path, monkeypatch):
    afpo = Afpo(AfpoConfig(population=8), Encoding("phase"))
    real_append = loop_module.append_rows

    def append_half_then_die(path, text):
        if text.startswith("4,"):
            with open(path, "a") as file:
                file.write(text[: len(text) // 2])
            raise Interrupted
        return real_append(path, text)

    monkeypatch.setattr(loop_module, "append_rows", append_half_then_die)
    with pytest.raises(Interrupted):
        run(afpo, travelling_wave, GENERATIONS, seed=7, run_dir=tmp_path)
    monkeypatch.setattr(loop_module, "append_rows", real_append)
    assert not log_bytes(tmp_path).endswith(b"\n")  # a torn last row
    result = run(afpo, travelling_wave, GENERATIONS, seed=7, run_dir=tmp_path)
    assert log_bytes(tmp_path) == log_bytes(reference[0]) and result.champion == reference[1].champion


def test_sigkill_of_a_real_process_between_log_and_checkpoint(reference, tmp_path):
    """A separate process is killed with SIGKILL right after its generation-2 rows reach the log."""
    script = textwrap.dedent(
        f"""
        import os, signal
        from mjshift.evolve import Afpo, AfpoConfig, Encoding, run, travelling_wave
        from mjshift.evolve import loop

        real_save = loop.save_checkpoint
        def save_or_die(path, checkpoint):
            if checkpoint.generation == 2:
                os.kill(os.getpid(), signal.SIGKILL)
            real_save(path, checkpoint)
        loop.save_checkpoint = save_or_die
        run(Afpo(AfpoConfig(population=8), Encoding("phase")), travelling_wave, {GENERATIONS}, seed=7,
            run_dir={str(tmp_path)!r})
        """
    )
    root = Path(__file__).resolve().parents[2]
    env = {**os.environ, "PYTHONPATH": os.pathsep.join([str(root), os.environ.get("PYTHONPATH", "")])}
    process = subprocess.run([sys.executable, "-c", script], env=env, cwd=root, capture_output=True, timeout=60)
    assert process.returncode == -9, process.stderr.decode()
    assert int(read_log(tmp_path)[-1]["gen"]) == 2
    afpo = Afpo(AfpoConfig(population=8), Encoding("phase"))
    result = run(afpo, travelling_wave, GENERATIONS, seed=7, run_dir=tmp_path)
    assert log_bytes(tmp_path) == log_bytes(reference[0]) and result.champion == reference[1].champion


def test_sigkill_at_random_moments_then_resume_gives_the_uninterrupted_bytes(reference, tmp_path):
    """A real process is killed with SIGKILL at random moments (its log appends and checkpoint writes slowed so
    that kills land inside them too), restarted each time, and the run finished here matches the reference."""
    script = textwrap.dedent(
        f"""
        import time
        from mjshift.evolve import Afpo, AfpoConfig, Encoding, run, travelling_wave
        from mjshift.evolve import loop

        real_save, real_append = loop.save_checkpoint, loop.append_rows
        def slow_save(path, checkpoint):
            time.sleep(0.03)
            real_save(path, checkpoint)
            time.sleep(0.03)
        def slow_append(path, text):
            time.sleep(0.02)
            return real_append(path, text)
        loop.save_checkpoint, loop.append_rows = slow_save, slow_append
        run(Afpo(AfpoConfig(population=8), Encoding("phase")), travelling_wave, {GENERATIONS}, seed=7,
            run_dir={str(tmp_path)!r})
        """
    )
    root = Path(__file__).resolve().parents[2]
    env = {**os.environ, "PYTHONPATH": os.pathsep.join([str(root), os.environ.get("PYTHONPATH", "")])}
    rng = np.random.default_rng(2026)
    kills = 0
    for _ in range(6):
        process = subprocess.Popen([sys.executable, "-c", script], env=env, cwd=root, stderr=subprocess.PIPE)
        try:
            deadline = time.monotonic() + 60
            while not (tmp_path / "log.csv").exists() and process.poll() is None and time.monotonic() < deadline:
                time.sleep(0.01)
            time.sleep(rng.uniform(0.0, 0.4))
            if process.poll() is None:
                process.kill()
                kills += 1
            process.wait(timeout=60)
            assert process.returncode in (0, -9), process.stderr.read().decode()
        finally:
            if process.poll() is None:
                process.kill()
                process.wait()
            process.stderr.close()
        if process.returncode == 0:
            break
    assert kills >= 2
    afpo = Afpo(AfpoConfig(population=8), Encoding("phase"))
    result = run(afpo, travelling_wave, GENERATIONS, seed=7, run_dir=tmp_path)  # also takes over the dead lock
    assert log_bytes(tmp_path) == log_bytes(reference[0]) and result.champion == reference[1].champion
    assert load_checkpoint(tmp_path / CHECKPOINT_NAME).cache == load_checkpoint(reference[0] / CHECKPOINT_NAME).cache


def test_a_stale_temporary_checkpoint_is_ignored(reference, tmp_path):
    afpo = Afpo(AfpoConfig(population=8), Encoding("phase"))
    run(afpo, travelling_wave, 2, seed=7, run_dir=tmp_path)
    # half-written temporaries (records.atomic_write's .<name>.<pid>.tmp) of a crashed writer and of this pid
    stale = [tmp_path / f".{CHECKPOINT_NAME}.{pid}.tmp" for pid in (os.getpid() + 1, os.getpid())]
    for path in stale:
        path.write_bytes(b"half a checkpoint from a crashed write")
    run(afpo, travelling_wave, GENERATIONS, seed=7, run_dir=tmp_path)
    assert log_bytes(tmp_path) == log_bytes(reference[0])
    assert load_checkpoint(tmp_path / CHECKPOINT_NAME).generation == GENERATIONS and not stale[1].exists()


def corrupt_truncated(data):
    return data[: len(data) - 50]


def corrupt_garbage(data):
    return bytes(np.random.default_rng(0).integers(0, 256, len(data), dtype=np.uint8))


def corrupt_payload(data):
    return data[: len(data) // 2] + bytes([data[len(data) // 2] ^ 0xFF]) + data[len(data) // 2 + 1:]


def corrupt_directory(data):
    return data[:-10] + bytes([data[-10] ^ 0xFF]) + data[-9:]  # the zip's end-of-directory record


@pytest.mark.parametrize(
    "corrupt, message",
    [
        (corrupt_truncated, "truncated"),
        (corrupt_garbage, "not an mjshift checkpoint"),
        (corrupt_payload, "damaged.*Bad CRC-32"),
        (corrupt_directory, "damaged"),
    ],
)
def test_a_corrupt_checkpoint_is_refused_and_left_alone(tmp_path, corrupt, message):
    afpo = Afpo(AfpoConfig(population=4), Encoding("phase", grid_shape=(3, 3, 2)))
    run(afpo, travelling_wave, 1, seed=1, run_dir=tmp_path)
    path = tmp_path / CHECKPOINT_NAME
    bad = corrupt(path.read_bytes())
    path.write_bytes(bad)
    log = log_bytes(tmp_path)
    with pytest.raises(CheckpointError, match=message):
        run(afpo, travelling_wave, 2, seed=1, run_dir=tmp_path)
    assert path.read_bytes() == bad and log_bytes(tmp_path) == log


@pytest.mark.parametrize(
    "change",
    [
        dict(seed=2),
        dict(afpo=Afpo(AfpoConfig(population=5), Encoding("phase", grid_shape=(3, 3, 2)))),
        dict(afpo=Afpo(AfpoConfig(population=4, fill="proportional"), Encoding("phase", grid_shape=(3, 3, 2)))),
        dict(afpo=Afpo(AfpoConfig(population=4), Encoding("both", grid_shape=(3, 3, 2))), evaluate=tall_top),
    ],
)
def test_a_checkpoint_of_another_configuration_is_refused_and_left_alone(tmp_path, change):
    afpo = Afpo(AfpoConfig(population=4), Encoding("phase", grid_shape=(3, 3, 2)))
    run(afpo, travelling_wave, 1, seed=1, run_dir=tmp_path)
    before = (tmp_path / CHECKPOINT_NAME).read_bytes(), log_bytes(tmp_path)
    arguments = dict(afpo=afpo, evaluate=travelling_wave, seed=1) | change
    with pytest.raises(CheckpointError, match="another configuration"):
        run(arguments["afpo"], arguments["evaluate"], 2, seed=arguments["seed"], run_dir=tmp_path)
    assert ((tmp_path / CHECKPOINT_NAME).read_bytes(), log_bytes(tmp_path)) == before


def test_a_log_without_checkpoint_or_shorter_than_it_is_refused(tmp_path):
    afpo = Afpo(AfpoConfig(population=4), Encoding("phase", grid_shape=(3, 3, 2)))
    (tmp_path / "a").mkdir()
    (tmp_path / "a" / "log.csv").write_text("somebody's data\n")
    with pytest.raises(CheckpointError, match="refusing to overwrite the log"):
        run(afpo, travelling_wave, 1, seed=1, run_dir=tmp_path / "a")
    assert (tmp_path / "a" / "log.csv").read_text() == "somebody's data\n"
    run(afpo, travelling_wave, 1, seed=1, run_dir=tmp_path / "b")
    (tmp_path / "b" / "log.csv").write_text("gen\n")
    with pytest.raises(CheckpointError, match="rows were lost"):
        run(afpo, travelling_wave, 2, seed=1, run_dir=tmp_path / "b")


def test_the_cache_evaluates_each_phenotype_once():
    afpo = Afpo(AfpoConfig(population=4), Encoding("phase", grid_shape=(3, 3, 2)))
    rng = np.random.default_rng(0)
    phenotypes = [c.phenotype for c in afpo.ask(afpo.init(), rng)]
    batches = []

    def counting(batch):
        batches.append(len(batch))
        return travelling_wave(batch)

    cache = {}
    fitness, evaluated = evaluate_cached(phenotypes + phenotypes[:2], counting, LocalBackend(), cache)
    assert evaluated == 4 and batches == [4] and len(cache) == 4
    np.testing.assert_array_equal(fitness, travelling_wave(phenotypes + phenotypes[:2]))
    again, evaluated = evaluate_cached(phenotypes[::-1], counting, LocalBackend(), cache)
    assert evaluated == 0 and batches == [4]
    np.testing.assert_array_equal(again, fitness[:4][::-1])


def test_unchanged_phenotypes_are_not_simulated_again(reference):
    rows = read_log(reference[0])
    created = [r for r in rows if int(r["gen"]) == 0 or int(r["id"]) >= 8 + (int(r["gen"]) - 1) * 9]
    assert len({r["phenotype"] for r in created}) == reference[1].evaluations <= len(created)


@pytest.mark.parametrize("evolve, evaluate", [("rest_size", tall_top), ("both", tall_top)])
def test_shape_and_joint_evolution_run(tmp_path, evolve, evaluate):
    afpo = Afpo(AfpoConfig(population=6), Encoding(evolve))
    best = []
    result = run(afpo, evaluate, 4, seed=3, hooks=[lambda s: best.append(s.champion.fitness)])
    assert all(b >= a for a, b in zip(best, best[1:]))
    assert result.champion.phenotype.rest_size is not None


def test_progress_bar_and_summary(tmp_path):
    afpo = Afpo(AfpoConfig(population=4), Encoding("phase", grid_shape=(3, 3, 2)))
    out = io.StringIO()
    statuses = []
    result = run(afpo, travelling_wave, 3, seed=1, hooks=[ProgressBar(file=out), statuses.append])
    text = out.getvalue()
    assert "best=" in text and "evals_per_s=" in text and "3/3" in text  # a 3-generation run ends at 3/3
    counts = [(int(done), int(total)) for done, total in re.findall(r"(\d+)/(\d+) \[", text)]  # the bar's n/total
    assert counts[0] == (0, 3) and all(total == 3 and done <= 3 for done, total in counts)  # generation 0 first
    last_line = text.strip().splitlines()[-1]
    assert last_line.startswith(f"generation 3: best fitness {result.champion.fitness:.6g} (id {result.champion.id}")
    assert [s.generation for s in statuses] == [0, 1, 2, 3]
    assert statuses[-1].total_evaluations == result.evaluations == sum(s.evaluations for s in statuses)
    assert statuses[0].evaluations == 4 and all(s.seconds > 0 for s in statuses)


def test_generations_must_not_be_negative():
    with pytest.raises(ValueError, match="generations"):
        run(Afpo(), travelling_wave, -1, seed=0)


def test_a_run_directory_in_use_is_refused_before_anything_is_written(tmp_path, lock_holder):
    from mjshift.records import LockError

    afpo = Afpo(AfpoConfig(population=4), Encoding("phase", grid_shape=(3, 3, 2)))
    (tmp_path / "other").mkdir()
    holder = lock_holder(tmp_path / "other")
    with pytest.raises(LockError, match=f"in use by process {holder.pid} "):
        run(afpo, travelling_wave, 2, seed=1, run_dir=tmp_path / "other")
    assert os.listdir(tmp_path / "other") == [".mjshift.lock"]
    refusals = []

    def second_run_here(status):
        try:
            run(afpo, travelling_wave, 2, seed=1, run_dir=tmp_path / "mine")
        except LockError as error:
            refusals.append(str(error))

    run(afpo, travelling_wave, 1, seed=1, run_dir=tmp_path / "mine", hooks=[second_run_here])
    assert len(refusals) == 2 and f"in use by process {os.getpid()} " in refusals[0]
    run(afpo, travelling_wave, 2, seed=1, run_dir=tmp_path / "mine")  # released: it resumes


def test_a_checkpoint_written_before_a_physics_field_existed_resumes_only_at_that_fields_old_value():
    from mjshift.evolve.loop import same_configuration
    from mjshift.physics import PRETRAIN

    now = f"evaluate=BodyFitness(physics={PRETRAIN!r})"
    before = now.replace("axial_stiffness=1.0, ", "")  # the text of a run made before axial_stiffness existed
    assert before != now and same_configuration(before, now)
    changed = now.replace("axial_stiffness=1.0", "axial_stiffness=0.6")
    assert not same_configuration(before, changed)  # the field changed behaviour since: refused
    assert not same_configuration(before.replace("timestep=0.0005", "timestep=0.0004"), now)


def test_a_checkpoint_written_before_the_mujoco_settings_were_renamed_resumes():
    """A configuration text written when MujocoPhysics was called MujocoLattice (its repr) is the same run."""
    from mjshift.evolve.loop import same_configuration
    from mjshift.physics import PRETRAIN

    now = f"evaluate=BodyFitness(physics={PRETRAIN!r})"
    before = now.replace("MujocoPhysics(", "MujocoLattice(")
    assert "MujocoPhysics(" in now and before != now and same_configuration(before, now)
    assert not same_configuration(before.replace("timestep=0.0005", "timestep=0.0004"), now)
