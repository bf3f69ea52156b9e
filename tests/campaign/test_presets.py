"""Presets: the paper's numbers, what quick and smoke cover, the cost estimate, checks on names and sizes."""

from dataclasses import replace

import pytest

from mjshift.fitness import steps_after
from mjshift.physics import PRETRAIN

from mjshift.campaign import DEMO, OPTIONS, PAPER, PRESETS, QUICK, SMOKE, STUDY, design, estimate, preset
from mjshift.campaign.design import REFERENCE_SECONDS_PER_VOXEL_STEP, SECONDS_PER_VOXEL_STEP, max_evaluations
from mjshift.campaign.presets import CONFIRM_PENALTY, CONFIRM_TOP
from mjshift.cli import parser
from mjshift.structure import DAMAGES


def test_the_paper_preset_has_the_papers_design():
    assert (PAPER.population, PAPER.pretrain_generations, PAPER.recovery_generations) == (50, 1500, 500)
    assert (PAPER.n_pretrain, PAPER.n_controllers, PAPER.immigrants) == (5, 20, 1)
    assert PAPER.scenarios == tuple(DAMAGES) and PAPER.options == ("control", "shape") and PAPER.duration is None
    recovery = [s for s in design(PAPER) if s.experiment == "recovery"]
    assert len(recovery) == 9 * 2 * 20 == 360
    # 20 controllers = 5 pretraining runs x 4 quarter-turns, each pair once
    pairs = {(s.pretrain_run, s.quarter_turns) for s in recovery if s.scenario == "half_leg" and s.option == "shape"}
    assert pairs == {(k, t) for k in range(5) for t in range(4)}
    assert PAPER.physics("shape").duration == 4.4


def test_quick_covers_the_papers_design_and_fits_in_two_hours_at_the_stored_speeds():
    assert QUICK.scenarios == tuple(DAMAGES) and set(QUICK.options) == {"control", "shape"}
    assert QUICK.duration is None
    total = estimate(QUICK)[-1]
    assert total.label == "total" and total.hours <= 2.0
    assert total.runs == len(design(QUICK))


def test_the_presets_a_user_runs_confirm_and_smoke_does_not():
    for chosen in (DEMO, QUICK, STUDY, PAPER):
        assert (chosen.transfer_aware, chosen.transfer_penalty) == (CONFIRM_TOP, CONFIRM_PENALTY) == (2, 1.0)
        total = estimate(chosen)[-1]
        assert 0 < total.reference_hours <= 0.25 * (total.hours - total.reference_hours)  # the stored speeds
    assert (SMOKE.transfer_aware, SMOKE.transfer_penalty) == (0, 0.0)
    assert (preset("quick", transfer_aware=0).transfer_aware, preset("quick", transfer_aware=0).transfer_penalty) == (
        0, 0.0)  # opting out drops the penalty with it


def test_the_study_preset_can_decide_on_this_machine():
    assert STUDY.scenarios == tuple(DAMAGES) and STUDY.options == ("control", "shape")
    assert STUDY.n_controllers >= 12 and STUDY.size_effect_runs >= 2
    assert STUDY.population >= QUICK.population and STUDY.pretrain_generations >= QUICK.pretrain_generations
    assert STUDY.recovery_generations >= QUICK.recovery_generations
    assert STUDY.seed not in (0, *range(2026, 2033))  # no earlier study's seed
    assert 5 <= estimate(STUDY)[-1].hours <= 15


def test_smoke_covers_every_scenario_and_option_and_demo_the_all_legs_cut():
    assert SMOKE.scenarios == tuple(DAMAGES) and SMOKE.options == OPTIONS
    assert SMOKE.n_controllers > SMOKE.n_pretrain  # a turned controller is exercised
    assert DEMO.scenarios == ("all_legs",) and set(DEMO.options) == {"control", "shape"}
    assert estimate(DEMO)[-1].hours < 10 / 60


def test_the_estimate_counts_evaluations_and_voxel_steps():
    assert max_evaluations(PAPER, 500) == 50 + 500 * 51
    pretrain, recovery, size_effect, total = estimate(PAPER)
    assert recovery.evaluations == 360 * (50 + 500 * 51)
    assert pretrain.evaluations == size_effect.evaluations == 5 * (50 + 1500 * 51)
    steps = steps_after(PRETRAIN.duration, PRETRAIN.mujoco.timestep)  # 4.4 s / dt, plus the state after the last
    assert steps == 8801  # at the default 5e-4 s
    quadruped_hours = 5 * (50 + 1500 * 51) * 140 * steps * SECONDS_PER_VOXEL_STEP / 3600
    assert pretrain.hours - pretrain.reference_hours == pytest.approx(quadruped_hours, rel=0.01)
    beam_steps = steps_after(PRETRAIN.duration, PRETRAIN.beam_timestep)
    confirmations = 5 * (2 + 1500 * 2)  # the top 2 of the random start and of every generation
    assert pretrain.reference_evaluations == confirmations
    assert pretrain.reference_hours == pytest.approx(
        confirmations * 140 * beam_steps * REFERENCE_SECONDS_PER_VOXEL_STEP / 3600, rel=1e-9)
    assert total.evaluations == pretrain.evaluations + recovery.evaluations + size_effect.evaluations


def test_bad_names_and_sizes_are_refused_with_the_choices():
    with pytest.raises(ValueError, match="unknown campaign preset 'huge'; choose one of: smoke, demo, quick, study, paper"):
        preset("huge")
    with pytest.raises(ValueError, match="scenarios must be distinct names out of half_leg, one_leg"):
        preset("smoke", scenarios=("legs",))
    with pytest.raises(ValueError, match="options must be distinct names out of control, shape, both"):
        preset("smoke", options=("regrow",))
    with pytest.raises(ValueError, match=r"n_controllers must lie in 1..4"):
        preset("smoke", n_controllers=5)
    with pytest.raises(ValueError, match="control_start must be one of random, predamage"):
        preset("smoke", control_start="warm")
    with pytest.raises(ValueError, match="duration must exceed the drive start"):
        preset("smoke", duration=0.3)
    assert preset("quick", options=None) == QUICK
    assert preset("quick", options=["both"]).options == ("both",)


def test_the_command_line_offers_exactly_the_library_names():
    campaign = parser()._subparsers._group_actions[0].choices["campaign"]
    choices = {action.dest: action.choices for action in campaign._actions if action.choices}
    assert list(choices["preset"]) == list(PRESETS)
    assert list(choices["scenarios"]) == list(DAMAGES)
    assert list(choices["options"]) == list(OPTIONS)


def test_physics_settings_change_every_kind_or_one_and_are_recorded():
    from mjshift.campaign.runner import configuration

    changed = preset("quick", physics_settings=(("mujoco.timestep", "4e-4"), ("shape:duration", 2)))
    assert changed.physics_settings == (("mujoco.timestep", 4e-4), ("shape:duration", 2.0))
    assert changed == preset("quick", physics_settings=(("mujoco.timestep", 4e-4), ("shape:duration", "2")))
    for option in ("pretrain", "control", "shape", "big"):
        assert changed.physics(option).mujoco.timestep == 4e-4
        assert changed.physics(option).duration == (2.0 if option == "shape" else 4.4)
    assert changed.physics("control") == replace(QUICK.physics("control"), mujoco=replace(
        QUICK.physics("control").mujoco, timestep=4e-4))
    recorded = configuration(changed)
    assert recorded["preset"]["physics_settings"] == [["mujoco.timestep", 4e-4], ["shape:duration", 2.0]]
    assert recorded["physics"]["shape"]["duration"] == 2.0 and recorded["physics"]["pretrain"]["mujoco"]["timestep"] == 4e-4


@pytest.mark.parametrize("settings, message", [
    ((("x:duration", 1),), "unknown kind of run 'x'"),
    ((("mujoco.tstep", 1),), "unknown physics setting 'mujoco.tstep'"),
    (("duration",), r"physics_settings holds \(\"\[KIND:\]FIELD\", value\) pairs"),
    ((("duration", "0"),), "Physics duration must be positive"),
])
def test_bad_physics_settings_are_refused(settings, message):
    with pytest.raises(ValueError, match=message):
        preset("quick", physics_settings=settings)
